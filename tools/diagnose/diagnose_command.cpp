#include "diagnose_command.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "atomic_file.hpp"
#include "candidates.hpp"
#include "diagnosis.hpp"
#include "dump_recording.hpp"
#include "config.hpp"
#include "locate.hpp"
#include "model_recording.hpp"
#include "observables.hpp"
#include "recording.hpp"

namespace diagnose {

const char* kDiagnoseUsage =
    R"(usage: spheronizer record --config MODEL.toml --camera camera.toml [--set KEY=VALUE]... [--effect EFFECT=VALUE]...
                          [--out DIR] [--noise-seed N] [--piv]
       spheronizer record --from-liggghts FRAMES.dump --dt S --camera camera.toml [--plate-start-s T] [--z-offset-mm Z]
                          [--out DIR] [--noise-seed N]
       spheronizer diagnose --recording DIR --config MODEL.toml [--set KEY=VALUE]... [--out DIR] [--replicas N]
                            [--z-threshold Z] [--band-mm W] [--budget-min N] [--relax-s S] [--locate-only]

`record` runs MODEL.toml (the `run` format, over the embedded REF) with camera.toml's process
(ROT_rpm, LOAD_g, plate_start) and writes what its camera sees as a recording folder (default
out/record): camera.toml and tracks.csv (t, s, z, u_theta, u_z, depth, u_r, radius, track), or with
--piv the [piv] windows' vectors as piv/frame_NNNN.txt; the stated velocity noise is added.
--effect switches on one of the diagnosis's candidate effects at a value (its parameter's unit):
rolling_resistance, cohesion, size_distribution, wall_friction, plate_friction, particle_friction,
restitution, restitution_speed_dependence, stiffness, drag (a recording with a concealed effect).
--from-liggghts: the same camera and noise on another engine's frames instead of a model run (a
LIGGGHTS dump: id x y z vx vy vz ... radius, units si, every frame the camera takes): frame k is
the dump frame at timestep * S - T = camera.first_frame_s + k frame_interval_s (within half a
step); the dump's z plus Z mm is the recording's z (default 0: the dump's z = 0 is camera.toml's
z_zero).

`diagnose` reads a recording folder (camera.toml and tracks.csv or piv/frame_NNNN.txt, units from
the headers), runs --replicas packings of MODEL.toml (default 3, seeds run.seed, +1, ...) with
the same camera at the recording's times since the plate started (where camera.toml's process
differs from MODEL.toml's, the recording's stands and the report says so), computes the same
observables from both (per height band of --band-mm, default 5 mm: seen per frame, mean and
spread of u_theta and u_z; height and speed quantiles; time correlations), their uncertainty
(recording: moving-block bootstrap over frames; model: the replicas), and writes into DIR
(default out/diagnosis) located.csv, diagnosis.json (verdict clean | mismatch, located),
report.md and fig_located.png. --z-threshold (default 4) is where an observable differs.
A mismatch is then explained (not with --locate-only): from packing 1's state at its first frame
the baseline is continued and each candidate effect switched on (rolling resistance, cohesion, a
size spread (filled anew), wall, plate and pellet friction, restitution, its dependence on the
impact, stiffness, drag), each run --relax-s (default 0.4 s) before its frames; the candidates are
ranked by how much of the discrepancy their signature explains, the leader (or a pair) fitted
with real runs on the first half of the frames and checked on the second half; improved_model.toml,
before_after.csv and fig_before_after.png are written. Progress and ETA on stderr; --budget-min
(default 30) stops a diagnosis that would run longer.
)";

namespace {

using Clock = std::chrono::steady_clock;

std::string num(double v) { return std::isfinite(v) ? dem_tools::shortest_decimal(v) : std::string("null"); }

struct Args {
  std::string command, config, camera, recording, out;
  std::vector<std::string> sets;
  std::vector<std::string> effects;  ///< record --effect EFFECT=VALUE (the candidate library's effects)
  std::uint64_t noise_seed = 1;
  bool piv = false;
  std::string from_liggghts;  ///< record: a LIGGGHTS dump's frames instead of a model run
  double dump_dt = 0, plate_start_s = 0, z_offset_mm = 0;
  int replicas = 3;
  double z_threshold = 4.0, band_mm = 5.0, budget_min = 30.0, relax_s = 0.4;
  bool locate_only = false;
};

dem::Result<Args> parse(const std::vector<std::string>& a) {
  Args r;
  r.command = a.at(0);
  r.out = r.command == "record" ? "out/record" : "out/diagnosis";
  auto bad = [](const std::string& m) { return dem::Status::error(dem::StatusCode::invalid_parameter, m); };
  for (std::size_t i = 1; i < a.size(); ++i) {
    const std::string& f = a[i];
    auto value = [&]() -> const std::string* { return i + 1 < a.size() ? &a[++i] : nullptr; };
    auto number = [&](double lo, double hi, double& out) -> dem::Status {
      const std::string* v = value();
      if (!v) return bad(f + " needs a value");
      char* end = nullptr;
      const double x = std::strtod(v->c_str(), &end);
      if (end == v->c_str() || *end || !(x >= lo && x <= hi))
        return bad(f + " = '" + *v + "': must be a number in [" + num(lo) + ", " + num(hi) + "]");
      out = x;
      return dem::Status::success();
    };
    dem::Status s;
    if (f == "--effect" && r.command == "record") {
      const std::string* v = value();
      if (!v) return bad("--effect needs EFFECT=VALUE");
      r.effects.push_back(*v);
    } else if (f == "--config" || f == "--camera" || f == "--recording" || f == "--out" || f == "--set") {
      const std::string* v = value();
      if (!v) return bad(f + " needs a value");
      if (f == "--config") r.config = *v;
      if (f == "--camera") r.camera = *v;
      if (f == "--recording") r.recording = *v;
      if (f == "--out") r.out = *v;
      if (f == "--set") r.sets.push_back(*v);
    } else if (f == "--from-liggghts" && r.command == "record") {
      const std::string* v = value();
      if (!v) return bad("--from-liggghts needs a dump file");
      r.from_liggghts = *v;
    } else if (f == "--dt" && r.command == "record") {
      s = number(1e-9, 1.0, r.dump_dt);
    } else if (f == "--plate-start-s" && r.command == "record") {
      s = number(0, 1e6, r.plate_start_s);
    } else if (f == "--z-offset-mm" && r.command == "record") {
      s = number(-1000, 1000, r.z_offset_mm);
    } else if (f == "--piv" && r.command == "record") {
      r.piv = true;
    } else if (f == "--noise-seed" && r.command == "record") {
      double x = 0;
      s = number(0, 1e15, x);
      r.noise_seed = static_cast<std::uint64_t>(x);
    } else if (f == "--replicas" && r.command == "diagnose") {
      double x = 0;
      s = number(1, 20, x);
      r.replicas = static_cast<int>(x);
    } else if (f == "--z-threshold" && r.command == "diagnose") {
      s = number(0.5, 100, r.z_threshold);
    } else if (f == "--band-mm" && r.command == "diagnose") {
      s = number(0.5, 100, r.band_mm);
    } else if (f == "--relax-s" && r.command == "diagnose") {
      s = number(0, 10, r.relax_s);
    } else if (f == "--locate-only" && r.command == "diagnose") {
      r.locate_only = true;
    } else if (f == "--budget-min" && r.command == "diagnose") {
      s = number(1, 1e4, r.budget_min);
    } else {
      return bad("unknown option '" + f + "' for " + r.command);
    }
    if (!s.ok()) return s;
  }
  if (!r.from_liggghts.empty()) {
    if (r.dump_dt <= 0) return bad("record --from-liggghts needs --dt S (the dump's time step, s)");
    if (!r.config.empty() || !r.effects.empty() || !r.sets.empty() || r.piv)
      return bad("record --from-liggghts takes no --config, --set, --effect or --piv (the frames are the dump's)");
    if (r.camera.empty()) return bad("record needs --camera camera.toml");
    return r;
  }
  if (r.config.empty()) return bad(r.command + " needs --config MODEL.toml");
  if (r.command == "record" && r.camera.empty()) return bad("record needs --camera camera.toml");
  if (r.command == "diagnose" && r.recording.empty()) return bad("diagnose needs --recording DIR");
  return r;
}

dem::Result<spheronizer::Config> model_config(const Args& a) {
  spheronizer::Config c;
  if (auto s = spheronizer::apply_toml(c, spheronizer::ref_toml(), "REF"); !s.ok()) return s;
  if (auto s = spheronizer::apply_toml_file(c, a.config); !s.ok()) return s;
  for (const std::string& kv : a.sets)
    if (auto s = spheronizer::apply_set(c, kv); !s.ok()) return s;
  if (auto s = spheronizer::check_config(c); !s.ok()) return s;
  return c;
}

int record_from_dump(const Args& a, const std::function<void(const std::string&)>& progress) {
  auto fail = [&](const std::string& m) {
    progress("spheronizer: " + m);
    return 1;
  };
  auto cam = read_camera(a.camera);
  if (!cam) return fail(cam.status().message);
  DumpRecordingOptions o;
  o.dt = a.dump_dt;
  o.t_plate_start = a.plate_start_s;
  o.z_offset = 1e-3 * a.z_offset_mm;
  o.noise_seed = a.noise_seed;
  auto r = record_from_liggghts_dump(a.from_liggghts, *cam, o);
  if (!r) return fail(r.status().message);
  if (auto s = write_recording(*r, a.out); !s.ok()) return fail(s.message);
  std::size_t seen = 0;
  for (const Frame& f : r->frames) seen += f.seen.size();
  progress("record: " + std::to_string(cam->frames) + " frames of " + a.from_liggghts + " (" + std::to_string(seen) +
           " sightings) through the camera; the recording in " + a.out);
  return 0;
}

int record(const Args& a, const std::function<void(const std::string&)>& progress) {
  if (!a.from_liggghts.empty()) return record_from_dump(a, progress);
  auto c = model_config(a);
  if (!c) {
    progress("spheronizer: " + c.status().message);
    return 1;
  }
  auto cam = read_camera(a.camera);
  if (!cam) {
    progress("spheronizer: " + cam.status().message);
    return 1;
  }
  for (const std::string& line : apply_recording_process(*c, *cam)) progress("record: " + line);
  // concealed effects, by the candidate library's names (the generator of concealed-effect recordings)
  for (const std::string& e : a.effects) {
    const std::size_t eq = e.find('=');
    char* end = nullptr;
    const double value = eq == std::string::npos ? 0.0 : std::strtod(e.c_str() + eq + 1, &end);
    if (eq == std::string::npos || end == e.c_str() + eq + 1 || *end) {
      progress("spheronizer: --effect '" + e + "': expected EFFECT=VALUE, e.g. plate_friction=0.4");
      return 2;
    }
    const std::string name = e.substr(0, eq);
    const std::vector<Candidate> lib = candidate_library(*c);
    const auto k = std::find_if(lib.begin(), lib.end(), [&](const Candidate& x) { return x.effect == name; });
    if (k == lib.end()) {
      std::string known;
      for (const Candidate& x : lib) known += (known.empty() ? "" : ", ") + x.effect;
      progress("spheronizer: --effect '" + name + "' is not one of this model's effects (" + known + ")");
      return 2;
    }
    auto with = with_candidate(*c, *k, value);
    if (!with) {
      progress("spheronizer: --effect: " + with.status().message);
      return 1;
    }
    *c = *with;
    progress("record: concealed effect " + name + ": " + k->parameter + " = " + num(value) + " " + k->unit);
  }
  ModelRecordingOptions o;
  o.noise_seed = a.noise_seed;
  o.piv_like = a.piv;
  o.progress = progress;
  auto r = record_model(*c, *cam, o);
  if (!r) {
    progress("spheronizer: " + r.status().message);
    return 1;
  }
  if (auto s = write_recording(r->recording, a.out); !s.ok()) {
    progress("spheronizer: " + s.message);
    return 1;
  }
  if (auto s = dem_tools::write_file_atomically(a.out + "/model.toml", spheronizer::to_toml(*c)); !s.ok()) {
    progress("spheronizer: " + s.message);
    return 1;
  }
  progress("record: " + std::to_string(r->particles) + " pellets" +
           (c->quarter_wedge ? " (the quarter wedge: " + std::to_string(4 * r->particles) + " in the vessel)" : "") +
           ", " + std::to_string(r->lost_particles) + " lost, " + std::to_string(cam->frames) + " frames in " +
           num(std::round(r->wall_time_s * 10) / 10) + " s wall time; the recording in " + a.out +
           " (the model as model.toml beside it)");
  return 0;
}

int diagnose_recording(const Args& a, const std::function<void(const std::string&)>& progress) {
  auto fail = [&](const std::string& m) {
    progress("spheronizer: " + m);
    return 1;
  };
  auto rec = read_recording(a.recording);
  if (!rec) return fail(rec.status().message);
  auto c = model_config(a);
  if (!c) return fail(c.status().message);
  const std::vector<std::string> notes = apply_recording_process(*c, rec->camera);
  for (const std::string& line : notes) progress("diagnose: " + line);
  if (auto s = check_against_vessel(rec->camera, c->vessel_radius, c->lid_height + recording_z_offset(*c, rec->camera));
      !s.ok())
    return fail(s.message);
  DiagnosisOptions o;
  o.out = a.out;
  o.model_path = a.config;
  o.replicas = a.replicas;
  o.z_threshold = a.z_threshold;
  o.band_mm = a.band_mm;
  o.budget_min = a.budget_min;
  o.relax_s = a.relax_s;
  o.explain = !a.locate_only;
  o.progress = progress;
  if (auto s = run_diagnosis(*rec, *c, notes, o); !s.ok()) return fail(s.message);
  return 0;
}

}  // namespace

int run_command(const std::vector<std::string>& args, const std::function<void(const std::string&)>& progress) {
  auto a = parse(args);
  if (!a) {
    progress("spheronizer: " + a.status().message + "\n" + kDiagnoseUsage);
    return 2;
  }
  return a->command == "record" ? record(*a, progress) : diagnose_recording(*a, progress);
}

}  // namespace diagnose

#include "diagnose_command.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "atomic_file.hpp"
#include "config.hpp"
#include "locate.hpp"
#include "model_recording.hpp"
#include "observables.hpp"
#include "recording.hpp"

namespace diagnose {

const char* kDiagnoseUsage =
    R"(usage: spheronizer record --config MODEL.toml --camera camera.toml [--set KEY=VALUE]... [--out DIR] [--noise-seed N] [--piv]
       spheronizer diagnose --recording DIR --config MODEL.toml [--set KEY=VALUE]... [--out DIR] [--replicas N]
                            [--z-threshold Z] [--band-mm W] [--budget-min N]

`record` runs MODEL.toml (the `run` format, over the embedded REF) with camera.toml's process
(ROT_rpm, LOAD_g, plate_start) and writes what its camera sees as a recording folder (default
out/record): camera.toml and tracks.csv (t, s, z, u_theta, u_z, depth, u_r, radius, track), or with
--piv the [piv] windows' vectors as piv/frame_NNNN.txt; the stated velocity noise is added.

`diagnose` reads a recording folder (camera.toml and tracks.csv or piv/frame_NNNN.txt, units from
the headers), runs --replicas packings of MODEL.toml (default 3, seeds run.seed, +1, ...) with
the same camera at the recording's times since the plate started (where camera.toml's process
differs from MODEL.toml's, the recording's stands and the report says so), computes the same
observables from both (per height band of --band-mm, default 5 mm: seen per frame, mean and
spread of u_theta and u_z; height and speed quantiles; time correlations), their uncertainty
(recording: moving-block bootstrap over frames; model: the replicas), and writes into DIR
(default out/diagnosis) located.csv, diagnosis.json (verdict clean | mismatch, located),
report.md and fig_located.png. --z-threshold (default 4) is where an observable differs.
)";

namespace {

using Clock = std::chrono::steady_clock;

std::string num(double v) { return std::isfinite(v) ? dem_tools::shortest_decimal(v) : std::string("null"); }

std::string json_string(const std::string& s) {
  std::string o = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') o += '\\';
    if (ch == '\n') {
      o += "\\n";
      continue;
    }
    o += ch;
  }
  return o + "\"";
}

struct Args {
  std::string command, config, camera, recording, out;
  std::vector<std::string> sets;
  std::uint64_t noise_seed = 1;
  bool piv = false;
  int replicas = 3;
  double z_threshold = 4.0, band_mm = 5.0, budget_min = 30.0;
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
    if (f == "--config" || f == "--camera" || f == "--recording" || f == "--out" || f == "--set") {
      const std::string* v = value();
      if (!v) return bad(f + " needs a value");
      if (f == "--config") r.config = *v;
      if (f == "--camera") r.camera = *v;
      if (f == "--recording") r.recording = *v;
      if (f == "--out") r.out = *v;
      if (f == "--set") r.sets.push_back(*v);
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
    } else if (f == "--budget-min" && r.command == "diagnose") {
      s = number(1, 1e4, r.budget_min);
    } else {
      return bad("unknown option '" + f + "' for " + r.command);
    }
    if (!s.ok()) return s;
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

int record(const Args& a, const std::function<void(const std::string&)>& progress) {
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
  progress("record: " + std::to_string(r->particles) + " pellets, " + std::to_string(r->lost_particles) + " lost, " +
           std::to_string(cam->frames) + " frames in " + num(std::round(r->wall_time_s * 10) / 10) +
           " s wall time; the recording in " + a.out + " (the model as model.toml beside it)");
  return 0;
}

int diagnose_recording(const Args& a, const std::function<void(const std::string&)>& progress) {
  const auto t0 = Clock::now();
  auto fail = [&](const std::string& m) {
    progress("spheronizer: " + m);
    return 1;
  };
  auto rec = read_recording(a.recording);
  if (!rec) return fail(rec.status().message);
  auto c = model_config(a);
  if (!c) return fail(c.status().message);
  const std::vector<std::string> process_notes = apply_recording_process(*c, rec->camera);
  for (const std::string& line : process_notes) progress("diagnose: " + line);
  if (auto s = check_against_vessel(rec->camera, c->vessel_radius, c->lid_height); !s.ok()) return fail(s.message);
  std::error_code ec;
  std::filesystem::create_directories(a.out, ec);
  if (ec) return fail("--out '" + a.out + "': " + ec.message());

  ObservableOptions opt;
  opt.bands = default_bands(rec->camera, 1e-3 * a.band_mm);
  if (!rec->camera.has_piv) {  // tracks: the bands reach up to where 99 % of the recording's pellets were seen
    std::vector<double> z;
    for (const Frame& f : rec->frames)
      for (const Seen& s : f.seen) z.push_back(s.z);
    if (!z.empty()) {
      std::sort(z.begin(), z.end());
      const double top = std::min(c->lid_height, z[static_cast<std::size_t>(0.99 * static_cast<double>(z.size() - 1))]);
      const double w = 1e-3 * a.band_mm;
      while (opt.bands.edges.back() + 1e-12 < top) opt.bands.edges.push_back(opt.bands.edges.back() + w);
    }
  }
  const double interval = rec->camera.frame_interval;
  const auto block_of = [&](const std::vector<Frame>& f) {
    return static_cast<std::uint32_t>(std::ceil(2.0 * integrated_correlation_frames(f)));
  };
  const ObservableSet rec_obs = compute_observables(rec->frames, interval, opt);
  const std::uint32_t rec_block = block_of(rec->frames);
  const std::vector<double> rec_sd = bootstrap_sd(rec->frames, interval, opt, rec_block, 200, 1);

  std::vector<ObservableSet> model_obs;
  std::vector<std::vector<double>> model_sd;
  std::vector<double> replica_wall;
  std::uint64_t lost = 0;
  for (int k = 0; k < a.replicas; ++k) {
    spheronizer::Config ck = *c;
    ck.seed = c->seed + static_cast<unsigned>(k);
    ModelRecordingOptions o;
    o.noise_seed = 1000 + static_cast<std::uint64_t>(k);
    o.piv_like = rec->kind == RecordingKind::piv;
    o.progress = [&](const std::string& line) {
      progress("replica " + std::to_string(k + 1) + "/" + std::to_string(a.replicas) + line);
    };
    const double spent = std::chrono::duration<double>(Clock::now() - t0).count();
    if (k > 0)
      progress("diagnose: replica " + std::to_string(k + 1) + " of " + std::to_string(a.replicas) + ", ETA " +
               num(std::round(spent / k * (a.replicas - k))) + " s");
    if (spent / 60.0 > a.budget_min)
      return fail("the budget of " + num(a.budget_min) + " min is spent before replica " + std::to_string(k + 1));
    auto m = record_model(ck, rec->camera, o);
    if (!m) return fail(m.status().message);
    lost += m->lost_particles;
    replica_wall.push_back(m->wall_time_s);
    model_obs.push_back(compute_observables(m->recording.frames, interval, opt));
    model_sd.push_back(bootstrap_sd(m->recording.frames, interval, opt, block_of(m->recording.frames), 200, 2 + k));
    if (auto s = write_recording(m->recording, a.out + "/replica_" + std::to_string(k + 1)); !s.ok())
      return fail(s.message);
  }
  auto located = locate(rec_obs, rec_sd, model_obs, model_sd, a.z_threshold);
  if (!located) return fail(located.status().message);
  if (auto s = write_located_csv(*located, a.out + "/located.csv"); !s.ok()) return fail(s.message);
  {  // the speed distributions side by side (for the figure and a spreadsheet)
    dem_tools::AtomicFile f(a.out + "/speed_distribution.csv");
    f << "speed_m_s,recording";
    for (int k = 0; k < a.replicas; ++k) f << ",model_" << k + 1;
    f << "\n";
    std::size_t n = rec_obs.speed_density.size();
    for (const auto& m : model_obs) n = std::max(n, m.speed_density.size());
    for (std::size_t b = 0; b < n; ++b) {
      f << num((static_cast<double>(b) + 0.5) * opt.speed_bin) << ","
        << num(b < rec_obs.speed_density.size() ? rec_obs.speed_density[b] : 0.0);
      for (const auto& m : model_obs) f << "," << num(b < m.speed_density.size() ? m.speed_density[b] : 0.0);
      f << "\n";
    }
    if (auto s = f.commit(); !s.ok()) return fail(s.message);
  }
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  const bool clean = located->clean();
  {
    dem_tools::AtomicFile f(a.out + "/diagnosis.json");
    f << "{\n  \"verdict\": \"" << (clean ? "clean" : "mismatch") << "\",\n  \"z_threshold\": " << num(a.z_threshold)
      << ",\n  \"recording\": " << json_string(a.recording) << ",\n  \"model\": " << json_string(a.config)
      << ",\n  \"process_from_recording\": [";
    for (std::size_t i = 0; i < process_notes.size(); ++i) f << (i ? ", " : "") << json_string(process_notes[i]);
    f << "],\n  \"located\": [";
    bool first = true;
    for (const Comparison& r : located->rows) {
      if (!r.differs) continue;
      f << (first ? "\n" : ",\n") << "    {\"observable\": " << json_string(r.name)
        << ", \"band\": " << json_string(r.band) << ", \"unit\": " << json_string(r.unit)
        << ", \"recording\": " << num(r.recording) << ", \"model\": " << num(r.model) << ", \"sigma\": " << num(r.sigma)
        << ", \"z\": " << num(r.z) << "}";
      first = false;
    }
    f << (first ? "" : "\n  ") << "],\n  \"observables_compared\": " << located->rows.size()
      << ",\n  \"recording_speed_modes_m_s\": [";
    for (std::size_t i = 0; i < rec_obs.speed_modes.size(); ++i) f << (i ? ", " : "") << num(rec_obs.speed_modes[i]);
    f << "],\n  \"model_speed_modes_m_s\": [";
    for (std::size_t i = 0; i < model_obs[0].speed_modes.size(); ++i)
      f << (i ? ", " : "") << num(model_obs[0].speed_modes[i]);
    f << "],\n  \"bootstrap_block_frames\": " << rec_block << ",\n  \"replicas\": " << a.replicas
      << ",\n  \"simulations\": " << a.replicas << ",\n  \"lost_particles\": " << lost
      << ",\n  \"wall_time_s\": " << num(wall)
      << ",\n  \"stage\": \"locate (the explanation by candidate effects is not built yet)\"\n}\n";
    if (auto s = f.commit(); !s.ok()) return fail(s.message);
  }
  {
    dem_tools::AtomicFile f(a.out + "/report.md");
    f << "# Diagnosis of " << a.recording << " against " << a.config << "\n\n";
    f << "**Verdict: " << (clean ? "clean" : "mismatch") << "** — " << located->differing() << " of "
      << located->rows.size() << " observables differ beyond |z| > " << num(a.z_threshold) << ".\n\n";
    for (const std::string& line : process_notes) f << "- " << line << "\n";
    f << "- Model: " << a.replicas << " packings (seeds " << c->seed << "-" << c->seed + a.replicas - 1
      << "), the recording's camera with its noise; " << lost << " pellets lost.\n";
    f << "- Recording: " << rec->frames.size() << " frames every " << num(interval) << " s from "
      << num(rec->camera.first_frame) << " s after the plate started; bootstrap blocks of " << rec_block
      << " frames.\n\n";
    f << "| observable | band | recording | model | sigma | z |\n|---|---|---|---|---|---|\n";
    for (const Comparison& r : located->rows)
      if (r.differs)
        f << "| " << r.name << " | " << r.band << " | " << num(r.recording) << " | " << num(r.model) << " | "
          << num(r.sigma) << " | " << num(std::round(r.z * 100) / 100) << " |\n";
    if (clean) f << "\nNothing differs beyond the uncertainty: nothing is named.\n";
    f << "\nAll observables: located.csv; figure: fig_located.png.\n";
    if (auto s = f.commit(); !s.ok()) return fail(s.message);
  }
  const std::string plot = std::string("/usr/bin/python3 ") + DEM_TOOLS_DIR + "/plot_diagnosis.py '" + a.out + "'";
  if (std::system(plot.c_str()) != 0)
    progress("spheronizer: warning: fig_located.png not drawn; the results are complete");
  progress("diagnose: " + std::string(clean ? "clean" : "mismatch") + ", " + std::to_string(located->differing()) +
           " observables differ; " + std::to_string(a.replicas) + " simulations, " + num(std::round(wall)) +
           " s wall time; results in " + a.out);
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

// spheronizer run [--config FILE] [--set KEY=VALUE]... [--out DIR]
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "calibrate.hpp"
#include "config.hpp"
#include "diagnose_command.hpp"
#include "piv_run.hpp"
#include "run.hpp"
#include "sweep.hpp"
#include "ranks.hpp"

namespace {
const char* kUsage =
    R"(usage: spheronizer run [--config FILE] [--set KEY=VALUE]... [--out DIR] [--restart FILE] [--no-figures]
       spheronizer sweep [--out DIR] [--only CASE,...] [--config FILE] [--set KEY=VALUE]...
       spheronizer piv [--config FILE] [--set KEY=VALUE]... [--out DIR] [--measured CSV]
       spheronizer calibrate compression FILE... [--out DIR] [--damping Z] [--cor E] [--match-restitution K2|damping]
                         [--density KG_M3] [--sim-speed MM_S] [--no-simulation] [--no-figures]
       spheronizer config [--config FILE] [--set KEY=VALUE]...   (prints the resolved TOML)
       spheronizer record | diagnose ...   (a model's wall camera as a recording; a recording against a model:
                                            `spheronizer diagnose --help`)

Runs the seed's spheronizer case: the embedded REF configuration (600 g of r = 2 mm pellets at
1000 rpm on the cross-hatched plate), overridden by FILE (any subset of its keys) and by --set
(ROT, LOAD, PS, CoR, ST, CoF, average_s, threads, or any section.key). Writes summary.json,
fields.csv, plate_profile.csv, wall_profile.csv, config.toml, particles.pvd with vtu/ snapshots and
fig_*.png (not with --no-figures) into DIR (default out/run). Every run.restart_every_s of simulated
time it writes DIR/restart.bin; `--restart DIR/restart.bin` (with the same configuration) continues
a stopped or crashed run with the same bits, on any kernel path and thread count.

`sweep` runs REF and the twelve variations of the seed's Table 2 into DIR/<case>/ (default out/run),
cheapest first, keeping finished cases, and writes DIR/table3.csv, table4.csv and directions.csv.

`piv` runs the case of the seed's PIV comparison (Fig. 12: 750 rpm, 900 g; default out/piv) with
a camera on a sector of the wall (keys piv.*: sector, field of view, first-layer gap, delta_r
list, frame rate, mode = particles | piv, window, bins) and writes piv_distribution.csv,
piv_modes.csv, piv_summary.json, piv_curve_<dr>mm.csv and fig_piv.png. --measured CSV (columns
velocity m/s, density, one header line) overlays a measured distribution and reports its modes
and distances (total variation, Wasserstein) to each curve.

`calibrate compression` reads Texture Analyzer compression records (CSV: displacement mm, force N,
optional time s; or the analyser's text export with units in its column header) and writes, into
DIR (default out/calibration): table1.csv (the seed's Table 1 layout), pellets.csv (one row per
record: toe, K1, K2, delta_0, breakage, strength 4 F_b/(pi d^2), e = sqrt(K1/K2) and the energy e),
contact.toml (ST, ST_wall = 2 ST by the half-contact picture, CoR, PS: `run --config` takes it),
calibration.json, curves/*.csv and fig_pellet_*.png: each record beside its fit and its simulated
test (one DEM sphere between platens at the test speed), and the impact restitution with the
viscous term (--damping); --match-restitution adjusts K2 (CoR) or the damping to meet the e
(damping can only lower it: give the contact a higher eq. 4 e with --cor, e.g. for a longer step).
)";
}  // namespace

namespace {
/// Runs one of the tools' figure scripts with Debian's matplotlib; a failure is a warning.
void draw_figures(const std::string& script, const std::string& dir) {
  const std::string plot = std::string("/usr/bin/python3 ") + DEM_TOOLS_DIR + "/" + script + " '" + dir + "'";
  if (const int rc = std::system(plot.c_str()); rc != 0) {  // a wait status: exit code in bits 8-15, signal in 0-6
    const int code = rc == -1 ? -1 : (rc & 0x7f) ? 128 + (rc & 0x7f) : (rc >> 8) & 0xff;
    const std::string why =
        code == -1    ? "no shell could be started"
        : code == 127 ? "/usr/bin/python3 was not found"
        : code == 3   ? script +
                          " could not import matplotlib or numpy (Debian: "
                          "python3-matplotlib, python3-numpy)"
                    : script + " failed with exit code " + std::to_string(code) + " (its messages are above)";
    std::fprintf(stderr, "spheronizer: warning: figures not drawn: %s; the results in %s are complete\n", why.c_str(),
                 dir.c_str());
  }
}
}  // namespace

namespace {
int run_main(const std::vector<std::string>& args);
}

// Under mpirun (diagnose and sweep share their simulations over the ranks): MPI started first, and
// a rank that fails ends them all rather than leave them waiting.
int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (const std::string p = dem_tools::Ranks::launch_problem(); !p.empty()) {
    std::fprintf(stderr, "spheronizer: %s\n", p.c_str());
    return 2;
  }
  dem_tools::Ranks& ranks = dem_tools::Ranks::world();
  if (ranks.size() > 1 && (args.empty() || (args[0] != "diagnose" && args[0] != "sweep"))) {
    if (ranks.root())
      std::fprintf(stderr,
                   "spheronizer: %s runs as one process; only diagnose and sweep share their simulations over "
                   "mpirun's ranks (run it without mpirun)\n",
                   args.empty() ? "(no command)" : args[0].c_str());
    return 2;
  }
  const int code = run_main(args);
  if (code != 0 && ranks.size() > 1) ranks.abort_all(code);
  return code;
}

namespace {
int run_main(const std::vector<std::string>& args) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::fputs(kUsage, args.empty() ? stderr : stdout);
    return args.empty() ? 2 : 0;
  }
  const std::string command = args[0];
  if (command == "calibrate") {
    auto o = calibration::parse_calibrate_arguments({args.begin() + 1, args.end()});
    if (!o) {
      std::fprintf(stderr, "spheronizer: %s\n%s", o.status().message.c_str(), kUsage);
      return 2;
    }
    const dem::Status s = calibration::calibrate_compression(
        *o, [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); });
    if (!s.ok()) std::fprintf(stderr, "spheronizer: %s\n", s.message.c_str());
    return s.ok() ? 0 : 1;
  }
  if (command == "record" || command == "diagnose") {
    if (args.size() > 1 && (args[1] == "--help" || args[1] == "-h")) {
      std::fputs(diagnose::kDiagnoseUsage, stdout);
      return 0;
    }
    return diagnose::run_command(args, [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); });
  }
  if (command != "run" && command != "config" && command != "sweep" && command != "piv") {
    std::fprintf(stderr, "spheronizer: unknown command '%s'\n%s", command.c_str(), kUsage);
    return 2;
  }
  spheronizer::Config c;
  if (dem::Status s = spheronizer::apply_toml(c, spheronizer::ref_toml(), "REF"); !s.ok()) {
    std::fprintf(stderr, "spheronizer: %s\n", s.message.c_str());
    return 1;
  }
  if (command == "piv")
    if (dem::Status s = spheronizer::apply_toml(c, spheronizer::piv_case_toml(), "PIV case"); !s.ok()) {
      std::fprintf(stderr, "spheronizer: %s\n", s.message.c_str());
      return 1;
    }
  std::string measured;
  bool figures = true;
  for (std::size_t i = 1; i < args.size(); ++i) {
    auto value = [&](const char* flag) -> const std::string* {
      if (i + 1 >= args.size()) {
        std::fprintf(stderr, "spheronizer: %s needs a value\n", flag);
        return nullptr;
      }
      return &args[++i];
    };
    dem::Status s;
    if (args[i] == "--help" || args[i] == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (args[i] == "--config") {
      const std::string* f = value("--config");
      if (!f) return 2;
      s = spheronizer::apply_toml_file(c, *f);
    } else if (args[i] == "--set") {
      const std::string* kv = value("--set");
      if (!kv) return 2;
      s = spheronizer::apply_set(c, *kv);
    } else if (args[i] == "--restart") {
      const std::string* f = value("--restart");
      if (!f) return 2;
      c.restart_from = *f;
    } else if (args[i] == "--measured" && command == "piv") {
      const std::string* f = value("--measured");
      if (!f) return 2;
      measured = *f;
    } else if (args[i] == "--no-figures" && command == "run") {
      figures = false;
    } else if (args[i] == "--only" && command == "sweep") {
      if (!value("--only")) return 2;
    } else if (args[i] == "--out") {
      const std::string* d = value("--out");
      if (!d) return 2;
      s = spheronizer::apply_set(c, "run.out_dir=" + *d);
    } else {
      std::fprintf(stderr, "spheronizer: unknown option '%s'\n%s", args[i].c_str(), kUsage);
      return 2;
    }
    if (!s.ok()) {
      std::fprintf(stderr, "spheronizer: %s\n", s.message.c_str());
      return 1;
    }
  }
  // the whole configuration is checked once, after every file and --set: their order does not matter
  if (dem::Status s = spheronizer::check_config(c); !s.ok()) {
    std::fprintf(stderr, "spheronizer: %s\n", s.message.c_str());
    return 1;
  }
  if (const unsigned hw = std::thread::hardware_concurrency(); hw > 0 && c.threads > static_cast<int>(hw))
    std::fprintf(stderr,
                 "spheronizer: note: run.threads = %d is more than the %u hardware threads of this machine; the "
                 "results are the same, the run is slower than with %u\n",
                 c.threads, hw, hw);
  if (command == "sweep") {
    std::vector<std::string> only;
    for (std::size_t i = 1; i + 1 < args.size(); ++i)
      if (args[i] == "--only")
        for (std::stringstream list(args[i + 1]); list.good();) {
          std::string name;
          std::getline(list, name, ',');
          if (!name.empty()) only.push_back(name);
        }
    const dem::Status s = spheronizer::sweep(
        c, c.out_dir, only, [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); });
    if (!s.ok()) std::fprintf(stderr, "spheronizer: %s\n", s.message.c_str());
    if (s.ok() && dem_tools::Ranks::world().root())
      draw_figures("plot_sweep_shapes.py", c.out_dir);  // the tori side by side (the root's, under mpirun)
    return s.ok() ? 0 : 1;
  }
  if (command == "piv") {
    const dem::Status s =
        spheronizer::run_piv(c, measured, [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); });
    if (!s.ok()) std::fprintf(stderr, "spheronizer: %s\n", s.message.c_str());
    return s.ok() ? 0 : 1;
  }
  if (command == "config") {
    std::fputs(spheronizer::to_toml(c).c_str(), stdout);
    return 0;
  }
  auto r = spheronizer::run(c, [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); });
  if (!r) {
    std::fprintf(stderr, "spheronizer: %s\n", r.status().message.c_str());
    return 1;
  }
  if (!r->finished) return 0;  // stopped by stop_after_s: a restart file is in the out dir
  std::fprintf(stderr, "spheronizer: done in %.1f s wall time, results in %s\n", r->wall_time_s, c.out_dir.c_str());
  if (!figures) return 0;
  draw_figures("plot_spheronizer.py", c.out_dir);  // figures like the seed's Figs 4-10
  return 0;
}
}  // namespace

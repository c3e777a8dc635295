// End-to-end spheronizer benchmarks: the REF case (Walton-Braun, seed parameters) in its spun-up
// state at 300, 600, 900 and 1200 g, on the analytic cross-hatched plate, the same plate as an STL
// mesh and a flat plate, 1 and 2 threads, reference and production (automatic) paths. Particle-
// steps per second, ns per particle-step per core, contacts per particle.
//
// The spun-up states (0.2 s settling on the static plate, then 0.5 s at 1000 rpm: the torus flows,
// as the peer deck's timing state) are made once and cached in build/bench-cache/; making one
// costs about 1.5 min per 600 g on 2 cores.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "bench_main.hpp"
#include "config.hpp"
#include "run.hpp"

namespace {

// "peer": the analytic hatched plate under the peer comparison's law and step (LIGGGHTS' hooke,
// e 0.25, mu 1, dt 1.8561093e-5 s, skin 3 mm, the deck's lid; bench/peer_engine.cpp), spun up by us
const char* kPlates[] = {"hatched", "stl", "flat", "peer"};

spheronizer::Config config_for(int load_g, const std::string& plate, int threads) {
  spheronizer::Config c;
  dem::Status s = spheronizer::apply_toml(c, spheronizer::ref_toml(), "REF");
  if (s.ok()) s = spheronizer::apply_set(c, "LOAD=" + std::to_string(load_g));
  if (s.ok()) s = spheronizer::apply_set(c, "threads=" + std::to_string(threads));
  if (s.ok() && plate == "stl") {  // the file first: plate = "stl" needs it
    const std::string stl = std::string(DEM_BENCH_CACHE) + "/plate_hatched.stl";
    if (!std::filesystem::exists(stl)) {
      std::filesystem::create_directories(DEM_BENCH_CACHE);
      const std::string cmd =
          std::string("python3 ") + DEM_TOOLS_DIR + "/make_plate_stl.py hatched " + stl + " > /dev/null";
      if (std::system(cmd.c_str()) != 0) throw std::runtime_error("cannot make " + stl);
    }
    s = spheronizer::apply_set(c, "geometry.plate_stl=" + stl);
  }
  if (plate == "peer") {  // DEM_PEER_SKIN_MM: the skin, as bench/peer_engine.cpp reads it (3 mm)
    const std::string skin = std::getenv("DEM_PEER_SKIN_MM") ? std::getenv("DEM_PEER_SKIN_MM") : "3.0";
    for (const std::string& kv :
         {std::string("material.model=hooke"), std::string("CoR=0.25"), std::string("CoF=1.0"),
          std::string("time.dt=1.8561093e-5"), "time.skin=" + skin, std::string("geometry.lid_height=238.5")})
      if (s.ok()) s = spheronizer::apply_set(c, kv);
  }
  // DEM_BENCH_SKIN_MM: the other cases' skin (default: the run's, 1.5 PS), to measure the skin's trade-off
  if (plate != "peer" && std::getenv("DEM_BENCH_SKIN_MM") && s.ok())
    s = spheronizer::apply_set(c, std::string("time.skin=") + std::getenv("DEM_BENCH_SKIN_MM"));
  if (s.ok()) s = spheronizer::apply_set(c, "geometry.plate=" + std::string(plate == "peer" ? "hatched" : plate));
  if (!s.ok()) throw std::runtime_error(s.message);
  return c;
}

std::string state_path(int load_g, const std::string& plate) {
  return std::string(DEM_BENCH_CACHE) + "/spheronizer_" + plate + "_" + std::to_string(load_g) + "g.state";
}

/// The cached spun-up state, made if missing or if this build's vessel refuses it (a state of
/// another world layout, e.g. written before the plate had a material of its own), 2 threads.
void ensure_state(int load_g, const std::string& plate) {
  const std::string path = state_path(load_g, plate);
  if (std::filesystem::exists(path)) {
    auto v = spheronizer::build_vessel(config_for(load_g, plate, 2));
    std::ifstream in(path, std::ios::binary);
    if (!v) throw std::runtime_error(v.status().message);
    const dem::Status s = v->world.read_state(in);
    if (s.ok()) return;
    std::fprintf(stderr, "  bench-cache: %s is refused (%s): made again\n", path.c_str(), s.message.c_str());
  }
  std::filesystem::create_directories(DEM_BENCH_CACHE);
  spheronizer::Config c = config_for(load_g, plate, 2);
  auto v = spheronizer::build_vessel(c);
  if (!v) throw std::runtime_error(v.status().message);
  if (dem::Status s = spheronizer::fill(*v, c); !s.ok()) throw std::runtime_error(s.message);
  const auto t0 = std::chrono::steady_clock::now();
  auto advance = [&](double seconds) {
    const auto n = static_cast<std::uint64_t>(std::llround(seconds / v->world.time_step()));
    for (std::uint64_t done = 0; done < n;) {
      const dem::StepStatus st = v->world.advance_steps(std::min<std::uint64_t>(20000, n - done));
      if (!st.ok()) throw std::runtime_error(st.status.message);
      done += st.steps_done;
      std::fprintf(stderr, "  bench-cache %s %d g: t = %.3f s\n", plate.c_str(), load_g, v->world.time());
    }
  };
  advance(0.2);
  (void)v->world.set_wall_angular_velocity(v->plate, c.plate_rpm * 2.0 * M_PI / 60.0);
  advance(0.5);
  std::ofstream out(path + ".tmp", std::ios::binary);
  if (dem::Status s = v->world.write_state(out); !s.ok()) throw std::runtime_error(s.message);
  out.close();
  std::filesystem::rename(path + ".tmp", path);
  std::fprintf(stderr, "  bench-cache: %s made in %.0f s\n", path.c_str(),
               std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
}

// args: load [g], plate (0 hatched, 1 stl, 2 flat, 3 peer: hatched, the peer's hooke law and step), threads,
// path (0 reference, 1 automatic)
void BM_Spheronizer(benchmark::State& state) {
  const int load = static_cast<int>(state.range(0)), threads = static_cast<int>(state.range(2));
  const std::string plate = kPlates[state.range(1)];
  try {
    ensure_state(load, plate);
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  if (state.range(3) == 0)
    setenv("DEM_ISA", "reference", 1);
  else
    unsetenv("DEM_ISA");
  spheronizer::Config c = config_for(load, plate, threads);
  auto v = spheronizer::build_vessel(c);
  std::ifstream in(state_path(load, plate), std::ios::binary);
  if (!v) {
    state.SkipWithError(v.status().message.c_str());
    return;
  }
  if (const dem::Status s = v->world.read_state(in); !s.ok()) {
    state.SkipWithError(("cannot read the cached state: " + s.message).c_str());
    return;
  }
  dem::World& w = v->world;
  (void)w.advance_steps(20);  // lists, arena
  const double n = static_cast<double>(w.particles().size());
  std::uint64_t steps = 0;
  const dem::PhaseTimes p0 = w.phase_times();
  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : state) {
    const dem::StepStatus s = w.advance_steps(50);
    if (!s.ok()) {
      state.SkipWithError(s.status.message.c_str());
      break;
    }
    steps += s.steps_done;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double ps = n * static_cast<double>(steps);
  const dem::PhaseTimes p1 = w.phase_times();
  const double per_step = 1e6 / std::max<double>(1.0, static_cast<double>(steps));  // s -> us per step
  state.counters["upkeep_us_per_step"] = (p1.neighbour_upkeep - p0.neighbour_upkeep) * per_step;
  state.counters["rebuild_us_per_step"] = (p1.rebuild - p0.rebuild) * per_step;
  state.counters["pair_us_per_step"] = (p1.pair_contacts - p0.pair_contacts) * per_step;
  state.counters["wall_us_per_step"] = (p1.wall_contacts - p0.wall_contacts) * per_step;
  state.counters["integration_us_per_step"] = (p1.integration - p0.integration) * per_step;
  state.counters["rebuilds_per_1000_steps"] =
      1000.0 * static_cast<double>(p1.rebuilds - p0.rebuilds) / std::max<double>(1.0, static_cast<double>(steps));
  std::size_t pairs = 0, walls = 0;
  for (const dem::ContactView& k : w.contacts()) (k.kind == dem::ContactKind::particle_particle ? pairs : walls) += 1;
  state.counters["particles"] = n;
  state.counters["particle_steps_per_s"] = ps / wall;
  state.counters["ns_per_particle_step_per_core"] = 1e9 * wall * threads / ps;
  state.counters["pair_contacts_per_particle"] = 2.0 * static_cast<double>(pairs) / n;
  state.counters["wall_contacts_per_particle"] = static_cast<double>(walls) / n;
  state.counters["sim_s_per_wall_s"] = static_cast<double>(steps) * w.time_step() / wall;
  state.SetLabel(plate + " " + std::to_string(load) + " g " + w.kernel_path_name());
  unsetenv("DEM_ISA");
}
BENCHMARK(BM_Spheronizer)
    ->ArgNames({"load_g", "plate", "threads", "prod"})
    ->ArgsProduct({{300, 600, 900, 1200}, {0, 1, 2, 3}, {1, 2}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(1.0);

}  // namespace

DEM_BENCHMARK_MAIN()

// dem_peer_engine: our side of bench/peer_side_by_side.sh, on the peer deck's case and law.
//   dem_peer_engine spin   --dump SETTLED --plate hatched|stl|flat --threads T --spin-s S --out STATE
//   dem_peer_engine window --state STATE  --plate hatched|stl|flat --threads T --steps N [--path reference]
//   dem_peer_engine flow   --dump SETTLED --plate hatched|stl|stl-liggghts|flat --threads T --jitter-seed K --spin-s S
//                          --average-s A --frame-s F --out FRAMES.dump [--rpm R (the plate; default REF's 1000)]
// --plate stl: the cross-hatched plate as the deck's own triangles (--mesh, default meshes/plate_hatched.stl
// of the deck: its groove floor at z = 0, moved down 1.5 mm so its stud tops are at our z = 0), the rest
// as for the analytic plate. --plate flat-stl: the flat plate as the deck's triangles (meshes/plate_flat.stl,
// turning), so the flat case runs through the same feature-wall contact path as the cross-hatched one.
// --plate stl-liggghts: the deck's cross-hatched triangles as --plate stl, with LIGGGHTS 3.8's mesh
// contact (geometry.mesh_contact = liggghts: one contact per triangle, its edge and corner rules).
// `flow` (the same-flow comparison): the settled state with every coordinate moved by a uniform
// +-1e-9 m (seed K), S s of spin-up, then A s written as dump frames every F s in the deck's frame.
// The case: REF with LIGGGHTS' hooke law (material.model = hooke, the deck's Young's moduli, e 0.25,
// mu 1), its time step 1.8561093e-5 s (our skin: 3 mm, best at this step; LIGGGHTS keeps its 2 mm), its lid (0.24 m
// above the groove floor) and its settled state (a LIGGGHTS dump; the hatched deck's z = 0 is the groove floor, ours
// the stud tops). `spin` turns the plate on from angle 0 and writes the world state; `window` times N steps of it and
// prints one JSON line.
#include <chrono>
#include <cmath>
#include <vector>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <string>

#include "config.hpp"
#include "liggghts_dump.hpp"
#include "run.hpp"

namespace {
int fail(const std::string& m) {
  std::fprintf(stderr, "dem_peer_engine: %s\n", m.c_str());
  return 1;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return fail("usage: dem_peer_engine spin|window ...");
  const std::string cmd = argv[1];
  std::string dump, state, plate = "hatched", path, mesh = "meshes/plate_hatched.stl";
  int threads = 1;
  double spin_s = 0.5, average_s = 0.5, frame_s = 0.01;
  std::string rpm;  // the plate's speed [rpm]; REF's 1000 unless given
  unsigned jitter_seed = 0;
  long steps = 3000;
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--dump")
      dump = v;
    else if (k == "--state" || k == "--out")
      state = v;
    else if (k == "--plate")
      plate = v;
    else if (k == "--threads")
      threads = std::atoi(v.c_str());
    else if (k == "--spin-s")
      spin_s = std::atof(v.c_str());
    else if (k == "--steps")
      steps = std::atol(v.c_str());
    else if (k == "--path")
      path = v;
    else if (k == "--mesh")
      mesh = v;
    else if (k == "--average-s")
      average_s = std::atof(v.c_str());
    else if (k == "--frame-s")
      frame_s = std::atof(v.c_str());
    else if (k == "--rpm")
      rpm = v;
    else if (k == "--jitter-seed")
      jitter_seed = static_cast<unsigned>(std::atol(v.c_str()));
    else
      return fail("unknown option " + k);
  }
  if (plate != "hatched" && plate != "stl" && plate != "stl-liggghts" && plate != "flat" && plate != "flat-stl")
    return fail("--plate must be hatched, stl, stl-liggghts, flat or flat-stl");
  const bool liggghts_mesh = plate == "stl-liggghts";
  if (liggghts_mesh) plate = "stl";
  const bool hatched = plate == "hatched" || plate == "stl";
  const bool mesh_plate = plate == "stl" || plate == "flat-stl";
  if (plate == "flat-stl" && mesh == "meshes/plate_hatched.stl") mesh = "meshes/plate_flat.stl";
  spheronizer::Config c;
  dem::Status s = spheronizer::apply_toml(c, spheronizer::ref_toml(), "REF");
  if (s.ok() && mesh_plate) s = spheronizer::apply_set(c, "geometry.plate_stl=" + mesh);  // before plate = stl
  if (s.ok() && plate == "flat-stl") s = spheronizer::apply_set(c, "geometry.plate_stl_dz=0");
  if (s.ok() && liggghts_mesh) s = spheronizer::apply_set(c, "geometry.mesh_contact=liggghts");
  for (const std::string& kv : std::vector<std::string>{
           "material.model=hooke", "CoR=0.25", "CoF=1.0", "time.dt=1.8561093e-5",
           std::string("time.skin=") + (std::getenv("DEM_PEER_SKIN_MM") ? std::getenv("DEM_PEER_SKIN_MM") : "3.0"),
           "geometry.plate=" + std::string(mesh_plate ? "stl" : plate),
           std::string("threads=") + std::to_string(threads)})
    if (s.ok()) s = spheronizer::apply_set(c, kv);
  if (s.ok() && !rpm.empty()) s = spheronizer::apply_set(c, "process.ROT=" + rpm);
  // the deck's lid: 0.24 m above its z = 0 (the groove floor of the hatched plate, the flat plate)
  if (s.ok() && hatched) s = spheronizer::apply_set(c, "geometry.lid_height=238.5");
  if (!s.ok()) return fail(s.message);
  if (!path.empty()) setenv("DEM_ISA", path.c_str(), 1);
  c.initial_state = dump;
  c.initial_state_dz = hatched ? -0.0015 : 0.0;
  auto built = spheronizer::build_vessel(c);
  if (!built) return fail(built.status().message);
  spheronizer::Vessel& v = *built;
  if (cmd == "spin") {
    if (dump.empty() || state.empty()) return fail("spin needs --dump and --out");
    if (dem::Status l = spheronizer::load_initial_state(
            v, c, [](const std::string& m) { std::fprintf(stderr, "%s\n", m.c_str()); });
        !l.ok())
      return fail(l.message);
    if (dem::Status a = v.world.set_wall_angular_velocity(v.plate, c.plate_rpm * 2.0 * M_PI / 60.0); !a.ok())
      return fail(a.message);
    const auto t0 = std::chrono::steady_clock::now();
    const std::uint64_t n = static_cast<std::uint64_t>(std::llround(spin_s / v.world.time_step()));
    for (std::uint64_t done = 0; done < n;) {
      const dem::StepStatus st = v.world.advance_steps(std::min<std::uint64_t>(5000, n - done));
      if (!st.ok()) return fail(st.status.message);
      done += st.steps_done;
      std::fprintf(stderr, "  spin-up (ours): t = %.3f s of %.3f\n", v.world.time(), spin_s);
    }
    std::ofstream out(state, std::ios::binary);
    if (dem::Status w = v.world.write_state(out); !w.ok() || !out) return fail("cannot write " + state);
    std::fprintf(stderr, "dem_peer_engine: %zu particles spun up %.3f s in %.1f s wall, state in %s\n",
                 v.world.particles().size(), spin_s,
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), state.c_str());
    return 0;
  }
  if (cmd == "flow") {
    if (dump.empty() || state.empty()) return fail("flow needs --dump and --out");
    // a perturbed copy of the dump's last frame: every coordinate moved by U(-1e-9, 1e-9) m, in id order
    auto settled = spheronizer::read_liggghts_dump(dump);
    if (!settled) return fail(settled.status().message);
    std::mt19937_64 rng(jitter_seed);
    std::uniform_real_distribution<double> jitter(-1e-9, 1e-9);
    for (const spheronizer::DumpAtom& a : settled->back().atoms) {
      const double x = a.position.x + jitter(rng), y = a.position.y + jitter(rng);
      const double z = a.position.z + c.initial_state_dz + jitter(rng);
      auto id = v.world.add_sphere({{x, y, z}, a.radius, a.velocity, a.angular_velocity, dem::MaterialId{0}});
      if (!id) return fail(id.status().message);
    }
    dem::World& w = v.world;
    if (dem::Status a = w.set_wall_angular_velocity(v.plate, c.plate_rpm * 2.0 * M_PI / 60.0); !a.ok())
      return fail(a.message);
    const double dt = w.time_step();
    auto run_for = [&](double seconds) -> bool {
      const std::uint64_t n = static_cast<std::uint64_t>(std::llround(seconds / dt));
      for (std::uint64_t done = 0; done < n;) {
        const dem::StepStatus st = w.advance_steps(std::min<std::uint64_t>(5000, n - done));
        if (!st.ok()) {
          fail(st.status.message);
          return false;
        }
        done += st.steps_done;
      }
      return true;
    };
    if (!run_for(spin_s)) return 1;
    std::remove(state.c_str());
    const int frames = static_cast<int>(std::llround(average_s / frame_s));
    for (int k = 0; k <= frames; ++k) {
      if (k > 0 && !run_for(frame_s)) return 1;
      const std::string one = state + ".frame";
      if (dem::Status d = spheronizer::write_liggghts_dump(one, w.particles(), w.step(), -c.initial_state_dz); !d.ok())
        return fail(d.message);
      std::ifstream f(one);
      std::ofstream all(state, std::ios::app);
      all << f.rdbuf();
      std::remove(one.c_str());
    }
    std::fprintf(stderr, "dem_peer_engine: flow copy %u: %d frames in %s\n", jitter_seed, frames + 1, state.c_str());
    return 0;
  }
  if (cmd != "window") return fail("unknown command " + cmd);
  std::ifstream in(state, std::ios::binary);
  if (!in) return fail("cannot read " + state);
  if (dem::Status r = v.world.read_state(in); !r.ok()) return fail(r.message);
  const dem::StepStatus warm = v.world.advance_steps(1);  // lists, arena
  if (!warm.ok()) return fail(warm.status.message);
  const dem::PhaseTimes p0 = v.world.phase_times();
  const auto t0 = std::chrono::steady_clock::now();
  const dem::StepStatus st = v.world.advance_steps(static_cast<std::uint64_t>(steps));
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const dem::PhaseTimes p1 = v.world.phase_times();
  if (!st.ok()) return fail(st.status.message);
  std::size_t pairs = 0;
  for (const dem::ContactView& k : v.world.contacts()) pairs += k.kind == dem::ContactKind::particle_particle;
  const double np = static_cast<double>(v.world.particles().size());
  std::printf(
      "{\"engine\": \"ours\", \"plate\": \"%s\", \"threads\": %d, \"path\": \"%s\", \"particles\": %.0f, "
      "\"steps\": %ld, \"wall_s\": %.6f, \"particle_steps_per_s\": %.6g, \"pair_contacts_per_particle\": %.4f, "
      "\"sim_s_per_wall_s\": %.6g, \"phase_s\": {\"neighbour_upkeep\": %.6g, \"pair_contacts\": %.6g, "
      "\"wall_contacts\": %.6g, \"integration\": %.6g}, \"rebuilds\": %llu}\n",
      plate.c_str(), threads, v.world.kernel_path_name().c_str(), np, steps, wall, np * steps / wall, 2.0 * pairs / np,
      steps * v.world.time_step() / wall, p1.neighbour_upkeep - p0.neighbour_upkeep,
      p1.pair_contacts - p0.pair_contacts, p1.wall_contacts - p0.wall_contacts, p1.integration - p0.integration,
      static_cast<unsigned long long>(p1.rebuilds - p0.rebuilds));
  return 0;
}

// The spheronizer run: filling by mass without overlap, settling on the static plate, the plate
// at full speed, steady-state detection on the mean toroidal speed, time averaging, outputs.
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <dem/dem.hpp>

#include "analysis.hpp"
#include "config.hpp"
#include "liggghts_dump.hpp"

namespace spheronizer {

struct Vessel {
  dem::World world;
  dem::WallId plate, cylinder, lid;
  double pellet_mass = 0;  ///< of a pellet of radius PS [kg]
  std::uint64_t requested_particles = 0;
  std::vector<double> fill_radii;  ///< the pellets' radii filling LOAD ([size]; empty: all PS) [m]
  bool quarter_wedge = false;      ///< geometry.quarter_wedge: the world holds the wedge x > 0, y >= 0
};

/// The world of a case: materials, the plate (stud tops at z = 0), the cylinder and the lid.
dem::Result<Vessel> build_vessel(const Config& c);
/// Inserts round(LOAD / m_p) pellets (a size distribution: radii drawn until within one pellet of
/// LOAD, size_distribution.hpp) on a jittered lattice of the largest diameter, none overlapping,
/// layer by layer from the plate up, each layer's sites in a random order from run.seed (a layer
/// filled in part is spread over the plate, not a half disc).
dem::Status fill(Vessel& v, const Config& c);
/// The state as a LIGGGHTS dump, turned back about the vessel axis by the plate's angle: a run
/// that loads it (run.initial_state) starts with its plate at angle 0, so the pellets meet the
/// studs as they were (the vessel is symmetric about its axis; only the plate's pattern is not).
/// The contact history is not in it. A quarter wedge's state is written as the whole vessel it
/// stands for: each pellet and its three quarter-turn copies (exact: swaps and signs; the dump's ids 4 i + k + 1),
/// a state any run takes, the wedge again without losing a pellet (load_initial_state).
dem::Status write_spun_up_state(const std::string& path, const Vessel& v);
/// Checks a loaded state before the first step: duplicate ids, radii outside PS +- the tolerance,
/// centres outside the vessel, below the plate or above the lid, wall and pair overlaps deeper than
/// c.initial_state_max_overlap of the radius. An error naming the atoms (up to 20 of them), or a
/// warning through `warn` with c.initial_state_check = "warn".
dem::Status check_initial_state(const DumpFrame& f, const Config& c,
                                const std::function<void(const std::string&)>& warn);
/// Inserts the pellets of c.initial_state (the last frame of a LIGGGHTS dump), z + initial_state_dz,
/// after check_initial_state.
dem::Status load_initial_state(Vessel& v, const Config& c, const std::function<void(const std::string&)>& warn);

struct RunResult {
  double steady_state_time_s = 0;
  bool steady = false;
  double averaging_time_s = 0;
  double wall_time_s = 0;
  std::uint64_t steps = 0;
  bool finished = false;  ///< false if stopped by stop_after_s (continue with --restart)
};

/// Something sampled at a fixed interval of simulated time during the averaging phase (a camera,
/// a recording); the interval is rounded to whole time steps.
struct FrameObserver {
  double interval_s = 0;
  std::function<void(const dem::World&)> on_frame;
};

/// The spin-up's steady-state rule: `window_means` holds the mean toroidal speed at the end of
/// every 0.05 s of spinning (the last one at `spun_s`); it has plateaued when the last three lie
/// within 3 % of the last one. The spin-up ends (done) at the first plateau at or after
/// spinup_min_s (steady), or at spinup_max_s without one (not steady).
struct SpinUpCheck {
  bool done = false;
  bool steady = false;
};
SpinUpCheck spin_up_check(const std::vector<double>& window_means, double spun_s, double spinup_min_s,
                          double spinup_max_s);

/// The whole run into c.out_dir; progress lines go to `progress` (stderr in the tool). `frames`
/// observe the averaging phase; their state is theirs, not in the restart file.
dem::Result<RunResult> run(const Config& c, const std::function<void(const std::string&)>& progress,
                           const std::vector<FrameObserver>& frames = {});

}  // namespace spheronizer

// LIGGGHTS/LAMMPS text dumps (`dump ... custom ... id x y z vx vy vz omegax omegay omegaz radius`):
// read as a particle state (for a run that starts from the peer's state, and for reducing the
// peer's recordings with our analysis) and written from ours. SI units (`units si`).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <dem/dem.hpp>

namespace spheronizer {

struct DumpAtom {
  std::uint64_t id = 0;
  dem::Vec3 position{}, velocity{}, angular_velocity{};
  double radius = 0;
};

struct DumpFrame {
  std::uint64_t timestep = 0;
  std::vector<DumpAtom> atoms;  ///< sorted by id
};

/// Reads every frame of a dump file. Columns are found by name (id, x, y, z, vx, vy, vz, omegax,
/// omegay, omegaz, radius; the velocities and angular velocities may be missing: zero). Errors
/// name the file and line: a missing ITEM, a count that does not match, a non-number, no radius.
dem::Result<std::vector<DumpFrame>> read_liggghts_dump(const std::string& path);

/// Writes one frame (ids from the view, positions shifted by dz [m]).
dem::Status write_liggghts_dump(const std::string& path, const dem::ParticleView& p, std::uint64_t timestep,
                                double dz = 0.0);

}  // namespace spheronizer

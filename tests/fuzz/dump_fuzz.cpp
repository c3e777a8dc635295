// The LIGGGHTS/LAMMPS text dump reader (read through a temporary file, as the tool reads it).
// Properties: an accepted dump has frames whose atoms are sorted by id, with finite values and
// positive radii.
#include <cmath>
#include <string>

#include "fuzz_util.hpp"
#include "liggghts_dump.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = dem::fuzz::write_temp(data, size, ".dump");
  auto frames = spheronizer::read_liggghts_dump(path);
  if (!frames.ok()) return 0;
  DEM_FUZZ_CHECK(!frames->empty(), "an accepted dump has a frame");
  for (const spheronizer::DumpFrame& f : *frames)
    for (std::size_t i = 0; i < f.atoms.size(); ++i) {
      const spheronizer::DumpAtom& a = f.atoms[i];
      DEM_FUZZ_CHECK(i == 0 || f.atoms[i - 1].id <= a.id, "atoms sorted by id");
      DEM_FUZZ_CHECK(a.radius > 0 && std::isfinite(a.radius), "radius > 0");
      for (const dem::Vec3& v : {a.position, a.velocity, a.angular_velocity})
        DEM_FUZZ_CHECK(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z), "finite values");
    }
  return 0;
}

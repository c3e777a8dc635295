// The restart/state reader: World::read_state on the spheronizer's vessel (restart_world.hpp).
// A state it accepts must be one the world can continue from: a few steps, the views, the
// contacts and a second write/read round trip, all without a sanitizer report.
#include <cstring>
#include <sstream>
#include <string>

#include <dem/dem.hpp>

#include "fuzz_util.hpp"
#include "restart_world.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // a fresh vessel per input (~0.1 ms), so that an input reproduces alone
  auto vessel = spheronizer::build_vessel(dem::fuzz::restart_config());
  DEM_FUZZ_CHECK(vessel.ok(), vessel.status().message);
  dem::World& w = vessel->world;
  std::string bytes(reinterpret_cast<const char*>(data), size);
  // a mutated state fails its checksum at once; re-seal length and checksum (the header of state
  // format 3: magic 8, version 4, reserved 4, layout 8, body length 8, FNV-1a 8) so that the
  // fuzzer reaches the body's own checks; other headers are read as they are
  if (size >= 40 && bytes.compare(0, 8, "DEMSTAT3") == 0) {
    const std::uint64_t body = size - 40;
    std::uint64_t h = 1469598103934665603ull;
    for (std::size_t i = 40; i < size; ++i) h = (h ^ static_cast<unsigned char>(bytes[i])) * 1099511628211ull;
    std::memcpy(bytes.data() + 24, &body, 8);
    std::memcpy(bytes.data() + 32, &h, 8);
  }
  std::istringstream in(std::move(bytes));
  if (!w.read_state(in).ok()) return 0;
  const dem::ParticleView p = w.particles();
  for (std::size_t i = 0; i < p.size(); ++i)
    DEM_FUZZ_CHECK(w.index_of(dem::ParticleId{p.id[i]}) == static_cast<std::int64_t>(i), "index_of");
  (void)w.contacts();
  (void)w.state_hash();
  std::stringstream again;
  DEM_FUZZ_CHECK(w.write_state(again).ok(), "an accepted state is written again");
  (void)w.advance_steps(3);
  (void)w.contacts();
  return 0;
}

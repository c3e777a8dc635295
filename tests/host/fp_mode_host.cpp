// A host program, built twice: with -ffast-math (crtfastmath sets flush-to-zero and
// denormals-are-zero at start-up) and without. A particle sits at x = 0 with a speed whose
// displacement per step is subnormal: under FTZ it would never move. Both builds must print the
// same state hash, and the fast-math build must find its own FP mode unchanged after advance().
#include <cstdio>

#include <xmmintrin.h>

#include <dem/dem.hpp>

int main() {
  const unsigned kControl = 0xFFC0u;  // rounding, FTZ, DAZ and masks; not the sticky status flags
  const unsigned mode_before = _mm_getcsr() & kControl;
  dem::WorldConfig cfg;
  cfg.gravity = {0, 0, 0};
  cfg.time_step = 1e-5;
  auto world = dem::World::create(cfg);
  if (!world) return 2;
  const dem::MaterialId m = world->add_material({}).value();
  if (!world->add_sphere({{0.0, 0.0, 0.0}, 0.002, {1e-303, 0, 0}, {}, m})) return 2;  // dt v = 1e-308: subnormal
  if (!world->add_sphere({{0.01, 0.0, 0.0}, 0.002, {-0.5, 0, 0}, {0, 0, 3}, m})) return 2;
  if (!world->add_sphere({{0.0, 0.0, 0.0041}, 0.002, {0, 0, -0.2}, {}, m})) return 2;
  const dem::StepStatus s = world->advance_steps(4000);
  if (!s.ok()) return 3;
  const unsigned mode_after = _mm_getcsr() & kControl;
  const bool flush_to_zero = (mode_before & 0x8040u) != 0;
  std::printf("hash %016llx\n", static_cast<unsigned long long>(world->state_hash()));
  std::printf("host FTZ/DAZ %s, mode %s by advance\n", flush_to_zero ? "on" : "off",
              mode_after == mode_before ? "restored" : "CHANGED");
  return mode_after == mode_before ? 0 : 4;
}

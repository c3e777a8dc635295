// Benchmark and oracle scenes. A dense bed: REF pellets (r = 2 mm, rho = 1500 kg/m^3,
// K1 = 0.8 N/mm, e = 0.25, mu = 1) in a cylinder R = 50 mm on a rotating disk, under a lid.
#pragma once
#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <vector>

#include <dem/dem.hpp>

namespace dem::bench {

struct DenseBedSpec {
  std::size_t particles = 12000;
  int threads = 1;
  KernelPath path = KernelPath::automatic;
  double plate_rpm = 300.0;        ///< the disk turns, so the bed keeps moving
  std::uint64_t settle_steps = 0;  ///< steps run before the world is handed out
  std::uint64_t seed = 1;
  double polydispersity = 0.1;  ///< radii uniform in r (1 +- this)
  bool hatched_plate = false;   ///< the analytic cross-hatched plate instead of a flat disk
  double skin = -1.0;           ///< WorldConfig::skin (negative: automatic, r_min / 2)
};

inline World make_dense_bed(const DenseBedSpec& s) {
  const double r = 0.002, radius = 0.05, lid = 0.3;
  WorldConfig cfg;
  cfg.domain_min = {-0.06, -0.06, -0.01};
  cfg.domain_max = {0.06, 0.06, 0.31};
  cfg.thread_count = s.threads;
  cfg.kernel_path = s.path;
  cfg.skin = s.skin;
  auto created = World::create(cfg);
  if (!created) throw std::runtime_error(created.status().message);
  World w = std::move(created).value();
  MaterialDef pellet;
  pellet.contact.normal_damping_ratio = 0.05;
  const MaterialId m = w.add_material(pellet).value();
  if (s.hatched_plate) {
    HatchedPlateDef plate;
    plate.center = {0, 0, -0.0015};  // stud tops at z = 0
    plate.radius = radius;
    plate.angular_velocity = s.plate_rpm * 2 * M_PI / 60.0;
    plate.material = m;
    if (!w.add_hatched_plate(plate)) throw std::runtime_error("add_hatched_plate failed");
  } else {
    w.add_disk_wall({{0, 0, 0}, {0, 0, 1}, radius, s.plate_rpm * 2 * M_PI / 60.0, {}, m});
  }
  w.add_cylinder_wall({{0, 0, 0}, {0, 0, 1}, radius, lid, 0.0, m});
  w.add_disk_wall({{0, 0, lid}, {0, 0, -1}, radius, 0.0, {}, m});
  // a lattice 1 % wider than the largest diameter, filled from the bottom up, stirred
  std::mt19937_64 rng(s.seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double a = 2.02 * r * (1.0 + s.polydispersity);
  std::size_t n = 0;
  for (int k = 0; n < s.particles; ++k)
    for (int j = -20; j <= 20 && n < s.particles; ++j)
      for (int i = -20; i <= 20 && n < s.particles; ++i) {
        const double x = i * a, y = j * a, z = r * 1.2 + k * a;
        if (std::hypot(x, y) > radius - 1.5 * a || z > lid - a) continue;
        SphereDef d;
        d.position = {x, y, z};
        d.radius = r * (1.0 + s.polydispersity * u(rng));
        d.velocity = {0.3 * u(rng), 0.3 * u(rng), 0.3 * u(rng)};
        d.material = m;
        if (!w.add_sphere(d)) throw std::runtime_error("add_sphere failed");
        ++n;
      }
  if (s.settle_steps > 0) {
    const StepStatus st = w.advance_steps(s.settle_steps);
    if (!st.ok()) throw std::runtime_error(st.status.message);
  }
  return w;
}

}  // namespace dem::bench

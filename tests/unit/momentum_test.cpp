// Linear and angular momentum of a particle-only system are conserved to round-off: every pair
// force acts equal and opposite, and both torques act about one shared contact point.
#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "../support/scenes.hpp"

namespace dem::test {
namespace {

struct Momenta {
  double p[3], l[3];
  double p_scale, l_scale;  // sums of magnitudes, for relative round-off bounds
};

Momenta momenta(const World& w) {
  Momenta m{};
  const ParticleView v = w.particles();
  for (std::size_t i = 0; i < v.size(); ++i) {
    const double mass = v.mass[i], inertia = 0.4 * mass * v.radius[i] * v.radius[i];
    const double px = mass * v.vel_x[i], py = mass * v.vel_y[i], pz = mass * v.vel_z[i];
    m.p[0] += px;
    m.p[1] += py;
    m.p[2] += pz;
    m.p_scale += std::abs(px) + std::abs(py) + std::abs(pz);
    const double lx = v.pos_y[i] * pz - v.pos_z[i] * py + inertia * v.omega_x[i];
    const double ly = v.pos_z[i] * px - v.pos_x[i] * pz + inertia * v.omega_y[i];
    const double lz = v.pos_x[i] * py - v.pos_y[i] * px + inertia * v.omega_z[i];
    m.l[0] += lx;
    m.l[1] += ly;
    m.l[2] += lz;
    m.l_scale += std::abs(lx) + std::abs(ly) + std::abs(lz);
  }
  return m;
}

TEST(Momentum, ParticleOnlySystemConservesLinearAndAngularMomentum) {
  WorldConfig cfg;
  cfg.gravity = {0, 0, 0};
  World w = must(World::create(cfg));
  MaterialDef mat;
  mat.contact.friction = 0.5;
  mat.contact.normal_damping_ratio = 0.1;
  mat.contact.tangential_damping_ratio = 0.1;
  const MaterialId mid = must(w.add_material(mat));
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  // a loose cluster (spacing 3.9 mm for 4 mm spheres) flying together: many oblique collisions
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      for (int k = 0; k < 6; ++k)
        must(w.add_sphere({{0.0039 * i, 0.0039 * j, 0.0039 * k},
                           kRadius * (1.0 + 0.2 * u(rng)),
                           {0.3 * u(rng), 0.3 * u(rng), 0.3 * u(rng)},
                           {50 * u(rng), 50 * u(rng), 50 * u(rng)},
                           mid}));
  const Momenta before = momenta(w);
  std::uint64_t collisions = 0;
  w.add_observer({1, nullptr, [&](const World&, std::span<const ContactEvent> ev) {
                    for (const auto& e : ev) collisions += e.type == ContactEvent::Type::begin;
                  }});
  must(w.advance(0.05).status);
  const Momenta after = momenta(w);
  ASSERT_GT(collisions, 300u);
  ASSERT_EQ(w.lost_particles().size(), 0u);
  for (int d = 0; d < 3; ++d) {
    std::printf("[momentum] axis %d: dP/sum|P| = %.2e  dL/sum|L| = %.2e\n", d,
                (after.p[d] - before.p[d]) / before.p_scale, (after.l[d] - before.l[d]) / before.l_scale);
    EXPECT_LT(std::abs(after.p[d] - before.p[d]), 1e-12 * before.p_scale);
    EXPECT_LT(std::abs(after.l[d] - before.l[d]), 1e-12 * before.l_scale);
  }
}

}  // namespace
}  // namespace dem::test

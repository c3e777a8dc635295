// Tangential law: rolling and sliding on an incline; a spinning sphere dropped on a plane ends
// rolling without slipping at the analytic speed 2/7 R w0.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "../support/scenes.hpp"

namespace dem::test {
namespace {

constexpr double kG = 9.81;

struct InclineResult {
  double acceleration;  // along the slope [m/s^2]
  double angular_acceleration;
};

// The incline is the plane z = 0 with gravity tilted by theta: the same physics, no rotated frame.
InclineResult roll_down(double theta, double mu) {
  WorldConfig cfg;
  cfg.gravity = {kG * std::sin(theta), 0, -kG * std::cos(theta)};
  cfg.domain_min = {-0.5, -0.1, -0.1};
  cfg.domain_max = {1.5, 0.1, 0.1};
  World w = must(World::create(cfg));
  MaterialDef mat;
  mat.contact.restitution = 0.5;
  mat.contact.friction = mu;
  mat.contact.normal_damping_ratio = 0.3;
  mat.contact.tangential_damping_ratio = 0.3;
  const MaterialId mid = must(w.add_material(mat));
  must(w.add_plane_wall({{0, 0, 0}, {0, 0, 1}, {}, mid}));
  const double static_overlap = pellet_mass() * kG * std::cos(theta) / kLoad;
  const ParticleId p = must(w.add_sphere({{0, 0, kRadius - static_overlap}, kRadius, {}, {}, mid}));
  auto state = [&]() {
    const ParticleView v = w.particles();
    const auto i = static_cast<std::size_t>(w.index_of(p));
    return std::pair{v.vel_x[i], v.omega_y[i]};
  };
  must(w.advance(0.05).status);  // transient of the tangential spring
  const auto [v1, w1] = state();
  const double t1 = w.time();
  must(w.advance(0.1).status);
  const auto [v2, w2] = state();
  const double t2 = w.time();
  return {(v2 - v1) / (t2 - t1), (w2 - w1) / (t2 - t1)};
}

TEST(Tangential, SphereRollsDownInclineAtFiveSeventhsGSinTheta) {
  const double theta = 20.0 * M_PI / 180.0;  // needs mu >= 2/7 tan(theta) = 0.104
  const InclineResult r = roll_down(theta, 0.5);
  const double expected = 5.0 / 7.0 * kG * std::sin(theta);
  std::printf("[incline] rolling a = %.6f, expected %.6f (rel. err %.2e)\n", r.acceleration, expected,
              r.acceleration / expected - 1);
  EXPECT_NEAR(r.acceleration / expected, 1.0, 0.01);
  // rolling without slip: alpha = a / R (about +y for motion along +x)
  EXPECT_NEAR(r.angular_acceleration * kRadius / r.acceleration, 1.0, 0.01);
}

TEST(Tangential, SphereSlidesDownInclineAccordingToMu) {
  const double theta = 20.0 * M_PI / 180.0, mu = 0.05;  // mu < 0.104: slides
  const InclineResult r = roll_down(theta, mu);
  const double expected = kG * (std::sin(theta) - mu * std::cos(theta));
  const double expected_alpha = 5.0 * mu * kG * std::cos(theta) / (2.0 * kRadius);
  std::printf("[incline] sliding a = %.6f, expected %.6f (rel. err %.2e)\n", r.acceleration, expected,
              r.acceleration / expected - 1);
  EXPECT_NEAR(r.acceleration / expected, 1.0, 0.01);
  EXPECT_NEAR(r.angular_acceleration / expected_alpha, 1.0, 0.01);
}

TEST(Tangential, SpinningSphereDroppedOnPlaneEndsRollingAtTwoSeventhsRw0) {
  WorldConfig cfg;
  cfg.domain_min = {-0.5, -0.1, -0.1};
  cfg.domain_max = {0.5, 0.1, 0.1};
  World w = must(World::create(cfg));
  MaterialDef mat;
  mat.contact.restitution = 0.5;
  mat.contact.friction = 0.5;
  mat.contact.normal_damping_ratio = 0.3;
  const MaterialId mid = must(w.add_material(mat));
  must(w.add_plane_wall({{0, 0, 0}, {0, 0, 1}, {}, mid}));
  const double w0 = 200.0;
  const double drop = 5e-5;  // 0.05 mm: peak overlap v sqrt(m/K1) = 7.8 um = 0.39 % of R
  const ParticleId p = must(w.add_sphere({{0, 0, kRadius + drop}, kRadius, {}, {0, w0, 0}, mid}));
  double peak = 0;
  w.add_observer({1,
                  [&](const World& world) {
                    for (const auto& c : world.contacts()) peak = std::max(peak, c.overlap);
                  },
                  nullptr});
  must(w.advance(0.3).status);
  const ParticleView v = w.particles();
  const auto i = static_cast<std::size_t>(w.index_of(p));
  const double expected = 2.0 / 7.0 * kRadius * w0;
  std::printf("[spin-drop] v = %.6f, expected %.6f, peak overlap/R = %.3e, slip = %.2e m/s\n", v.vel_x[i], expected,
              peak / kRadius, v.vel_x[i] - v.omega_y[i] * kRadius);
  EXPECT_LT(peak / kRadius, 0.005);
  EXPECT_NEAR(v.vel_x[i] / expected, 1.0, 0.01);
  EXPECT_NEAR(v.omega_y[i] * kRadius / v.vel_x[i], 1.0, 0.01);  // rolling without slipping
}

}  // namespace
}  // namespace dem::test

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

// A sphere rolling without slipping on a turntable (the flat rotating disk, Omega about z): with
// m x'' = F, I w' = -r_c z x F (contact point at r_c = r - delta/2 below the centre, I = 2/5 m r^2)
// and the no-slip condition x' - r_c w x z = Omega z x x, differentiating gives
// x'' (1 + m r_c^2 / I) = Omega z x x': the centre's velocity turns at kappa Omega, kappa =
// 1 / (1 + 2.5 (r_c/r)^2) (the classic 2/7, here 2/7 (1 + 1.1e-4)), at constant speed, on a circle
// of radius |v| / (kappa Omega) (3.5 r0 for a start co-moving with the plate at r0, centred at
// -2.5 r0). Started co-moving (v = Omega z x x0, no spin), run a quarter of that circle. The closed
// form is that of a rigid contact; the engine's deviations from it:
// - the tangential spring and dashpot take the half-step velocity (README, integrator), half a
//   step behind the plate's surface velocity, which turns by Omega h / 2 in that time: a relative
//   error of the rolling velocity <= Omega h / 2 (measured 0.26 Omega h, halving with h), and of
//   the position that angle times the circle's radius 3.5 r0;
// - the elastic spring lets the contact point lag the plate by its stretch F/kt (F = m kappa
//   Omega |v| = 2.6e-4 N, kt = 2/7 K1: 1.1 um; its start-up transient damped by zeta_t = 0.5).
// So the velocity within Omega h / 2 of |v| (2.1e-4 at the automatic step, 10 per quarter of
// K2 = 4 K1 for the smallest pair) and the position within 3.5 r0 Omega h / 2 + 2 F/kt (17 um).
TEST(Tangential, SphereOnATurntableRollsOnACircleAtTwoSeventhsTheTurntablesRate) {
  const double omega = 30.0, r0 = 0.02;
  WorldConfig cfg;
  cfg.domain_min = {-0.2, -0.2, -0.05};
  cfg.domain_max = {0.2, 0.2, 0.05};
  World w = must(World::create(cfg));
  MaterialDef mat;
  mat.contact.restitution = 0.5;
  mat.contact.friction = 1.0;
  mat.contact.normal_damping_ratio = 0.5;
  mat.contact.tangential_damping_ratio = 0.5;
  const MaterialId mid = must(w.add_material(mat));
  must(w.add_disk_wall({{0, 0, 0}, {0, 0, 1}, 0.15, omega, {}, mid}));
  const double m = pellet_mass(), static_overlap = m * kG / kLoad;
  const ParticleId p = must(w.add_sphere({{r0, 0, kRadius - static_overlap}, kRadius, {0, omega * r0, 0}, {}, mid}));
  const double rc = kRadius - 0.5 * static_overlap;
  const double kappa = 1.0 / (1.0 + 2.5 * (rc / kRadius) * (rc / kRadius));
  const double speed0 = omega * r0, rate = kappa * omega;
  const double t_quarter = 0.5 * M_PI / rate;
  must(w.advance(t_quarter).status);
  const double t = w.time();
  const ParticleView v = w.particles();
  const auto i = static_cast<std::size_t>(w.index_of(p));
  // centre of the circle: x0 + z x v0 / rate = (r0 - speed0 / rate, 0)
  const double cx = r0 - speed0 / rate, phi = rate * t;
  const double ex = cx + (r0 - cx) * std::cos(phi), ey = (r0 - cx) * std::sin(phi);
  const double evx = -speed0 * std::sin(phi), evy = speed0 * std::cos(phi);
  const double stretch = m * rate * speed0 / (2.0 / 7.0 * kLoad);
  const double pos_err = std::hypot(v.pos_x[i] - ex, v.pos_y[i] - ey);
  const double vel_err = std::hypot(v.vel_x[i] - evx, v.vel_y[i] - evy) / speed0;
  std::printf(
      "[turntable] kappa = %.6f, after %.4f s: position off by %.2e m (stretch %.2e m), velocity off by %.2e "
      "of |v|, speed %.6f (expected %.6f)\n",
      kappa, t, pos_err, stretch, vel_err, std::hypot(v.vel_x[i], v.vel_y[i]), speed0);
  const double omega_h = omega * w.time_step();
  EXPECT_LT(pos_err, 3.5 * r0 * 0.5 * omega_h + 2 * stretch);
  EXPECT_LT(vel_err, 0.5 * omega_h);
}

}  // namespace
}  // namespace dem::test

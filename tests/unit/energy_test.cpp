// Elastic limit (e = 1, no damping, no friction): no systematic energy drift, and the per-collision
// energy error of velocity Verlet is second order in the time step.
#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "../support/scenes.hpp"

namespace dem::test {
namespace {

double kinetic_energy(const World& w) {
  const ParticleView p = w.particles();
  double e = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double inertia = 0.4 * p.mass[i] * p.radius[i] * p.radius[i];
    e += 0.5 * p.mass[i] * (p.vel_x[i] * p.vel_x[i] + p.vel_y[i] * p.vel_y[i] + p.vel_z[i] * p.vel_z[i]) +
         0.5 * inertia * (p.omega_x[i] * p.omega_x[i] + p.omega_y[i] * p.omega_y[i] + p.omega_z[i] * p.omega_z[i]);
  }
  return e;
}

TEST(ElasticLimit, ClosedBoxWithThousandCollisionsHasNoEnergyDrift) {
  WorldConfig cfg;
  cfg.gravity = {0, 0, 0};
  cfg.domain_min = {-0.03, -0.03, -0.03};
  cfg.domain_max = {0.03, 0.03, 0.03};
  World w = must(World::create(cfg));
  MaterialDef mat;
  mat.contact.restitution = 1.0;
  mat.contact.friction = 0.0;
  const MaterialId mid = must(w.add_material(mat));
  const double h = 0.02;  // box half-width
  add_box_of_planes(w, h, mid);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k)
        must(w.add_sphere(
            {{-0.015 + 0.01 * i, -0.015 + 0.01 * j, -0.015 + 0.01 * k}, kRadius, {u(rng), u(rng), u(rng)}, {}, mid}));
  std::uint64_t collisions = 0;
  w.add_observer({1, nullptr, [&](const World&, std::span<const ContactEvent> ev) {
                    for (const auto& e : ev) collisions += e.type == ContactEvent::Type::begin;
                  }});
  const double e0 = kinetic_energy(w);
  double worst = 0;
  while (collisions < 1000) {
    must(w.advance_steps(100).status);
    if (w.contacts().empty()) worst = std::max(worst, std::abs(kinetic_energy(w) / e0 - 1.0));
  }
  // wait for a contact-free instant to compare kinetic energies
  while (!w.contacts().empty()) must(w.advance_steps(1).status);
  const double drift = kinetic_energy(w) / e0 - 1.0;
  std::printf("[energy] %llu collisions at %.1f steps per quarter-period: drift %.3e, worst %.3e\n",
              static_cast<unsigned long long>(collisions), w.steps_per_quarter_period(), drift, worst);
  EXPECT_LT(std::abs(drift), 0.01);
  EXPECT_LT(worst, 0.01);
}

double rms_collision_energy_error(double steps_per_quarter) {
  double sum = 0;
  const int phases = 50;
  for (int k = 0; k < phases; ++k) {
    ImpactSpec s;
    s.restitution = 1.0;
    s.friction = 0.0;
    s.steps_per_unloading_quarter = steps_per_quarter;
    s.phase = (k + 0.5) / phases;
    const ImpactResult r = normal_impact(s);
    const double err = r.restitution * r.restitution - 1.0;  // relative kinetic-energy error
    sum += err * err;
  }
  return std::sqrt(sum / phases);
}

TEST(ElasticLimit, PerCollisionEnergyErrorIsSecondOrder) {
  double previous = rms_collision_energy_error(5.0);
  for (double spq : {10.0, 20.0, 40.0}) {
    const double now = rms_collision_energy_error(spq);
    std::printf("[energy] %4.0f steps per quarter-period: RMS energy error %.3e (ratio %.2f)\n", spq, now,
                previous / now);
    EXPECT_GE(previous / now, 3.5) << spq;
    previous = now;
  }
}

}  // namespace
}  // namespace dem::test

// Poloidal-cut binning and collision statistics on cases with known answers; filling.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "analysis.hpp"
#include "config.hpp"
#include "run.hpp"

namespace spheronizer {
namespace {

TEST(SpheronizerFields, SolidBodyRotationGivesOmegaRInEveryCell) {
  const double omega = 50.0, cell = 0.001;
  PoloidalFields f(PoloidalGrid(cell, 0.15, 0.05));
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < 200000; ++k) {
    const double r = 0.15 * std::sqrt(u(rng)), z = 0.05 * u(rng);
    f.add(r, z, 0.0, 0.0, omega * r);  // v_theta = omega r, no poloidal motion
  }
  int checked = 0;
  for (int iz = 0; iz < f.grid().nz; ++iz)
    for (int ir = 0; ir < f.grid().nr; ++ir) {
      const int c = iz * f.grid().nr + ir;
      if (f.samples(c) == 0) continue;
      // the cell mean of omega r lies within the cell: |mean - omega r_centre| <= omega cell / 2
      EXPECT_LE(std::abs(f.mean_vtheta(c) - omega * (ir + 0.5) * cell), 0.5 * omega * cell + 1e-12);
      EXPECT_DOUBLE_EQ(f.mean_vr(c), 0.0);
      ++checked;
    }
  EXPECT_GT(checked, 7000);
  // uniform in area and height: the residence density is the same in every cell, 1 / volume
  // (averaged over the cells of 50-140 mm, ~4,500 cells, so the sampling noise is ~1 %)
  const double volume = M_PI * 0.15 * 0.15 * 0.05;
  double sum = 0;
  int cells = 0;
  for (int iz = 0; iz < f.grid().nz; ++iz)
    for (int ir = 50; ir < 140; ++ir, ++cells) sum += f.residence(iz * f.grid().nr + ir) * volume;
  EXPECT_NEAR(sum / cells, 1.0, 0.03);
}

TEST(SpheronizerCollisions, ElasticBouncesOnThePlateGiveEq6) {
  // one pellet bouncing elastically on a flat plate: a known collision rate 1/T
  dem::WorldConfig wc;
  auto w = dem::World::create(wc).value();
  dem::MaterialDef m;
  m.contact.restitution = 1.0;
  m.contact.friction = 0.0;
  const auto mid = w.add_material(m).value();
  const dem::WallId plate = w.add_disk_wall({{0, 0, 0}, {0, 0, 1}, 0.1, 0.0, {}, mid}).value();
  const double r0 = 0.0305, h = 0.01;  // dropped from 10 mm above contact
  w.add_sphere({{r0, 0, 0.002 + h}, 0.002, {}, {}, mid});
  const PoloidalGrid grid(0.001, 0.1, 0.05);
  CollisionStatistics stats(grid, 0.1, 0.28);
  w.add_observer({1, nullptr, [&](const dem::World&, std::span<const dem::ContactEvent> ev) {
                    for (const auto& e : ev)
                      if (e.type == dem::ContactEvent::Type::end && e.contact.wall == plate)
                        stats.add(CollisionClass::plate,
                                  std::hypot(e.contact.peak_position.x, e.contact.peak_position.y),
                                  e.contact.peak_position.z, e.contact.max_normal_force, 0, 0, 0, 0);
                  }});
  // period: free flight 2 sqrt(2 h / g) plus the contact's half-period pi sqrt(m / K1)
  const double mass = 1500.0 * 4.0 / 3.0 * M_PI * 8e-9;
  const double period = 2.0 * std::sqrt(2.0 * h / 9.81) + M_PI * std::sqrt(mass / 800.0);
  const int bounces = 20;
  const double window = bounces * period;
  // start the window at the first contact (the drop takes sqrt(2h/g)), end mid-flight
  w.advance(std::sqrt(2.0 * h / 9.81) - 0.5 * period);
  w.advance(window);
  ASSERT_EQ(stats.count(CollisionClass::plate), static_cast<std::uint64_t>(bounces));
  const int ir = static_cast<int>(r0 / 0.001);
  EXPECT_EQ(stats.plate_count(ir), static_cast<std::uint64_t>(bounces));
  // eq. 6: N / (pi (r_i^2 - r_{i-1}^2) dt N_p) = (1 / T) / annulus area, for one particle
  const double expected = 1.0 / (period * grid.annulus_area(ir));
  EXPECT_NEAR(stats.plate_rate(ir, window, 1) / expected, 1.0, 1e-12);
}

TEST(SpheronizerCollisions, TwoParticleCollisionIsCountedOnceWithItsMaximumForce) {
  dem::WorldConfig wc;
  wc.gravity = {0, 0, 0};
  wc.steps_per_quarter_period = 40;
  auto w = dem::World::create(wc).value();
  const auto mid = w.add_material({}).value();
  const double v = 1.0;  // relative approach speed
  w.add_sphere({{-0.0021, 0, 0}, 0.002, {0.5 * v, 0, 0}, {}, mid});
  w.add_sphere({{0.0021, 0, 0}, 0.002, {-0.5 * v, 0, 0}, {}, mid});
  const PoloidalGrid grid(0.001, 0.1, 0.05);
  CollisionStatistics stats(grid, 0.1, 0.28);
  dem::ContactView ended;
  w.add_observer({1, nullptr, [&](const dem::World&, std::span<const dem::ContactEvent> ev) {
                    for (const auto& e : ev)
                      if (e.type == dem::ContactEvent::Type::end) {
                        ended = e.contact;
                        stats.add(CollisionClass::particle, 0.0, 0.0, e.contact.max_normal_force, e.contact.force_time,
                                  e.contact.impact_speed, e.contact.dissipated_work,
                                  e.contact.impulse / e.contact.force_time);
                      }
                  }});
  w.advance(0.01);
  ASSERT_EQ(stats.count(CollisionClass::particle), 1u);
  // loading on K1: F_max = K1 delta_max = v sqrt(m_eff K1)
  const double m_eff = 0.5 * 1500.0 * 4.0 / 3.0 * M_PI * 8e-9;
  EXPECT_NEAR(stats.forces(CollisionClass::particle)[0] / (v * std::sqrt(m_eff * 800.0)), 1.0, 2e-3);
  // time with force: pi/2 sqrt(m/K1) + pi/2 sqrt(m/K2), within a step; impulse = m_eff (1 + e) v
  const double k2 = 800.0 / (0.25 * 0.25);
  const double duration = 0.5 * M_PI * (std::sqrt(m_eff / 800.0) + std::sqrt(m_eff / k2));
  EXPECT_NEAR(ended.force_time, duration, 0.03 * duration);
  EXPECT_NEAR(ended.impulse / (m_eff * 1.25 * v), 1.0, 2e-3);
  EXPECT_NEAR(stats.mean_force(CollisionClass::particle).mean, ended.impulse / ended.force_time, 1e-15);
}

TEST(SpheronizerFilling, RequestedMassWithinOneParticleAndNoOverlaps) {
  Config c;
  ASSERT_TRUE(apply_toml(c, ref_toml(), "REF").ok());
  ASSERT_TRUE(apply_set(c, "LOAD=120").ok());
  auto v = build_vessel(c);
  ASSERT_TRUE(v.ok()) << v.status().message;
  ASSERT_TRUE(fill(*v, c).ok());
  const auto p = v->world.particles();
  EXPECT_NEAR(static_cast<double>(p.size()) * v->pellet_mass, c.load_kg, v->pellet_mass);
  ASSERT_TRUE(v->world.advance_steps(0).ok());
  EXPECT_TRUE(v->world.contacts().empty());  // no pair and no wall overlaps at insertion
}

}  // namespace
}  // namespace spheronizer

namespace spheronizer {
namespace {

TEST(SpheronizerGeometry, PelletFallingThroughThePlateGapIsCountedAsLost) {
  Config c;
  ASSERT_TRUE(apply_toml(c, ref_toml(), "REF").ok());
  ASSERT_TRUE(apply_set(c, "geometry.plate_gap=8").ok());  // mm
  auto v = build_vessel(c);
  ASSERT_TRUE(v.ok()) << v.status().message;
  // one pellet over the gap (between the plate's rim at 142 mm and the wall at 150 mm), one on the plate
  v->world.add_sphere({{0.146, 0, 0.01}, 0.002, {}, {}, dem::MaterialId{0}});
  v->world.add_sphere({{0.100, 0, 0.01}, 0.002, {}, {}, dem::MaterialId{0}});
  const dem::StepStatus s = v->world.advance(0.2);
  ASSERT_TRUE(s.ok()) << s.status.message;
  EXPECT_EQ(s.lost_particles, 1u);
  ASSERT_EQ(v->world.lost_particles().size(), 1u);
  EXPECT_EQ(v->world.lost_particles()[0].id, dem::ParticleId{0});
  EXPECT_LT(v->world.lost_particles()[0].position.z, -0.0015);
  EXPECT_EQ(v->world.particles().size(), 1u);
}

}  // namespace
}  // namespace spheronizer

namespace spheronizer {
namespace {

TEST(SpheronizerTables, TableMeansFollowTheSummaryConventions) {
  const PoloidalGrid grid(0.001, 0.1, 0.05);
  PoloidalFields f(grid);
  f.add(0.05, 0.01, 0.3, 0.4, 2.0);  // poloidal speed 0.5
  f.add(0.06, 0.01, 0.0, 0.0, 1.0);  // poloidal speed 0
  CollisionStatistics c(grid, 0.1, 0.28);
  c.add(CollisionClass::particle, 0.0505, 0.0105, 0.2, 0, 0, 0, 0);
  c.add(CollisionClass::particle, 0.0505, 0.0105, 0.4, 0, 0, 0, 0);
  c.add(CollisionClass::plate, 0.0405, 0.0, 0.6, 0, 0, 0, 0);
  const auto m = table_means(f, c, 2.0, 10);
  EXPECT_DOUBLE_EQ(m.at("v_poloidal"), 0.25);
  EXPECT_DOUBLE_EQ(m.at("v_toroidal"), 1.5);
  EXPECT_DOUBLE_EQ(m.at("Fcp"), 0.3);
  EXPECT_DOUBLE_EQ(m.at("Fcf"), 0.6);
  EXPECT_DOUBLE_EQ(m.at("Fcw"), 0.0);  // no wall collision
  // one occupied particle cell (ir = 50): 2 * 2 / (V * 2 s * 10) in 1e-4 /(s mm^3)
  const int cell = grid.index(0.0505, 0.0105);
  EXPECT_NEAR(m.at("Ncp"), c.particle_rate(cell, 2.0, 10) * 1e-9 / 1e-4, 1e-12);
  EXPECT_NEAR(m.at("Ncf"), c.plate_rate(40, 2.0, 10) * 1e-6 / 1e-4, 1e-12);
}

}  // namespace
}  // namespace spheronizer

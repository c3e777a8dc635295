// Poloidal-cut binning and collision statistics on cases with known answers; filling.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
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
  EXPECT_TRUE(w.add_sphere({{r0, 0, 0.002 + h}, 0.002, {}, {}, mid}).ok());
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
  // the window starts at the drop: the first contact begins at sqrt(2h/g) < T/2, so the window of
  // 20 periods holds exactly 20 contact ends (the k-th at sqrt(2h/g) + k T + contact time < 20 T)
  EXPECT_TRUE(w.advance(window).ok());
  ASSERT_EQ(stats.count(CollisionClass::plate), static_cast<std::uint64_t>(bounces));
  const int ir = 30;  // r0 = 30.5 mm: the annulus 30-31 mm
  EXPECT_EQ(stats.plate_count(ir), static_cast<std::uint64_t>(bounces));
  // eq. 6: N / (pi (r_i^2 - r_{i-1}^2) dt N_p) = (1 / T) / annulus area, for one particle; the
  // annulus by hand: pi (31^2 - 30^2) mm^2 = 61 pi mm^2 (rounding only: 1e-12)
  const double expected = 1.0 / (period * 61.0 * M_PI * 1e-6);
  EXPECT_NEAR(stats.plate_rate(ir, window, 1) / expected, 1.0, 1e-12);
}

TEST(SpheronizerCollisions, TwoParticleCollisionIsCountedOnceWithItsMaximumForce) {
  dem::WorldConfig wc;
  wc.gravity = {0, 0, 0};
  wc.steps_per_quarter_period = 40;
  auto w = dem::World::create(wc).value();
  const auto mid = w.add_material({}).value();
  const double v = 1.0;  // relative approach speed
  EXPECT_TRUE(w.add_sphere({{-0.0021, 0, 0}, 0.002, {0.5 * v, 0, 0}, {}, mid}).ok());
  EXPECT_TRUE(w.add_sphere({{0.0021, 0, 0}, 0.002, {-0.5 * v, 0, 0}, {}, mid}).ok());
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
  EXPECT_TRUE(w.advance(0.01).ok());
  ASSERT_EQ(stats.count(CollisionClass::particle), 1u);
  // loading on K1: F_max = K1 delta_max = v sqrt(m_eff K1)
  const double m_eff = 0.5 * 1500.0 * 4.0 / 3.0 * M_PI * 8e-9;
  EXPECT_NEAR(stats.force(CollisionClass::particle).mean / (v * std::sqrt(m_eff * 800.0)), 1.0, 2e-3);
  // time with force: pi/2 sqrt(m/K1) + pi/2 sqrt(m/K2), within a step; impulse = m_eff (1 + e) v.
  // force_time counts the steps whose force evaluation found F > 0, times dt: the number of grid
  // points inside the discrete contact (duration T') is floor or ceil of T' / dt, so |force_time -
  // T'| < dt; T' - T is velocity Verlet's O((omega dt)^2) error, < 0.1 dt here (40 steps per K2
  // quarter-period: dt = pi/2 sqrt(m_eff/K2) / 40, the pair being the stiffest mode as
  // sqrt(3.5 kt / m_eff) = sqrt(K1 / m_eff) < sqrt(K2 / m_eff)). So: one time step.
  const double k2 = 800.0 / (0.25 * 0.25);
  const double duration = 0.5 * M_PI * (std::sqrt(m_eff / 800.0) + std::sqrt(m_eff / k2));
  const double dt = 0.5 * M_PI * std::sqrt(m_eff / k2) / 40.0;
  EXPECT_NEAR(w.time_step() / dt, 1.0, 1e-14);
  std::printf("[stats] force_time - duration = %+.3f dt\n", (ended.force_time - duration) / dt);
  EXPECT_NEAR(ended.force_time, duration, dt);
  EXPECT_NEAR(ended.impulse / (m_eff * 1.25 * v), 1.0, 2e-3);
  // the mean force over the contact from the closed forms: m_eff (1 + e) v / duration, to the sum of
  // the two relative tolerances above
  const double mean_force = m_eff * 1.25 * v / duration;
  EXPECT_NEAR(stats.mean_force(CollisionClass::particle).mean / mean_force, 1.0, 2e-3 + dt / duration);
  std::printf("force time %.6e s against %.6e s (dt %.3e s), mean force %.6f N against %.6f N\n", ended.force_time,
              duration, dt, stats.mean_force(CollisionClass::particle).mean, mean_force);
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

// The 10 s long run at 1500 rpm and 1200 g lost a pellet that the soft REF contacts let press into
// the plate-wall corner until its centre passed the plate's rim (wall overlap 2.3 radii): below the
// groove floor the wall then ended, and it flew out sideways at 12 m/s. Such a pellet, placed with
// its centre 1.3 radii past the rim and half a radius under the groove floor, moving out and down
// as that one did, stays in the vessel: the wall goes on below the plate and turns it back.
TEST(SpheronizerGeometry, PelletPressedPastThePlateRimInTheCornerStaysInTheVessel) {
  Config c;
  ASSERT_TRUE(apply_toml(c, ref_toml(), "REF").ok());
  ASSERT_TRUE(apply_set(c, "run.initial_state_check=warn").ok());  // a centre outside the wall, on purpose
  auto v = build_vessel(c);
  ASSERT_TRUE(v.ok()) << v.status().message;
  const double R = c.vessel_radius, r = c.pellet_radius, floor_z = -c.groove_depth;
  ASSERT_TRUE(
      v->world.add_sphere({{R + 1.3 * r, 0, floor_z - 0.5 * r}, r, {12.0, 0, -2.0}, {}, dem::MaterialId{0}}).ok());
  double widest = 0.0;
  for (int k = 0; k < 200; ++k) {  // 0.05 s
    const dem::StepStatus s = v->world.advance(0.00025);
    ASSERT_TRUE(s.ok()) << s.status.message;
    ASSERT_EQ(s.lost_particles, 0u) << "at t = " << v->world.time() << " s";
    const auto p = v->world.particles();
    ASSERT_EQ(p.size(), 1u);
    widest = std::max(widest, std::hypot(p.pos_x[0], p.pos_y[0]));
  }
  const auto p = v->world.particles();
  std::printf("[corner] widest centre radius R + %.3f r; after 0.05 s at R - %.3f r, z = %.3f mm\n", (widest - R) / r,
              (R - std::hypot(p.pos_x[0], p.pos_y[0])) / r, 1e3 * p.pos_z[0]);
  // turned back: at the end the centre is inside the wall and above the domain's floor
  EXPECT_LT(std::hypot(p.pos_x[0], p.pos_y[0]), R);
  EXPECT_GT(p.pos_z[0], floor_z - 0.01);
}

TEST(SpheronizerGeometry, PelletFallingThroughThePlateGapIsCountedAsLost) {
  Config c;
  ASSERT_TRUE(apply_toml(c, ref_toml(), "REF").ok());
  ASSERT_TRUE(apply_set(c, "geometry.plate_gap=8").ok());  // mm
  auto v = build_vessel(c);
  ASSERT_TRUE(v.ok()) << v.status().message;
  // one pellet over the gap (between the plate's rim at 142 mm and the wall at 150 mm), one on the plate
  EXPECT_TRUE(v->world.add_sphere({{0.146, 0, 0.01}, 0.002, {}, {}, dem::MaterialId{0}}).ok());
  EXPECT_TRUE(v->world.add_sphere({{0.100, 0, 0.01}, 0.002, {}, {}, dem::MaterialId{0}}).ok());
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
  TableBins bins;
  bins.cells = {10 * 100 + 50, 10 * 100 + 60};  // the occupied cell and an empty one
  bins.annuli = {40};
  const auto m = table_means(f, c, 2.0, 10, bins);
  EXPECT_DOUBLE_EQ(m.at("v_poloidal"), 0.25);
  EXPECT_DOUBLE_EQ(m.at("v_toroidal"), 1.5);
  EXPECT_DOUBLE_EQ(m.at("Fcp"), 0.3);
  EXPECT_DOUBLE_EQ(m.at("Fcf"), 0.6);
  EXPECT_DOUBLE_EQ(m.at("Fcw"), 0.0);  // no wall collision
  EXPECT_DOUBLE_EQ(m.at("Ncw"), 0.0);  // no band: an empty mean is 0
  // the occupied cell (r 50-51 mm, z 10-11 mm): eq. 5, 2 N / (dz pi (r_i^2 - r_{i-1}^2) dt N_p)
  // = 2 * 2 / (1 mm * pi (51^2 - 50^2) mm^2 * 2 s * 10) = 4 / (2020 pi) /(s mm^3), in 1e-4 units;
  // the empty cell of the set counts as a zero
  EXPECT_NEAR(m.at("Ncp"), 0.5 * 4.0 / (2020.0 * M_PI) / 1e-4, 1e-12);
  // one plate annulus (40-41 mm): eq. 6, 1 / (pi (41^2 - 40^2) mm^2 * 2 s * 10) = 1 / (1620 pi)
  EXPECT_NEAR(m.at("Ncf"), 1.0 / (1620.0 * M_PI) / 1e-4, 1e-12);
}

// eq. 5-7 by hand on constructed collisions in several bins (mm and s throughout, the rates in the
// seed's 1e-4 /(s mm^3) and 1e-4 /(s mm^2)); the Tables 3-4 rate is the mean over the given bins,
// empty ones included, collisions outside them not. Window 4 s, 25 particles, wall radius r_a =
// 100 mm, 1 mm cells. Rounding only: 1e-12 relative.
TEST(SpheronizerCollisions, RatesFollowEq5To7ByHand) {
  const PoloidalGrid grid(0.001, 0.1, 0.05);
  CollisionStatistics c(grid, 0.1, 0.28);
  const double window = 4.0;
  const std::uint64_t np = 25;
  for (int k = 0; k < 3; ++k) c.add(CollisionClass::particle, 0.0205, 0.0052, 0.1, 0, 0, 0, 0);  // r 20-21, z 5-6
  c.add(CollisionClass::particle, 0.0999, 0.0491, 0.1, 0, 0, 0, 0);                              // r 99-100, z 49-50
  c.add(CollisionClass::particle, 0.0305, 0.0305, 0.1, 0, 0, 0, 0);                              // not in the bins
  for (int k = 0; k < 5; ++k) c.add(CollisionClass::plate, 0.0003, 0.0, 0.1, 0, 0, 0, 0);        // r 0-1
  c.add(CollisionClass::plate, 0.0731, 0.0, 0.1, 0, 0, 0, 0);                                    // r 73-74
  for (int k = 0; k < 7; ++k) c.add(CollisionClass::wall, 0.1, 0.0128, 0.1, 0, 0, 0, 0);         // z 12-13
  c.add(CollisionClass::wall, 0.1, 0.0004, 0.1, 0, 0, 0, 0);                                     // z 0-1
  c.add(CollisionClass::lid, 0.05, 0.05, 0.1, 0, 0, 0, 0);                                       // not a rate
  // eq. 5: 2 N / (1 mm pi (r_i^2 - r_{i-1}^2) 4 s 25)
  const double ncp_a = 2.0 * 3 / (M_PI * (21 * 21 - 20 * 20) * 4.0 * 25);    // 6 / (4100 pi)
  const double ncp_b = 2.0 * 1 / (M_PI * (100 * 100 - 99 * 99) * 4.0 * 25);  // 2 / (19900 pi)
  EXPECT_NEAR(c.particle_rate(5 * 100 + 20, window, np) * 1e-9 / ncp_a, 1.0, 1e-12);
  EXPECT_NEAR(c.particle_rate(49 * 100 + 99, window, np) * 1e-9 / ncp_b, 1.0, 1e-12);
  // eq. 6: N / (pi (r_i^2 - r_{i-1}^2) 4 s 25)
  const double ncf_a = 5.0 / (M_PI * 1 * 4.0 * 25), ncf_b = 1.0 / (M_PI * (74 * 74 - 73 * 73) * 4.0 * 25);
  EXPECT_NEAR(c.plate_rate(0, window, np) * 1e-6 / ncf_a, 1.0, 1e-12);
  EXPECT_NEAR(c.plate_rate(73, window, np) * 1e-6 / ncf_b, 1.0, 1e-12);
  // eq. 7 as printed: N / ((z_i - z_{i-1}) r_a 4 s 25) = N / (1 mm 100 mm 100 s) = N / 10^4;
  // per true area: N / (1 mm 2 pi 100 mm 100 s)
  EXPECT_NEAR(c.wall_rate_as_printed(12, window, np) * 1e-6 / 7e-4, 1.0, 1e-12);
  EXPECT_NEAR(c.wall_rate_as_printed(0, window, np) * 1e-6 / 1e-4, 1.0, 1e-12);
  EXPECT_NEAR(c.wall_rate(12, window, np) * 1e-6 / (7.0 / (2 * M_PI * 1e4)), 1.0, 1e-12);
  EXPECT_EQ(c.particle_rate(5 * 100 + 21, window, np), 0.0);
  TableBins bins;
  bins.cells = {5 * 100 + 20, 5 * 100 + 21, 49 * 100 + 99};  // one without collisions
  bins.annuli = {0, 1, 73};
  bins.bands = {0, 12, 13, 14};
  const auto m = table_means(PoloidalFields(grid), c, window, np, bins);
  EXPECT_NEAR(m.at("Ncp") / ((ncp_a + ncp_b) / 3 / 1e-4), 1.0, 1e-12);
  EXPECT_NEAR(m.at("Ncf") / ((ncf_a + ncf_b) / 3 / 1e-4), 1.0, 1e-12);
  EXPECT_NEAR(m.at("Ncw") / ((7e-4 + 1e-4) / (2 * M_PI) / 4 / 1e-4), 1.0, 1e-12);
  EXPECT_NEAR(m.at("Ncw_eq7_as_printed") / ((7e-4 + 1e-4) / 4 / 1e-4), 1.0, 1e-12);
}

// The torus bins on a hand-made field (1 mm cells, r_a = 20 mm, r_p = 2 mm): a block of cells r
// 10-19 mm, z 0-5 mm with 100 samples each (6000 in all), one stray sample in each of 30 cells
// higher up (0.5 % of 6030): the 99 % set is the block alone, the annuli under it are r 10-19 (its
// cells z 0-3 reach below 2 r_p = 4 mm), the bands beside it z 0-5 (its cells r 16-19 reach beyond
// r_a - 2 r_p = 16 mm).
TEST(SpheronizerTables, TorusBinsHoldTheFlowNotItsStrays) {
  const PoloidalGrid grid(0.001, 0.02, 0.05);
  PoloidalFields f(grid);
  for (int iz = 0; iz < 6; ++iz)
    for (int ir = 10; ir < 20; ++ir)
      for (int k = 0; k < 100; ++k) f.add((ir + 0.5) * 1e-3, (iz + 0.5) * 1e-3, 0, 0, 0);
  for (int k = 0; k < 30; ++k) f.add((k % 20 + 0.5) * 1e-3, (10 + k / 20 + 0.5) * 1e-3, 0, 0, 0);
  const TableBins b = table_bins(f, 0.002, 0.02);
  std::vector<int> cells, annuli, bands;
  for (int iz = 0; iz < 6; ++iz)
    for (int ir = 10; ir < 20; ++ir) cells.push_back(iz * grid.nr + ir);
  for (int ir = 10; ir < 20; ++ir) annuli.push_back(ir);
  for (int iz = 0; iz < 6; ++iz) bands.push_back(iz);
  EXPECT_EQ(b.cells, cells);
  EXPECT_EQ(b.annuli, annuli);
  EXPECT_EQ(b.bands, bands);
  // at 99.9 % the strays are needed (6000 < 0.999 * 6030 = 6023.97): 24 of them, the first in cell order
  const TableBins all = table_bins(f, 0.002, 0.02, 0.999);
  EXPECT_EQ(all.cells.size(), 60u + 24u);
  EXPECT_TRUE(table_bins(PoloidalFields(grid), 0.002, 0.02).cells.empty());
}

// The torus's shape on hand-placed samples (1 mm cells, r_a = 150 mm, r_p = 2 mm): the wall layer
// (cells reaching beyond 146 mm) holds 10 samples per 1 mm from z = 0 to 40 mm: 95 % of them lie
// below 38 mm; the plate layer (cells reaching below 4 mm) 10 per 1 mm from r = 110 to 150 mm: 95 %
// lie within 38 mm of the wall; samples elsewhere change neither. The area is the torus cells'.
TEST(SpheronizerTables, TorusShapeReadsHeightAtTheWallAndWidthAtThePlate) {
  const PoloidalGrid grid(0.001, 0.15, 0.1);
  PoloidalFields f(grid);
  for (int iz = 0; iz < 40; ++iz)
    for (int k = 0; k < 10; ++k) f.add(0.1495, (iz + 0.05 + 0.1 * k) * 1e-3, 0, 0, 0);
  for (int ir = 110; ir < 150; ++ir)
    for (int k = 0; k < 10; ++k) f.add((ir + 0.05 + 0.1 * k) * 1e-3, 0.0045, 0, 0, 0);  // z 4-5 mm: not the layer
  for (int ir = 110; ir < 150; ++ir)
    for (int k = 0; k < 10; ++k) f.add((ir + 0.05 + 0.1 * k) * 1e-3, 0.0025, 0, 0, 0);
  f.add(0.12, 0.05, 0, 0, 0);  // away from both layers
  TableBins bins;
  bins.cells = {1, 2, 3};
  const TorusShape s = torus_shape(f, bins, 0.002, 0.15);
  // the wall layer: the column r 149-150 (40 bands of 10) plus the plate-layer samples at r >= 146
  // mm, z 2-3 and 4-5 mm (4 columns x 10 each, twice): 480 samples, 95 % = 456; below z = 2 mm 20,
  // in 2-3 mm 10 + 40 = 50 (70), 3-4 mm 10 (80), 4-5 mm 50 (130), then 10 per mm: 456 at 37.6 mm
  EXPECT_NEAR(s.height_at_wall, 0.0376, 1e-12);
  // the plate layer (z < 4 mm): the r 110-150 row at z 2-3 mm (400) plus the wall column's z 0-4 mm
  // (40 at r 149-150): 440, 95 % = 418 from the wall: the first mm holds 10 + 40 = 50, then 10 per
  // mm: 418 at 1 + 36.8 = 37.8 mm
  EXPECT_NEAR(s.width_at_plate, 0.0378, 1e-12);
  EXPECT_NEAR(s.area, 3e-6, 1e-18);
  EXPECT_EQ(torus_shape(PoloidalFields(grid), bins, 0.002, 0.15).height_at_wall, 0.0);
}

// Doubling the averaging window moves no Tables 3-4 rate beyond its standard error: a stationary
// flow made by hand (1 mm cells, r_a = 20 mm, 100 pellets): pellet samples and Poisson collisions
// per cell at fixed rates, a torus of busy cells (r 10-19 mm, z 0-5 mm, 40 (ir - 9) collisions per
// second) and a spray above it (z 6-29 mm, every r, 0.04 per second, 0.8 % of the samples) that a
// short window mostly misses; each collision also hits the plate at its r and the wall at its z.
// Windows of 1 s and 2 s (the first half of the second), 0.1 s blocks as the run makes them, 40
// independent replicas. In units of the 1 s mean's block standard error (SE), over the replicas:
// the 2 s mean's shift from the 1 s mean has an r.m.s. below 1 (expected 0.7, the second half's
// own scatter halved, a little more from SE's own scatter over 10 blocks), and the 1 s mean's
// distance from the rates the process was built with (by hand below, eq. 5-7 in mm) one below 1.5
// (expected 1); the mean over "the bins with at least one collision" (the earlier rule) moves by a
// median of more than 5 SE, as the longer window reaches more of the spray: the test tells the
// rules apart.
TEST(SpheronizerTables, DoublingTheWindowMovesNoRateBeyondItsStandardError) {
  const PoloidalGrid grid(0.001, 0.02, 0.03);
  const double r_a = 0.02, r_p = 0.002, block_s = 0.1;
  const std::uint64_t np = 100;
  const int blocks = 20;  // 2 s; the 1 s window is the first 10
  auto in_torus = [](int ir, int iz) { return ir >= 10 && iz < 6; };
  auto per_second = [&](int ir, int iz) { return in_torus(ir, iz) ? 40.0 * (ir - 9) : (iz >= 6 ? 0.04 : 0.0); };
  // the built-in rates, in the tables' units (1e-4 /(s mm^3), 1e-4 /(s mm^2)), by hand: eq. 5
  // 2 lambda / (1 mm pi ((r+1)^2 - r^2) N_p), eq. 6 lambda_r / (pi ((r+1)^2 - r^2) N_p) with
  // lambda_r the column's sum, eq. 7 lambda_z / (1 mm 2 pi 20 mm N_p) with lambda_z the row's sum
  double ncp = 0, ncf = 0, ncw = 0;
  for (int iz = 0; iz < 6; ++iz)
    for (int ir = 10; ir < 20; ++ir) ncp += 2 * per_second(ir, iz) / (M_PI * (2 * ir + 1) * 100) / 1e-4 / 60;
  for (int ir = 10; ir < 20; ++ir) {
    double column = 0;
    for (int iz = 0; iz < 30; ++iz) column += per_second(ir, iz);
    ncf += column / (M_PI * (2 * ir + 1) * 100) / 1e-4 / 10;
  }
  for (int iz = 0; iz < 6; ++iz) {
    double row = 0;
    for (int ir = 0; ir < 20; ++ir) row += per_second(ir, iz);
    ncw += row / (2 * M_PI * 20 * 100) / 1e-4 / 6;
  }
  const std::map<std::string, double> built{{"Ncp", ncp}, {"Ncf", ncf}, {"Ncw", ncw}};
  TableBins every;  // the earlier rule: every bin of the grid with at least one collision
  for (int k = 0; k < grid.nr * grid.nz; ++k) every.cells.push_back(k);
  for (int ir = 0; ir < grid.nr; ++ir) every.annuli.push_back(ir);
  for (int iz = 0; iz < grid.nz; ++iz) every.bands.push_back(iz);
  auto occupied_mean = [&](const CollisionStatistics& c, double window, const std::string& q) {
    std::vector<double> hit;
    const auto rates_of_every_bin = table_rates(c, window, np, every);  // held: the loop reads into it
    for (double x : rates_of_every_bin.at(q))
      if (x > 0) hit.push_back(x);
    return mean_std(hit).mean;
  };
  const std::vector<std::string> rates{"Ncp", "Ncf", "Ncw"};
  std::map<std::string, std::vector<double>> shift, off_built, old_shift;  // in SE, per replica
  const int replicas = 40;
  for (int replica = 0; replica < replicas; ++replica) {
    std::mt19937_64 rng(20261223 + replica);
    PoloidalFields f1(grid), f2(grid);
    CollisionStatistics c1(grid, r_a, 0.28), c2(grid, r_a, 0.28);
    std::vector<PoloidalFields> fb(blocks, PoloidalFields(grid));
    std::vector<CollisionStatistics> cb(blocks, CollisionStatistics(grid, r_a, 0.28));
    for (int b = 0; b < blocks; ++b)
      for (int iz = 0; iz < grid.nz; ++iz)
        for (int ir = 0; ir < grid.nr; ++ir) {
          const double x = (ir + 0.5) * 1e-3, z = (iz + 0.5) * 1e-3;
          std::vector<PoloidalFields*> fs{&f2, &fb[b]};
          std::vector<CollisionStatistics*> cs{&c2, &cb[b]};
          if (b < blocks / 2) fs.push_back(&f1), cs.push_back(&c1);
          for (int k = in_torus(ir, iz) ? 1000 : iz >= 6 ? 1 : 0; k > 0; --k)
            for (PoloidalFields* f : fs) f->add(x, z, 0, 0, 0);
          std::poisson_distribution<int> n(per_second(ir, iz) * block_s);
          for (int k = n(rng); k > 0; --k)
            for (CollisionStatistics* c : cs) {
              c->add(CollisionClass::particle, x, z, 0.1, 0, 0, 0, 0);
              c->add(CollisionClass::plate, x, 0.0, 0.1, 0, 0, 0, 0);
              c->add(CollisionClass::wall, r_a, z, 0.1, 0, 0, 0, 0);
            }
        }
    const TableBins bins1 = table_bins(f1, r_p, r_a), bins2 = table_bins(f2, r_p, r_a);
    ASSERT_EQ(bins1.cells.size(), 60u);  // the torus, not the spray
    ASSERT_EQ(bins1.cells, bins2.cells);
    ASSERT_EQ(bins1.annuli.size(), 10u);
    ASSERT_EQ(bins1.bands.size(), 6u);
    const auto m1 = table_means(f1, c1, 1.0, np, bins1), m2 = table_means(f2, c2, 2.0, np, bins2);
    std::map<std::string, std::vector<double>> block_means;
    for (int b = 0; b < blocks / 2; ++b)
      for (const auto& [q, v] : table_means(fb[b], cb[b], block_s, np, bins1)) block_means[q].push_back(v);
    for (const std::string& q : rates) {
      const double se = mean_std(block_means[q]).std / std::sqrt(static_cast<double>(blocks / 2));
      ASSERT_GT(se, 0.0) << q;
      shift[q].push_back((m2.at(q) - m1.at(q)) / se);
      off_built[q].push_back((m1.at(q) - built.at(q)) / se);
      old_shift[q].push_back((occupied_mean(c2, 2.0, q) - occupied_mean(c1, 1.0, q)) / se);
    }
  }
  auto rms = [](const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x * x;
    return std::sqrt(s / static_cast<double>(v.size()));
  };
  for (const std::string& q : rates) {
    std::vector<double> old = old_shift[q];
    for (double& x : old) x = std::abs(x);
    std::nth_element(old.begin(), old.begin() + replicas / 2, old.end());
    std::printf(
        "[window] %s over %d replicas: 1 s -> 2 s shift r.m.s. %.2f SE (largest %.2f), 1 s mean off the "
        "built rate %.2f SE r.m.s.; earlier rule's shift median %.1f SE\n",
        q.c_str(), replicas, rms(shift[q]),
        *std::max_element(shift[q].begin(), shift[q].end(),
                          [](double x, double y) { return std::abs(x) < std::abs(y); }),
        rms(off_built[q]), old[replicas / 2]);
    EXPECT_LT(rms(shift[q]), 1.0) << q;
    EXPECT_LT(rms(off_built[q]), 1.5) << q;
    EXPECT_GT(old[replicas / 2], 5.0) << q;
  }
}
}  // namespace
}  // namespace spheronizer

// Streaming collision statistics: moments and histograms instead of every collision's values, a
// restart size set by the grid alone.
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

namespace spheronizer {
namespace {

// long-double two-pass reference, independent of both implementations under comparison
MeanStd reference(const std::vector<double>& v) {
  long double s = 0;
  for (double x : v) s += x;
  const long double m = s / v.size();
  long double q = 0;
  for (double x : v) q += (x - m) * (x - m);
  return {static_cast<double>(m), static_cast<double>(std::sqrt(q / (v.size() - 1))), v.size()};
}

double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

TEST(SpheronizerMoments, OneToNGivesTheClosedForm) {
  RunningMoments m;
  const std::uint64_t n = 100001;
  for (std::uint64_t k = 1; k <= n; ++k) m.add(static_cast<double>(k));
  const MeanStd r = m.result();
  EXPECT_EQ(r.n, n);
  EXPECT_EQ(r.mean, 0.5 * (n + 1));  // the compensated sum of integers below 2^53 is exact
  // sample variance of 1..n: n (n + 1) / 12
  EXPECT_NEAR(r.std / std::sqrt(n * (n + 1.0) / 12.0), 1.0, 1e-14);
  EXPECT_EQ(m.min(), 1.0);
  EXPECT_EQ(m.max(), static_cast<double>(n));
  EXPECT_EQ(RunningMoments().result().n, 0u);
  RunningMoments one;
  one.add(0.3);
  EXPECT_EQ(one.result().mean, 0.3);
  EXPECT_EQ(one.result().std, 0.0);
}

// The bound of "the same to rounding of the summation order": old (every value in a vector, two
// passes, mean_std) and new (streaming) on a million constructed collisions.
TEST(SpheronizerMoments, StreamingAgreesWithTheStoredTwoPassTo1e12) {
  std::mt19937_64 rng(11);
  // forces like Table 3's F_c,p = 0.052 +- 0.082 N: log-normal, heavy tail
  std::lognormal_distribution<double> force(std::log(0.03), 1.1);
  // durations near 2.5e-4 s with a spread of 1e-3 relative: an ill-conditioned variance (cv 1e-3)
  std::normal_distribution<double> duration(2.5e-4, 2.5e-7);
  std::uniform_real_distribution<double> speed(0.0, 3.0);
  const PoloidalGrid grid(0.001, 0.15, 0.24);
  CollisionStatistics stats(grid, 0.15, 0.28);
  std::vector<double> f, d, s;
  const int n = 1000000;
  for (int k = 0; k < n; ++k) {
    f.push_back(force(rng));
    d.push_back(duration(rng));
    s.push_back(speed(rng));
    stats.add(CollisionClass::particle, 0.1, 0.01, f.back(), d.back(), s.back(), 0.0, f.back());
  }
  double worst_mean = 0, worst_std = 0;
  const std::pair<MeanStd, const std::vector<double>*> cases[] = {{stats.force(CollisionClass::particle), &f},
                                                                  {stats.duration(CollisionClass::particle), &d},
                                                                  {stats.impact_speed(CollisionClass::particle), &s},
                                                                  {stats.mean_force(CollisionClass::particle), &f}};
  for (const auto& [streamed, values] : cases) {
    const MeanStd old = mean_std(*values), exact = reference(*values);
    ASSERT_EQ(streamed.n, static_cast<std::uint64_t>(n));
    worst_mean = std::max(worst_mean, rel(streamed.mean, old.mean));
    worst_std = std::max(worst_std, rel(streamed.std, old.std));
    // both within the bound of the long-double reference
    EXPECT_LT(rel(streamed.mean, exact.mean), 1e-12);
    EXPECT_LT(rel(old.mean, exact.mean), 1e-12);
    EXPECT_LT(rel(streamed.std, exact.std), 1e-12);
    EXPECT_LT(rel(old.std, exact.std), 1e-12);
  }
  std::printf("streaming vs stored two-pass over 1e6 collisions: mean %.2e, std %.2e relative\n", worst_mean,
              worst_std);
  EXPECT_LT(worst_mean, 1e-12);
  EXPECT_LT(worst_std, 1e-12);
  // Table 3-4 F_c: table_means reads the streamed mean
  EXPECT_EQ(table_means(PoloidalFields(grid), stats, 1.0, 1, TableBins{}).at("Fcp"),
            stats.force(CollisionClass::particle).mean);
}

TEST(SpheronizerCollisions, CollisionsAboveTheBreakageForceAreCountedAsTheyCome) {
  const PoloidalGrid grid(0.001, 0.1, 0.05);
  CollisionStatistics c(grid, 0.1, 0.28);
  for (double f : {0.1, 0.28, 0.29, 0.5, 0.27}) c.add(CollisionClass::wall, 0.1, 0.01, f, 0, 0, 0, 0);
  c.add(CollisionClass::plate, 0.05, 0.0, 1.0, 0, 0, 0, 0);
  EXPECT_EQ(c.above_breakage(CollisionClass::wall), 2u);  // 0.29 and 0.5: strictly above
  EXPECT_DOUBLE_EQ(c.fraction_above_breakage(CollisionClass::wall), 0.4);
  EXPECT_DOUBLE_EQ(c.fraction_above_breakage(CollisionClass::plate), 1.0);
  EXPECT_EQ(c.fraction_above_breakage(CollisionClass::lid), 0.0);  // no collision: 0, not NaN
  EXPECT_EQ(c.wall_count(10), 5u);
}

TEST(SpheronizerHistogram, LogBinsHoldHandPlacedValues) {
  LogHistogram h(1e-3, 3, 10);  // 1e-3 .. 1, 30 bins
  ASSERT_EQ(h.bins(), 30);
  for (int k = 0; k <= 30; ++k) EXPECT_NEAR(h.edge(k) / (1e-3 * std::pow(10.0, k / 10.0)), 1.0, 1e-15);
  // bin of x: floor(10 log10(x / 1e-3)); 2e-3 -> 3.01 -> 3, 0.05 -> 16.99 -> 16, 0.3 -> 24.77 -> 24
  for (double x : {2e-3, 0.05, 0.05, 0.3, 0.0, -1.0, 5.0, std::nan("")}) h.add(x);
  EXPECT_EQ(h.count(3), 1u);
  EXPECT_EQ(h.count(16), 2u);
  EXPECT_EQ(h.count(24), 1u);
  EXPECT_EQ(h.below(), 2u);  // 0 and -1
  EXPECT_EQ(h.above(), 2u);  // 5 and NaN
  std::uint64_t total = h.below() + h.above();
  for (int k = 0; k < h.bins(); ++k) total += h.count(k);
  EXPECT_EQ(total, 8u);
  // on an edge: the bin above it
  LogHistogram e(1e-3, 3, 10);
  e.add(e.edge(7));
  EXPECT_EQ(e.count(7), 1u);
}

void add_events(CollisionStatistics& c, std::mt19937_64& rng, int n) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < n; ++k)
    c.add(static_cast<CollisionClass>(k % 4), 0.1 * u(rng), 0.05 * u(rng), 0.5 * u(rng), 1e-3 * u(rng), u(rng),
          1e-6 * u(rng), 0.2 * u(rng));
}

std::string bytes(const CollisionStatistics& c) {
  std::ostringstream o;
  c.write(o);
  return o.str();
}

TEST(SpheronizerCollisions, WrittenSizeDoesNotGrowWithTheCollisions) {
  const PoloidalGrid grid(0.001, 0.1, 0.05);
  std::mt19937_64 rng(5);
  CollisionStatistics none(grid, 0.1, 0.28), few(grid, 0.1, 0.28), many(grid, 0.1, 0.28);
  add_events(few, rng, 10);
  add_events(many, rng, 200000);
  EXPECT_EQ(bytes(few).size(), bytes(none).size());
  EXPECT_EQ(bytes(many).size(), bytes(none).size());
  // set by the grid: 100 x 50 cells, 100 annuli, 50 bands (count + force sum each) plus a fixed part
  const std::size_t grid_part = (100 * 50 + 100 + 50) * 16;
  EXPECT_GT(bytes(none).size(), grid_part);
  EXPECT_LT(bytes(none).size(), grid_part + 32 * 1024);
}

TEST(SpheronizerCollisions, ReadContinuesWithTheSameBits) {
  const PoloidalGrid grid(0.001, 0.1, 0.05);
  std::mt19937_64 r1(9), r2(9);
  CollisionStatistics whole(grid, 0.1, 0.28), first(grid, 0.1, 0.28), second(grid, 0.1, 0.28);
  add_events(whole, r1, 3000);
  add_events(whole, r1, 5000);
  add_events(first, r2, 3000);
  std::istringstream in(bytes(first));
  ASSERT_TRUE(second.read(in));
  add_events(second, r2, 5000);
  EXPECT_EQ(bytes(second), bytes(whole));
  const double a = second.force(CollisionClass::plate).std, b = whole.force(CollisionClass::plate).std;
  EXPECT_EQ(std::memcmp(&a, &b, sizeof a), 0);
  EXPECT_EQ(second.count(CollisionClass::lid), 2000u);
}

TEST(SpheronizerCollisions, ReadRejectsAnotherGridSetupFormatOrATruncatedStream) {
  const PoloidalGrid grid(0.001, 0.1, 0.05);
  std::mt19937_64 rng(2);
  CollisionStatistics c(grid, 0.1, 0.28);
  add_events(c, rng, 100);
  const std::string good = bytes(c);
  auto rejects = [&](CollisionStatistics target, const std::string& stream) {
    const std::string before = bytes(target);
    std::istringstream in(stream);
    const bool ok = target.read(in);
    EXPECT_EQ(bytes(target), before) << "a failed read changed the statistics";
    return !ok;
  };
  EXPECT_TRUE(rejects(CollisionStatistics(PoloidalGrid(0.002, 0.1, 0.05), 0.1, 0.28), good));  // cell
  EXPECT_TRUE(rejects(CollisionStatistics(PoloidalGrid(0.001, 0.1, 0.06), 0.1, 0.28), good));  // height
  EXPECT_TRUE(rejects(CollisionStatistics(grid, 0.11, 0.28), good));                           // wall radius
  EXPECT_TRUE(rejects(CollisionStatistics(grid, 0.1, 0.3), good));                             // breakage force
  EXPECT_TRUE(rejects(CollisionStatistics(grid, 0.1, 0.28), good.substr(0, good.size() / 2)));
  EXPECT_TRUE(rejects(CollisionStatistics(grid, 0.1, 0.28), good.substr(0, good.size() - 1)));
  EXPECT_TRUE(rejects(CollisionStatistics(grid, 0.1, 0.28), ""));
  // the previous format: the four class counts first, then the per-bin vectors
  std::string old(4 * 8, '\0');
  old[0] = 7;
  EXPECT_TRUE(rejects(CollisionStatistics(grid, 0.1, 0.28), old + good));
  std::ostringstream fields;
  PoloidalFields(grid).write(fields);
  EXPECT_TRUE(rejects(CollisionStatistics(grid, 0.1, 0.28), fields.str()));
  CollisionStatistics same(grid, 0.1, 0.28);
  std::istringstream in(good);
  EXPECT_TRUE(same.read(in));
  EXPECT_EQ(bytes(same), good);
}

std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    rows.emplace_back();
    std::istringstream l(line);
    for (std::string cell; std::getline(l, cell, ',');) rows.back().push_back(cell);
  }
  return rows;
}

TEST(SpheronizerCollisions, DistributionsCsvHasEveryBinWithItsCounts) {
  const PoloidalGrid grid(0.001, 0.1, 0.05);
  CollisionStatistics c(grid, 0.1, 0.28);
  // max force 0.05 N: bin floor(10 log10(0.05 / 1e-6)) = floor(46.99) = 46; 2 N: floor(63.01) = 63
  c.add(CollisionClass::particle, 0.05, 0.01, 0.05, 0.0, 0.5, 1e-7, 0.02);
  c.add(CollisionClass::particle, 0.05, 0.01, 0.05, 2e-4, 0.5, 1e-7, 0.02);
  c.add(CollisionClass::particle, 0.05, 0.01, 2.0, 2e-4, 0.5, 1e-7, 0.02);
  c.add(CollisionClass::plate, 0.05, 0.0, 5e3, 2e-4, 0.5, 1e-7, 0.02);  // above 1e3 N
  std::ostringstream o;
  c.write_distributions(o);
  const auto rows = csv_rows(o.str());
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(rows[0],
            (std::vector<std::string>{"class", "quantity", "unit", "bin", "bin_low", "bin_high", "count", "fraction"}));
  // 4 classes x (90 + 90 + 80 + 160 + 90 bins + below + above)
  EXPECT_EQ(rows.size(), 1u + 4u * (90 + 90 + 80 + 160 + 90 + 5 * 2));
  std::map<std::string, std::vector<std::string>> by_key;
  for (std::size_t k = 1; k < rows.size(); ++k) {
    ASSERT_EQ(rows[k].size(), 8u) << k;
    by_key[rows[k][0] + "/" + rows[k][1] + "/" + rows[k][3]] = rows[k];
    if (rows[k][0] == "lid" || rows[k][0] == "wall") {
      EXPECT_EQ(rows[k][6], "0");
    }
  }
  EXPECT_EQ(by_key.at("particle/max_normal_force/46")[6], "2");
  EXPECT_NEAR(std::stod(by_key.at("particle/max_normal_force/46")[7]), 2.0 / 3.0, 1e-15);
  EXPECT_NEAR(std::stod(by_key.at("particle/max_normal_force/46")[4]), 1e-6 * std::pow(10.0, 4.6), 1e-18);
  EXPECT_EQ(by_key.at("particle/max_normal_force/63")[6], "1");
  EXPECT_EQ(by_key.at("particle/max_normal_force/46")[2], "N");
  // a zero duration falls below the lowest edge; the row spans [0, 1e-7)
  const auto& below = by_key.at("particle/duration/below");
  EXPECT_EQ(below[6], "1");
  EXPECT_EQ(std::stod(below[4]), 0.0);
  EXPECT_NEAR(std::stod(below[5]), 1e-7, 1e-22);
  const auto& above = by_key.at("plate/max_normal_force/above");
  EXPECT_EQ(above[6], "1");
  EXPECT_EQ(std::stod(above[5]), 5e3);
  EXPECT_EQ(by_key.at("plate/max_normal_force/0")[6], "0");
}

}  // namespace
}  // namespace spheronizer

namespace spheronizer {
namespace {

// The steady-state rule (README): the mean toroidal speed at the end of every 0.05 s of spinning;
// steady at the first window end at or after spinup_min_s where the last three values lie within
// 3 % of the last, else stopped at spinup_max_s without a plateau. Constructed series, the
// expected window counted by hand. Returns the window (1, 2, ...) at which the spin-up ends.
int spin_up_end(const std::vector<double>& series, double min_s, double max_s, bool& steady) {
  std::vector<double> means;
  for (double m : series) {
    means.push_back(m);
    const SpinUpCheck c = spin_up_check(means, 0.05 * static_cast<double>(means.size()), min_s, max_s);
    if (c.done) {
      steady = c.steady;
      return static_cast<int>(means.size());
    }
  }
  steady = false;
  return -1;
}

TEST(SpheronizerSteadyState, PlateauRuleOnConstructedSeries) {
  bool steady = false;
  // a ramp 0.1, 0.2, ..., 1.0 (window 10) then flat: windows 10, 11, 12 all 1.0 only at window 12
  // (window 11: 0.9, 1.0, 1.0, 10 % off); spinup_min 0.2 s is long past
  std::vector<double> ramp;
  for (int k = 1; k <= 40; ++k) ramp.push_back(std::min(1.0, 0.1 * k));
  EXPECT_EQ(spin_up_end(ramp, 0.2, 3.0, steady), 12);
  EXPECT_TRUE(steady);
  // flat from the start: a plateau at window 3 (0.15 s), but not before spinup_min_s = 0.8 s:
  // the spin-up ends at window 16 (0.80 s), the README's "at least 0.8 s"
  const std::vector<double> flat(40, 1.3);
  EXPECT_EQ(spin_up_end(flat, 0.8, 3.0, steady), 16);
  EXPECT_TRUE(steady);
  // 3 % of the last value: 1.0, 1.029, 1.0 is a plateau (2.9 %), 1.0, 1.031, 1.0 is not (3.1 %);
  // 1, 1, 0.9705 is not (0.0295 > 0.03 * 0.9705 = 0.0291), 0.9705, 1, 1 is (0.0295 < 0.03)
  EXPECT_EQ(spin_up_end({1.0, 1.029, 1.0}, 0.0, 3.0, steady), 3);
  EXPECT_TRUE(steady);
  EXPECT_EQ(spin_up_end({1.0, 1.031, 1.0, 1.0, 1.0}, 0.0, 3.0, steady), 5);  // windows 3-5
  EXPECT_EQ(spin_up_end({1.0, 1.0, 0.9705, 0.9705, 0.9705}, 0.0, 3.0, steady), 5);
  EXPECT_EQ(spin_up_end({0.9705, 1.0, 1.0}, 0.0, 3.0, steady), 3);
  // a speed that keeps swinging by 10 %: no plateau, stopped at spinup_max_s = 1 s (window 20)
  std::vector<double> swing;
  for (int k = 0; k < 40; ++k) swing.push_back(k % 2 ? 1.1 : 1.0);
  EXPECT_EQ(spin_up_end(swing, 0.8, 1.0, steady), 20);
  EXPECT_FALSE(steady);
  // a plateau reached exactly at spinup_max_s counts as steady
  std::vector<double> late(17, 1.0);
  for (int k = 0; k < 17; ++k) late[k] = k % 2 ? 1.0 : 1.1;  // window 17: 1.1
  late.insert(late.end(), {1.0, 1.0, 1.0});                  // windows 18-20
  EXPECT_EQ(spin_up_end(late, 0.8, 1.0, steady), 20);
  EXPECT_TRUE(steady);
}

}  // namespace
}  // namespace spheronizer

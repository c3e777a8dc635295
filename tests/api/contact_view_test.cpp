// The embedding API on a two-particle collision: contact view fields and begin/end events.
#include <gtest/gtest.h>

#include "../support/scenes.hpp"

namespace dem::test {
namespace {

TEST(ContactApi, TwoParticleCollisionGivesOneBeginOneEndAndAConsistentView) {
  WorldConfig cfg;
  cfg.gravity = {0, 0, 0};
  World w = must(World::create(cfg));
  MaterialDef mat;
  const MaterialId mid = must(w.add_material(mat));
  // b (id 1) comes from +x towards a (id 0) with an offset in y: an oblique impact
  const ParticleId a = must(w.add_sphere({{0, 0, 0}, kRadius, {}, {}, mid}));
  const ParticleId b = must(w.add_sphere({{0.0045, 0.001, 0}, kRadius, {-1.0, 0, 0}, {}, mid}));
  std::vector<ContactEvent> events;
  std::vector<ContactView> seen;
  // a second path to the collision's location: the centres after each step, their overlap and midpoint
  double deepest = 0;
  Vec3 midpoint_at_deepest{};
  w.add_observer(
      {1,
       [&](const World& world) {
         for (const auto& c : world.contacts()) seen.push_back(c);
         const ParticleView p = world.particles();
         const std::size_t ia = p.id[0] == a.value ? 0 : 1, ib = 1 - ia;
         const double dx = p.pos_x[ib] - p.pos_x[ia], dy = p.pos_y[ib] - p.pos_y[ia], dz = p.pos_z[ib] - p.pos_z[ia];
         const double overlap = 2 * kRadius - std::sqrt(dx * dx + dy * dy + dz * dz);
         if (overlap > deepest) {
           deepest = overlap;
           midpoint_at_deepest = {p.pos_x[ia] + 0.5 * dx, p.pos_y[ia] + 0.5 * dy, p.pos_z[ia] + 0.5 * dz};
         }
       },
       [&](const World&, std::span<const ContactEvent> ev) { events.insert(events.end(), ev.begin(), ev.end()); }});
  must(w.advance(0.003).status);
  ASSERT_EQ(events.size(), 2u);
  const ContactEvent& begin = events[0];
  const ContactEvent& end = events[1];
  EXPECT_EQ(begin.type, ContactEvent::Type::begin);
  EXPECT_EQ(end.type, ContactEvent::Type::end);
  EXPECT_EQ(begin.contact.contact_id, end.contact.contact_id);
  EXPECT_NE(begin.contact.contact_id, 0u);
  EXPECT_EQ(begin.contact.kind, ContactKind::particle_particle);
  EXPECT_EQ(begin.contact.a, a);
  EXPECT_EQ(begin.contact.b, b);
  EXPECT_GT(end.step, begin.step);
  EXPECT_EQ(end.contact.start_step, begin.step);
  ASSERT_FALSE(seen.empty());
  double max_force = 0;
  Vec3 at_max{};
  for (const ContactView& c : seen) {
    if (c.normal_force > max_force) at_max = c.peak_position;
    EXPECT_EQ(c.contact_id, begin.contact.contact_id);
    EXPECT_GT(c.overlap, 0.0);
    EXPECT_GE(c.normal_force, 0.0);
    EXPECT_NEAR(std::hypot(c.normal.x, c.normal.y, c.normal.z), 1.0, 1e-12);
    EXPECT_GT(c.normal.x, 0.9);  // from a (at the origin) towards b (at +x)
    // v_a - v_b along the normal is positive while approaching
    max_force = std::max(max_force, c.normal_force);
    // the tangential force obeys the Coulomb limit
    const double ft = std::hypot(c.tangential_force.x, c.tangential_force.y, c.tangential_force.z);
    EXPECT_LE(ft, mat.contact.friction * c.normal_force * (1 + 1e-12) + 1e-300);
  }
  EXPECT_DOUBLE_EQ(end.contact.max_normal_force, max_force);
  // the collision's location: the contact point of the step with the largest normal force, which
  // lies between the two centres (a at the origin, b near x = 4 mm)
  EXPECT_EQ(end.contact.peak_position.x, at_max.x);
  EXPECT_EQ(end.contact.peak_position.y, at_max.y);
  // ... and, independently of the engine's contact fields, the midpoint of the two centres (equal
  // radii: r - delta/2 from each) at the step of the deepest overlap computed from the positions
  // (zeta = 0: the Walton-Braun force grows with the overlap, so it peaks there); rounding of
  // coordinates of a few mm: 1e-15 m
  ASSERT_GT(deepest, 0.0);
  EXPECT_NEAR(end.contact.peak_position.x, midpoint_at_deepest.x, 1e-15);
  EXPECT_NEAR(end.contact.peak_position.y, midpoint_at_deepest.y, 1e-15);
  EXPECT_NEAR(end.contact.peak_position.z, midpoint_at_deepest.z, 1e-15);
  EXPECT_GT(end.contact.peak_position.x, 0.0015);
  EXPECT_LT(end.contact.peak_position.x, 0.0025);
  EXPECT_GT(begin.contact.impact_speed, 0.0);
  // e = 0.25: 1 - e^2 of the normal kinetic energy (and some tangential) is dissipated
  EXPECT_GT(end.contact.dissipated_work, 0.0);
  const double v_n = begin.contact.impact_speed, m_eff = 0.5 * pellet_mass();
  EXPECT_GT(end.contact.dissipated_work, 0.5 * m_eff * v_n * v_n * (1 - 0.25 * 0.25) * 0.98);
}

TEST(ContactApi, WallContactIsReportedWithItsWall) {
  WorldConfig cfg;
  World w = must(World::create(cfg));
  const MaterialId mid = must(w.add_material({}));
  must(w.add_plane_wall({{0, 0, -0.1}, {0, 0, 1}, {}, mid}));
  const WallId floor = must(w.add_plane_wall({{0, 0, 0}, {0, 0, 1}, {}, mid}));
  must(w.add_sphere({{0, 0, kRadius + 1e-4}, kRadius, {}, {}, mid}));
  must(w.advance(0.05).status);
  const auto cs = w.contacts();
  ASSERT_EQ(cs.size(), 1u);
  EXPECT_EQ(cs[0].kind, ContactKind::particle_wall);
  EXPECT_EQ(cs[0].wall, floor);
  EXPECT_NEAR(cs[0].normal.z, -1.0, 1e-15);  // particle -> wall
}

TEST(Health, ParticleLeavingTheDomainIsCountedAndReported) {
  WorldConfig cfg;
  cfg.gravity = {0, 0, 0};
  cfg.domain_min = {-0.01, -0.01, -0.01};
  cfg.domain_max = {0.01, 0.01, 0.01};
  World w = must(World::create(cfg));
  const MaterialId mid = must(w.add_material({}));
  const ParticleId runaway = must(w.add_sphere({{0.005, 0, 0}, kRadius, {2.0, 0, 0}, {}, mid}));
  for (int k = 0; k < 5; ++k) must(w.add_sphere({{-0.008 + 0.004 * k, 0.006, 0}, kRadius, {}, {}, mid}));
  const StepStatus s = w.advance(0.01);
  EXPECT_TRUE(s.ok());
  EXPECT_EQ(s.lost_particles, 1u);
  ASSERT_EQ(w.lost_particles().size(), 1u);
  EXPECT_EQ(w.lost_particles()[0].id, runaway);
  EXPECT_GT(w.lost_particles()[0].position.x, 0.01);
  EXPECT_NEAR(w.lost_particles()[0].velocity.x, 2.0, 1e-12);
  EXPECT_EQ(w.particles().size(), 5u);
  EXPECT_EQ(w.index_of(runaway), -1);
  for (std::uint32_t id = 1; id <= 5; ++id) {  // the others are still found by id
    const std::int64_t i = w.index_of(ParticleId{id});
    ASSERT_GE(i, 0);
    EXPECT_EQ(w.particles().id[static_cast<std::size_t>(i)], id);
  }
}

}  // namespace
}  // namespace dem::test

// The analytic cross-hatched plate: multi-stud contacts, resting heights over grooves and
// crossings, small particles on the groove floor, frozen sides and the tunnelling counter.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "../support/scenes.hpp"
#include "hatched_plate.hpp"

namespace dem::test {
namespace {

constexpr double kStud = 0.003, kGroove = 0.002, kDepth = 0.0015, kPitch = kStud + kGroove;

struct PlateScene {
  World world;
  WallId plate;
  ParticleId particle;
};

PlateScene plate_scene(double radius, Vec3 position, Vec3 velocity, double k_load, double friction, double zeta,
                       double omega, Vec3 gravity) {
  WorldConfig cfg;
  cfg.gravity = gravity;
  cfg.domain_min = {-0.2, -0.2, -0.05};
  cfg.domain_max = {0.2, 0.2, 0.2};
  World w = must(World::create(cfg));
  MaterialDef mat;
  mat.contact.k_load = k_load;
  mat.contact.restitution = 0.25;
  mat.contact.friction = friction;
  mat.contact.normal_damping_ratio = zeta;
  const MaterialId m = must(w.add_material(mat));
  HatchedPlateDef plate;
  plate.radius = 0.15;
  plate.angular_velocity = omega;
  plate.material = m;
  const WallId pid = must(w.add_hatched_plate(plate));
  const ParticleId p = must(w.add_sphere({position, radius, velocity, {}, m}));
  return {std::move(w), pid, p};
}

std::vector<ContactView> plate_contacts(const World& w, WallId plate) {
  std::vector<ContactView> out;
  for (const auto& c : w.contacts())
    if (c.kind == ContactKind::particle_wall && c.wall == plate) out.push_back(c);
  return out;
}

TEST(HatchedPlate, SphereOverAGrooveCrossingRestsOnFourStudsWithNoLateralForce) {
  // the crossing next to the central stud: (p/2, p/2); the four stud corners are sqrt(2) mm away
  PlateScene s =
      plate_scene(kRadius, {0.5 * kPitch, 0.5 * kPitch, kDepth + kRadius}, {}, kLoad, 0.5, 0.5, 0.0, {0, 0, -9.81});
  must(s.world.advance(0.3).status);
  const auto cs = plate_contacts(s.world, s.plate);
  ASSERT_EQ(cs.size(), 4u);
  double fx = 0, fy = 0;
  for (const auto& c : cs) {
    EXPECT_NE(c.feature, 0u);  // studs, not the floor
    EXPECT_NEAR(c.normal_force, cs[0].normal_force, 1e-9 * cs[0].normal_force);
    fx += c.normal_force * c.normal.x;
    fy += c.normal_force * c.normal.y;
  }
  EXPECT_NEAR(fx, 0.0, 1e-12);
  EXPECT_NEAR(fy, 0.0, 1e-12);
  const ParticleView v = s.world.particles();
  // sinks r - sqrt(r^2 - 2 mm^2) = 0.586 mm below the stud tops (plus the elastic overlap)
  const double rest = kDepth + std::sqrt(kRadius * kRadius - 2e-6);
  std::printf("[plate] crossing: centre %.4f mm above the stud tops (geometric %.4f mm)\n", 1e3 * (v.pos_z[0] - kDepth),
              1e3 * (rest - kDepth));
  EXPECT_NEAR(v.pos_z[0], rest, 2e-5);
  EXPECT_NEAR(v.pos_x[0], 0.5 * kPitch, 1e-9);
  EXPECT_NEAR(v.pos_y[0], 0.5 * kPitch, 1e-9);
}

TEST(HatchedPlate, SphereOverAGrooveRestsOnTwoStudEdges) {
  PlateScene s = plate_scene(kRadius, {0.5 * kPitch, 0.0, kDepth + kRadius}, {}, kLoad, 0.5, 0.5, 0.0, {0, 0, -9.81});
  must(s.world.advance(0.3).status);
  const auto cs = plate_contacts(s.world, s.plate);
  ASSERT_EQ(cs.size(), 2u);
  EXPECT_NEAR(cs[0].normal_force, cs[1].normal_force, 1e-9 * cs[0].normal_force);
  const double rest = kDepth + std::sqrt(kRadius * kRadius - 1e-6);  // sinks 0.268 mm
  EXPECT_NEAR(s.world.particles().pos_z[0], rest, 2e-5);
}

TEST(HatchedPlate, SmallParticleInAGrooveReachesTheFloor) {
  const double r = 0.0008;  // PS- of the seed: narrower than the 2 mm groove
  PlateScene s = plate_scene(r, {0.5 * kPitch, 0.0, kDepth + 2 * r}, {}, kLoad, 0.5, 0.5, 0.0, {0, 0, -9.81});
  must(s.world.advance(0.3).status);
  const auto cs = plate_contacts(s.world, s.plate);
  ASSERT_EQ(cs.size(), 1u);
  EXPECT_EQ(cs[0].feature, 0u);  // the groove floor
  EXPECT_NEAR(cs[0].normal.z, -1.0, 1e-12);
  const double m = 1500.0 * 4.0 / 3.0 * M_PI * r * r * r;
  EXPECT_NEAR(cs[0].normal_force, m * 9.81, 1e-6 * m * 9.81);  // at rest on the floor alone
  EXPECT_GT(cs[0].overlap, 0.0);
}

TEST(HatchedPlate, SmallParticlePushedIntoAStudSideTouchesSideAndFloor) {
  const double r = 0.0008;
  // in the groove next to the +x side of the central stud, pushed towards it
  PlateScene s =
      plate_scene(r, {0.5 * kStud + r + 1e-5, 0.0, r}, {-0.05, 0, 0}, kLoad, 0.0, 0.5, 0.0, {-5.0, 0, -9.81});
  must(s.world.advance(0.2).status);
  const auto cs = plate_contacts(s.world, s.plate);
  ASSERT_EQ(cs.size(), 2u);
  bool side = false, floor = false;
  for (const auto& c : cs) {
    if (c.feature == 0)
      floor = std::abs(c.normal.z + 1.0) < 1e-12;
    else
      side = std::abs(c.normal.x + 1.0) < 1e-12;  // particle -> stud: -x
  }
  EXPECT_TRUE(side);
  EXPECT_TRUE(floor);
}

// The contact with one stud lives on while the sphere slides from the stud's top over its edge:
// one begin, one end, the same contact, and the rebound keeps the restitution of eq. 4.
TEST(HatchedPlate, BouncingSphereSlidingAcrossAStudEdgeKeepsOneContact) {
  // lands 0.03 mm inside the +x edge of the central stud and slides ~0.1 mm over it during the
  // contact: the top face hands over to the edge within one contact (one feature, one history)
  PlateScene s = plate_scene(kRadius, {0.5 * kStud - 3e-5, 0.0, kDepth + kRadius + 1e-6}, {0.2, 0.0, -0.3}, kLoad, 0.0,
                             0.0, 0.0, {0, 0, 0});
  std::vector<ContactEvent> ev;
  s.world.add_observer(
      {1, nullptr, [&](const World&, std::span<const ContactEvent> e) { ev.insert(ev.end(), e.begin(), e.end()); }});
  for (int k = 0; k < 100000 && ev.size() < 2; ++k) must(s.world.advance_steps(1).status);
  ASSERT_EQ(ev.size(), 2u);
  for (const auto& e : ev)
    std::printf("[plate] %s feature %u step %llu\n", e.type == ContactEvent::Type::begin ? "begin" : "end",
                e.contact.feature, static_cast<unsigned long long>(e.step));
  EXPECT_EQ(ev[1].type, ContactEvent::Type::end);
  EXPECT_EQ(ev[0].contact.contact_id, ev[1].contact.contact_id);
  EXPECT_EQ(ev[0].contact.feature, ev[1].contact.feature);
  // energy: frictionless, so all loss is the normal hysteresis: E_out/E_in = 1 - (1 - e^2) of
  // the normal part; bounded between the pure-normal figure and 1
  const ParticleView v = s.world.particles();
  const double e_in = 0.2 * 0.2 + 0.3 * 0.3;
  const double e_out = v.vel_x[0] * v.vel_x[0] + v.vel_y[0] * v.vel_y[0] + v.vel_z[0] * v.vel_z[0];
  const double pure_normal = (0.2 * 0.2 + 0.25 * 0.25 * 0.3 * 0.3) / e_in;
  std::printf("[plate] edge slide: E_out/E_in = %.4f (pure top-face rebound %.4f)\n", e_out / e_in, pure_normal);
  const ContactView& last = ev[1].contact;
  const double separation = -(last.relative_velocity.x * last.normal.x + last.relative_velocity.y * last.normal.y +
                              last.relative_velocity.z * last.normal.z);
  const double e_eff = separation / ev[0].contact.impact_speed;
  std::printf("[plate] edge slide: normal at separation (%.3f, %.3f, %.3f), e = %.4f (eq. 4: 0.25)\n", last.normal.x,
              last.normal.y, last.normal.z, e_eff);
  EXPECT_GT(std::abs(last.normal.x), 1e-3);  // the edge acted: the normal had tilted
  // frictionless and passive: the energy kept lies within 5 % of the pure top-face rebound (the
  // history did not restart at the edge, which would have given back most of the loading energy)
  EXPECT_LT(e_out / e_in, 1.0);
  EXPECT_NEAR(e_out / e_in, pure_normal, 0.05 * pure_normal);
}

struct Impact {
  std::uint64_t tunnelled;
  double max_depth_over_radius;
  double final_z;
  double final_vz;
  Vec3 rebound;  // velocity when the first contact ended
  int contacts_begun_before_it_ended;
};

Impact impact(Vec3 at, Vec3 velocity, double k_load, double radius = kRadius) {
  PlateScene s = plate_scene(radius, at, velocity, k_load, 0.5, 0.0, 0.0, {0, 0, 0});
  Impact out{};
  bool ended = false;
  s.world.add_observer({1, nullptr, [&](const World& w, std::span<const ContactEvent> ev) {
                          for (const auto& e : ev) {
                            if (ended) continue;
                            if (e.type == ContactEvent::Type::begin) ++out.contacts_begun_before_it_ended;
                            if (e.type == ContactEvent::Type::end) {
                              const ParticleView v = w.particles();
                              out.rebound = {v.vel_x[0], v.vel_y[0], v.vel_z[0]};
                              ended = true;
                            }
                          }
                        }});
  must(s.world.advance(0.01).status);
  const OverlapStatistics o = s.world.overlap_statistics();
  const ParticleView v = s.world.particles();
  out.tunnelled = o.tunnelled_contacts;
  out.max_depth_over_radius = std::max(o.plate_stud.max_overlap_over_radius, o.plate_floor.max_overlap_over_radius);
  out.final_z = v.pos_z[0];
  out.final_vz = v.vel_z[0];
  return out;
}

// Rim-speed (15.7 m/s) normal impacts at ten times REF's K1, frictional (mu 0.5), zeta = 0: no
// tunnelling, and the rebound is eq. 4's: speed e v (e = 0.25) straight back along the face's
// normal. The top and the edge (the centre above the stud's edge line: the closest point stays on
// the top face's boundary, so the normal is the top's) with the REF pellet; the side with the
// seed's PS- pellet (r = 0.8 mm, centre at mid-groove height: a 2 mm pellet cannot reach a side
// face in a 2 mm groove, it meets the top edge). Tolerance: velocity Verlet's kink bound of
// NormalImpact, (1 + e^2)(omega_2 h)^2 / 8, with omega_2 = sqrt(K2 / m) for the wall contact and h
// the automatic step (10 steps per K2 quarter-period of the smallest pair, m_eff = m/2):
// omega_2 h = pi/20/sqrt(2), 0.16 %; the rebound's lateral components are zero (1e-9 v: rounding).
TEST(HatchedPlate, RimSpeedImpactsOnStudTopEdgeAndSideDoNotTunnelAndReboundAtEq4) {
  const double v = 15.7, k = 10.0 * kLoad, e = 0.25;  // peak overlap v sqrt(m/K) = 1.24 mm < half a stud
  const double r_small = 0.0008;
  for (const auto& [name, at, vel, radius] :
       {std::tuple{"top", Vec3{0, 0, kDepth + kRadius + 1e-4}, Vec3{0, 0, -v}, kRadius},
        std::tuple{"edge", Vec3{0.5 * kStud, 0, kDepth + kRadius + 1e-4}, Vec3{0, 0, -v}, kRadius},
        std::tuple{"side", Vec3{-0.5 * kStud - r_small - 1e-4, 0, 0.5 * kDepth + 0.1 * r_small}, Vec3{v, 0, 0},
                   r_small}}) {
    const Impact i = impact(at, vel, k, radius);
    const Vec3 expected{-e * vel.x, -e * vel.y, -e * vel.z};
    const double w2h = 0.5 * M_PI / 10.0 / std::sqrt(2.0);
    const double tol = (1 + e * e) * w2h * w2h / 8.0 * e * v;
    std::printf(
        "[plate] %s impact at %.1f m/s, K1 = %.0f N/m: max overlap %.2f r, tunnelled %llu, rebound (%.6f, %.6f, "
        "%.6f) m/s, e = %.5f\n",
        name, v, k, i.max_depth_over_radius, static_cast<unsigned long long>(i.tunnelled), i.rebound.x, i.rebound.y,
        i.rebound.z, std::hypot(i.rebound.x, i.rebound.y, i.rebound.z) / v);
    EXPECT_EQ(i.tunnelled, 0u) << name;
    EXPECT_EQ(i.contacts_begun_before_it_ended, 1) << name;  // one stud, not the floor or a neighbour
    EXPECT_NEAR(i.rebound.x, expected.x, std::abs(vel.x) > 0 ? tol : 1e-9 * v) << name;
    EXPECT_NEAR(i.rebound.y, expected.y, 1e-9 * v) << name;
    EXPECT_NEAR(i.rebound.z, expected.z, std::abs(vel.z) > 0 ? tol : 1e-9 * v) << name;
  }
}

TEST(HatchedPlate, RimSpeedImpactAtRefStiffnessIsPushedBackFromItsFrozenSide) {
  // K1 = 0.8 N/mm: a 15.7 m/s normal impact overlaps v sqrt(m/K1) = 3.9 mm, more than the stud
  // (1.5 mm high): the centre enters the stud, the counter reports it, and the frozen top side
  // (with the floor below) still throws the sphere back up; it never ends below the plate.
  const Impact i = impact({0, 0, kDepth + kRadius + 1e-4}, {0, 0, -15.7}, kLoad);
  std::printf("[plate] REF stiffness top impact at 15.7 m/s: max overlap %.2f r, tunnelled %llu, final z %.1f mm\n",
              i.max_depth_over_radius, static_cast<unsigned long long>(i.tunnelled), 1e3 * i.final_z);
  EXPECT_GT(i.final_vz, 0.0);
  EXPECT_GT(i.final_z, kDepth + kRadius);
  EXPECT_GT(i.max_depth_over_radius, 0.75);
}

// A pellet in a groove crossing of the turning plate (resting on four stud corners, sunk 0.586 mm:
// the nest holds a lateral force up to ~m g, the centripetal m Omega^2 rho = 0.48 m g here) is
// carried rigidly: v = Omega z x x, the closed form of a body turning with the plate
// (it was accepted anywhere within 0.2-1.2 Omega r). Started co-moving at the geometric rest
// height, it settles (zeta 0.5) a few um outward, where the nest's contacts supply the centripetal
// force, and turns with the plate from there. Tolerance: velocity Verlet's half-step velocity in
// the contact (the plate's surface velocity seen half a step late, turned by Omega h / 2, see
// Tangential.SphereOnATurntable...) makes the velocity's relative error <= Omega h / 2 (1.4e-4);
// its angle about the axis after 0.1 s is Omega t to the same relative figure. (Its spin, held only
// by the corners' friction, is not checked: 0.9997 Omega after the settling.)
TEST(HatchedPlate, PelletInAGrooveCrossingTurnsRigidlyWithThePlate) {
  const double omega = 10.0;
  const double x0 = 9.5 * kPitch, y0 = 0.5 * kPitch;  // a crossing 47.6 mm out
  const double z0 = kDepth + std::sqrt(kRadius * kRadius - 2e-6);
  PlateScene s =
      plate_scene(kRadius, {x0, y0, z0}, {-omega * y0, omega * x0, 0}, kLoad, 1.0, 0.5, omega, {0, 0, -9.81});
  must(s.world.set_velocity(s.particle, {-omega * y0, omega * x0, 0}, {0, 0, omega}));
  must(s.world.advance(0.1).status);
  const ParticleView v = s.world.particles();
  const double rho = std::hypot(v.pos_x[0], v.pos_y[0]);
  const double ex = -omega * v.pos_y[0], ey = omega * v.pos_x[0];
  const double err = std::hypot(v.vel_x[0] - ex, v.vel_y[0] - ey, v.vel_z[0]) / (omega * rho);
  const double angle = std::atan2(v.pos_y[0], v.pos_x[0]) - std::atan2(y0, x0);
  const double omega_h = omega * s.world.time_step();
  std::printf(
      "[plate] nested pellet after %.3f s: rho %.4f mm (from %.4f), |v - Omega z x x| = %.2e Omega rho (tol "
      "%.1e), turned %.6f rad (Omega t %.6f), spin %.4f\n",
      s.world.time(), 1e3 * rho, 1e3 * std::hypot(x0, y0), err, 0.5 * omega_h, angle, omega * s.world.time(),
      v.omega_z[0]);
  EXPECT_LT(err, 0.5 * omega_h);
  EXPECT_NEAR(angle / (omega * s.world.time()), 1.0, 0.5 * omega_h);
  EXPECT_EQ(plate_contacts(s.world, s.plate).size(), 4u);  // still in its nest
}

TEST(HatchedPlate, OnlyWholeStudsInsideTheRadius) {
  // 3 mm studs, 5 mm pitch, R = 150 mm: the peer deck's mesh has 2757 studs
  WorldConfig cfg;
  World w = must(World::create(cfg));
  const MaterialId m = must(w.add_material({}));
  HatchedPlateDef d;
  d.material = m;
  EXPECT_EQ(detail::HatchedPlate::from(d).stud_count(), 2757u);
  d.rim = RimTreatment::stud_centres_inside;  // studs overhanging the rim are kept too
  const std::uint32_t with_overhang = detail::HatchedPlate::from(d).stud_count();
  EXPECT_GT(with_overhang, 2757u);
  EXPECT_LT(with_overhang, 2757u + 4 * 60);  // a ring of at most ~2 pi R / pitch studs
  d.rim = RimTreatment::whole_studs;
  EXPECT_TRUE(w.add_hatched_plate(d).ok());
  d.groove_width = 0.0;
  EXPECT_EQ(w.add_hatched_plate(d).status().code, StatusCode::invalid_parameter);
}

}  // namespace
}  // namespace dem::test

namespace dem::test {
namespace {

// The groove floor reaches a pellet's radius past the plate's rim (the rim's edge, taken as the
// floor's plane): a pellet whose centre is 1 mm past the rim of a 50 mm plate (no stud there: the
// last whole stud ends at 46.5 mm) rests on it instead of falling past the plate; 3 mm past, beyond
// its radius, it falls. (The spheronizer's corner: a pellet pressed past the rim slid down and was lost.)
TEST(HatchedPlate, APelletJustPastTheRimRestsOnItsEdgeAndOneBeyondItsRadiusFalls) {
  for (const double past : {0.001, 0.003}) {
    WorldConfig c;
    c.domain_min = {-0.1, -0.1, -0.05};
    c.domain_max = {0.1, 0.1, 0.05};
    World w = must(World::create(c));
    const MaterialId m = must(w.add_material({}));
    HatchedPlateDef plate;
    plate.radius = 0.05;
    plate.material = m;
    must(w.add_hatched_plate(plate));
    const double rest = pellet_mass() * 9.81 / kLoad;
    must(w.add_sphere({{0.05 + past, 0, kRadius - rest}, kRadius, {}, {}, m}));
    must(w.advance(0.05).status);
    const double z = w.particles().pos_z[0];
    std::printf("[rim] centre %.0f mm past the rim: z after 0.05 s = %.3f mm\n", past * 1e3, z * 1e3);
    if (past < kRadius)
      EXPECT_NEAR(z, kRadius - rest, 1e-6);  // resting (1 um: the bounce of a start a little off the rest overlap)
    else
      EXPECT_LT(z, -0.005);  // falling: 12 mm in free fall over 0.05 s
  }
}

}  // namespace
}  // namespace dem::test

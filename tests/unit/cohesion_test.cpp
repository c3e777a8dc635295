// Cohesion (kernels/laws/cohesion.inl, LIGGGHTS 3.8's `cohesion sjkr` and `sjkr2`, tangential_reduce
// off) against closed forms and against the peer:
// - the force is -k A(delta) with each model's area, pairs of unequal spheres and walls, while
//   touching, and nothing before touch;
// - free collisions (head-on pair, sphere on a plane) give LIGGGHTS 3.8's restitution and contact
//   time (bench/peer/laws/collisions/: the decks and SUMMARY.md);
// - strong cohesion (k above the contact's stiffness) holds a pair at the overlap where
//   kn delta = k A(delta), as in LIGGGHTS;
// - every path and thread count gives the reference bits with it on (Oracle suite).
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "../support/scenes.hpp"

namespace dem::test {
namespace {

// The peer decks' material: rho 1500, Y 5e6 Pa, nu 0.3, e 0.5, mu 0.5, v_c 0.1 m/s, dt 1e-5 s
constexpr double kRho = 1500.0, kDt = 1e-5;

ContactLaw cohesive_law(CohesionModel model, double k) {
  ContactLaw l = liggghts_hooke_law(5e6, 0.3, 5e6, 0.3, 0.5, 0.5, 0.1);
  l.cohesion = model;
  l.cohesion_energy_density = k;
  return l;
}

World world_of(CohesionModel model, double k, MaterialId& id, bool wall) {
  WorldConfig c;
  c.domain_min = {-0.05, -0.05, -0.05};
  c.domain_max = {0.05, 0.05, 0.05};
  c.gravity = {0, 0, 0};
  c.time_step = kDt;
  c.allow_initial_overlaps = true;  // deep overlaps set on purpose
  c.max_initial_overlap_fraction = 1.0;
  World w = must(World::create(c));
  MaterialDef m;
  m.density = kRho;
  m.contact = cohesive_law(model, k);
  id = must(w.add_material(m));
  if (wall) must(w.add_plane_wall({{0, 0, 0}, {0, 0, 1}, {}, id}));
  return w;
}

// A = pi a^2 with a from the two spheres' intersection circle, written from the lens geometry:
// a^2 = r1^2 - x^2, x = (d^2 - r2^2 + r1^2) / (2 d) the distance of the circle from sphere 1.
double lens_area(double r1, double r2, double d) {
  const double x = (d * d - r2 * r2 + r1 * r1) / (2 * d);
  return M_PI * (r1 * r1 - x * x);
}

TEST(Cohesion, ForceIsMinusKTimesEachModelsAreaWhileTouching) {
  const double k = 1e5, r1 = 0.002, r2 = 0.0015;
  for (const double overlap : {1e-6, 2e-5, 1e-4, 4e-4}) {
    for (const CohesionModel model : {CohesionModel::sjkr, CohesionModel::sjkr2}) {
      const bool sjkr = model == CohesionModel::sjkr;
      {  // a pair of unequal spheres
        MaterialId id;
        World w = world_of(model, k, id, false);
        must(w.add_sphere({{0, 0, 0}, r1, {}, {}, id}));
        must(w.add_sphere({{r1 + r2 - overlap, 0, 0}, r2, {}, {}, id}));
        ASSERT_TRUE(w.advance_steps(0).ok());
        ASSERT_EQ(w.contacts().size(), 1u);
        const double area = sjkr ? lens_area(r1, r2, r1 + r2 - overlap) : 4 * M_PI * (r1 * r2 / (r1 + r2)) * overlap;
        EXPECT_NEAR(w.contacts()[0].cohesion_force / (-k * area), 1.0, 1e-9) << "pair, delta " << overlap;
      }
      {  // a sphere on a plane
        MaterialId id;
        World w = world_of(model, k, id, true);
        must(w.add_sphere({{0, 0, r1 - overlap}, r1, {}, {}, id}));
        ASSERT_TRUE(w.advance_steps(0).ok());
        ASSERT_EQ(w.contacts().size(), 1u);
        const double area = sjkr ? M_PI * (r1 * r1 - (r1 - overlap) * (r1 - overlap)) : 2 * M_PI * r1 * overlap;
        const auto contacts = w.contacts();
        const ContactView& v = contacts[0];
        EXPECT_NEAR(v.cohesion_force / (-k * area), 1.0, 1e-9) << "wall, delta " << overlap;
        // the normal force is the hooke law's kn delta (at rest) plus the cohesion
        const double m = kRho * 4.0 / 3.0 * M_PI * r1 * r1 * r1, y = 1.0 / (2 * (1 - 0.09) / 5e6);
        const double kn = 16.0 / 15.0 * std::sqrt(r1) * y * std::pow(15.0 * m * 0.01 / (16.0 * std::sqrt(r1) * y), 0.2);
        EXPECT_NEAR(v.normal_force, kn * overlap - k * area, 1e-9 * kn * overlap + 1e-9 * k * area);
      }
    }
  }
  // apart (a gap of 1 um), no force: cohesion acts only while touching
  MaterialId id;
  World w = world_of(CohesionModel::sjkr, k, id, false);
  must(w.add_sphere({{0, 0, 0}, r1, {}, {}, id}));
  must(w.add_sphere({{r1 + r2 + 1e-6, 0, 0}, r2, {}, {}, id}));
  ASSERT_TRUE(w.advance_steps(0).ok());
  EXPECT_TRUE(w.contacts().empty());
}

struct Collision {
  double restitution, duration;  // separation speed / approach speed; first touch to last force [s]
};

/// The peer's free collisions (bench/peer/laws/collisions, "shift" positions: first touch inside a
/// step): a head-on pair at relative speed v from x = -/+2.1003 mm, or a sphere from z = 2.2006 mm
/// onto the plane z = 0 at v, 3000 steps.
Collision collide(CohesionModel model, double k, bool wall, double v) {
  MaterialId id;
  World w = world_of(model, k, id, wall);
  const double r = 0.002;
  if (wall) {
    must(w.add_sphere({{0, 0, 2.2006e-3}, r, {0, 0, -v}, {}, id}));
  } else {
    must(w.add_sphere({{-2.1003e-3, 0, 0}, r, {0.5 * v, 0, 0}, {}, id}));
    must(w.add_sphere({{2.1003e-3, 0, 0}, r, {-0.5 * v, 0, 0}, {}, id}));
  }
  std::uint64_t first = 0, last = 0;
  for (std::uint64_t s = 1; s <= 3000; ++s) {
    must(w.advance_steps(1).status);
    if (!w.contacts().empty()) {
      if (first == 0) first = s;
      last = s;
    }
  }
  const ParticleView p = w.particles();
  const double e = wall ? p.vel_z[0] / v : (p.vel_x[1] - p.vel_x[0]) / v;
  return {e, static_cast<double>(last - first + 1) * kDt};
}

// LIGGGHTS 3.8 (SUMMARY.md, table 3, shift set), k = 2e4 J/m^3 (below the contact stiffness: the
// spheres part), and without cohesion: e to 1e-9 relative (both codes are velocity Verlet with the
// force from the half-step velocity; seen: 1e-12 to 8e-11, the peer's 10 printed digits),
// the contact time within a step.
TEST(Cohesion, FreeCollisionsGiveLiggghtsRestitutionAndDuration) {
  struct Case {
    const char* name;
    CohesionModel model;
    bool wall;
    double v, e, duration;
  };
  for (const Case c : {Case{"pair sjkr 0.2", CohesionModel::sjkr, false, 0.2, 0.4361710992, 8.988992998e-4},
                       Case{"pair sjkr2 0.2", CohesionModel::sjkr2, false, 0.2, 0.3422336801, 1.175142352e-3},
                       Case{"pair sjkr 0.05", CohesionModel::sjkr, false, 0.05, 0.4364803621, 8.994675037e-4},
                       Case{"pair sjkr2 0.05", CohesionModel::sjkr2, false, 0.05, 0.3422476983, 1.175151779e-3},
                       Case{"wall sjkr 0.2", CohesionModel::sjkr, true, 0.2, 0.416414319, 1.106625257e-3},
                       Case{"wall sjkr2 0.2", CohesionModel::sjkr2, true, 0.2, 0.4113131317, 1.110021646e-3},
                       Case{"wall sjkr 0.05", CohesionModel::sjkr, true, 0.05, 0.4109296378, 1.109166134e-3},
                       Case{"wall sjkr2 0.05", CohesionModel::sjkr2, true, 0.05, 0.4113132085, 1.110021682e-3},
                       Case{"pair off 0.2", CohesionModel::none, false, 0.2, 0.504366842, 7.565798484e-4},
                       Case{"wall off 0.2", CohesionModel::none, true, 0.2, 0.498251691, 8.696107286e-4}}) {
    const Collision got = collide(c.model, 2e4, c.wall, c.v);
    std::printf("[cohesion] %-16s e = %.10f (LIGGGHTS %.10f, %+.1e), contact %.3e s (LIGGGHTS %.3e)\n", c.name,
                got.restitution, c.e, got.restitution / c.e - 1, got.duration, c.duration);
    EXPECT_NEAR(got.restitution / c.e, 1.0, 1e-9) << c.name;
    EXPECT_NEAR(got.duration, c.duration, kDt) << c.name;
  }
}

// k = 1e5 J/m^3: sjkr's stiffness at small overlap, k pi R, exceeds the pair's kn = 450.39 N/m, so
// the pair sticks and settles where kn delta = k A = k pi (R delta - delta^2 / 4) (equal spheres):
// delta = 4 (R - kn / (k pi)) = 2.265442e-3 m, LIGGGHTS' resting overlap after 0.03 s.
TEST(Cohesion, StrongCohesionHoldsAPairAtTheOverlapWhereTheForcesBalance) {
  MaterialId id;
  World w = world_of(CohesionModel::sjkr, 1e5, id, false);
  const double r = 0.002;
  must(w.add_sphere({{-2.1003e-3, 0, 0}, r, {0.1, 0, 0}, {}, id}));
  must(w.add_sphere({{2.1003e-3, 0, 0}, r, {-0.1, 0, 0}, {}, id}));
  must(w.advance_steps(3000).status);
  ASSERT_EQ(w.contacts().size(), 1u);
  const double kn = 450.3911455, expected = 4 * (r - kn / (1e5 * M_PI));
  std::printf("[cohesion] held at %.9e m (balance %.9e m)\n", w.contacts()[0].overlap, expected);
  EXPECT_NEAR(w.contacts()[0].overlap / expected, 1.0, 1e-6);
}

}  // namespace
}  // namespace dem::test

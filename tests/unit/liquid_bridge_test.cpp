// The liquid bridge (kernels/laws/liquid_bridge.inl): formed at touch, held until the gap exceeds
// Lian et al.'s (1993) rupture distance S_c = (1 + theta/2) V^(1/3), with Willett et al.'s (2000)
// closed-form capillary force F = -4 pi R* gamma cos(theta) / (1 + 2.1 S+ + 10 S+^2),
// S+ = (S/2) sqrt(2 R* / V), and the optional viscous force 6 pi eta R*^2 v_n / max(S, S_min).
// Each step of two spheres (and a sphere and a plane, a hatched plate's stud top, a mesh's) pulled
// apart: the force equals the formula at that step's gap, the contact holds exactly while the gap
// is below S_c, and none forms before touch.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "../../bench/scenes.hpp"
#include "../support/scenes.hpp"

namespace dem::test {
namespace {

constexpr double kV = 1e-11, kGamma = 0.072, kTheta = 0.3, kR = 0.002;

ContactLaw bridge_law(double viscosity) {
  ContactLaw l;  // the seed's law for the touching part
  l.cohesion = CohesionModel::liquid_bridge;
  l.bridge_volume = kV;
  l.surface_tension = kGamma;
  l.contact_angle = kTheta;
  l.liquid_viscosity = viscosity;
  l.bridge_min_gap = 1e-6;
  return l;
}

double willett(double r_star, double gap) {
  const double s_plus = 0.5 * gap * std::sqrt(2 * r_star / kV);
  return -4 * M_PI * r_star * kGamma * std::cos(kTheta) / (1 + 2.1 * s_plus + 10 * s_plus * s_plus);
}

struct Trace {
  int steps_held = 0, checked = 0;
  double worst = 0;  // relative deviation from the formula
  bool ended_at_rupture = false;
};

/// Where the bridge is: between two spheres, a sphere on the plane z = 0, on the top of a hatched
/// plate's stud (its top at z = 0), on a triangle mesh's stud top (the same plate as an STL mesh).
enum class Surface { pair, plane, stud, mesh };
const char* name_of(Surface s) {
  return s == Surface::pair    ? "pair"
         : s == Surface::plane ? "plane"
         : s == Surface::stud  ? "hatched stud"
                               : "mesh stud";
}

/// Two spheres (or a sphere on a surface) starting 1 um into contact, parting at `speed`.
Trace part(Surface surface, double viscosity, double speed) {
  const bool wall = surface != Surface::pair;
  WorldConfig c;
  c.domain_min = {-0.05, -0.05, -0.05};
  c.domain_max = {0.05, 0.05, 0.05};
  c.gravity = {0, 0, 0};
  c.time_step = 2e-7;
  World w = must(World::create(c));
  MaterialDef m;
  m.contact = bridge_law(viscosity);
  const MaterialId id = must(w.add_material(m));
  const double rupture = (1 + 0.5 * kTheta) * std::cbrt(kV);
  const bench::PlateMesh mesh = bench::make_plate_mesh(0.03, 0.003, 0.002, 0.0015, 64, -0.0015);
  if (surface == Surface::plane) must(w.add_plane_wall({{0, 0, 0}, {0, 0, 1}, {}, id}));
  if (surface == Surface::stud) {  // a stud centred on the axis, its top at z = 0
    HatchedPlateDef d;
    d.center = {0, 0, -0.0015};
    d.radius = 0.03;
    d.material = id;
    must(w.add_hatched_plate(d));
  }
  if (surface == Surface::mesh) {
    MeshWallDef d;
    d.vertices = mesh.vertices.data();
    d.vertex_count = mesh.vertices.size();
    d.triangles = mesh.triangles.data();
    d.triangle_count = mesh.triangles.size() / 3;
    d.material = id;
    must(w.add_mesh_wall(d));
  }
  if (wall) {
    must(w.add_sphere({{0, 0, kR - 1e-6}, kR, {0, 0, speed}, {}, id}));
  } else {
    must(w.add_sphere({{0, 0, 0}, kR, {-0.5 * speed, 0, 0}, {}, id}));
    must(w.add_sphere({{2 * kR - 1e-6, 0, 0}, kR, {0.5 * speed, 0, 0}, {}, id}));
  }
  const double r_star = wall ? kR : 0.5 * kR;
  Trace t;
  for (int s = 0; s < 20000; ++s) {
    must(w.advance_steps(1).status);
    const ParticleView p = w.particles();
    const double gap = wall ? p.pos_z[0] - kR : std::abs(p.pos_x[1] - p.pos_x[0]) - 2 * kR;
    const auto contacts = w.contacts();
    if (gap > rupture) {
      t.ended_at_rupture = contacts.empty() && t.steps_held > 0;
      break;
    }
    if (contacts.size() != 1) break;  // ended before the rupture gap: fails below
    ++t.steps_held;
    const ContactView& v = contacts[0];
    const double vn =
        v.relative_velocity.x * v.normal.x + v.relative_velocity.y * v.normal.y + v.relative_velocity.z * v.normal.z;
    const double expected = willett(r_star, std::max(gap, 0.0)) +
                            6 * M_PI * viscosity * r_star * r_star * vn / std::max(std::max(gap, 0.0), 1e-6);
    if (gap > 0) {
      t.worst = std::max(t.worst, std::abs(v.cohesion_force / expected - 1));
      ++t.checked;
    }
  }
  return t;
}

// On every kind of surface: pairs, analytic walls, and the features of a hatched plate and of a
// mesh (their geometry pass keeps a bridged feature's contact across the gap).
TEST(LiquidBridge, ForceAgainstTheGapIsWillettsAndTheBridgeHoldsUntilLiansRupture) {
  for (const Surface surface : {Surface::pair, Surface::plane, Surface::stud, Surface::mesh})
    for (const double viscosity : {0.0, 1e-3}) {
      const Trace t = part(surface, viscosity, 1.0);
      std::printf("[bridge] %s, eta %.0e Pa s: held %d steps, %d compared, worst %.1e relative\n", name_of(surface),
                  viscosity, t.steps_held, t.checked, t.worst);
      EXPECT_TRUE(t.ended_at_rupture) << name_of(surface);
      EXPECT_GT(t.checked, 500);
      EXPECT_LT(t.worst, 1e-12);  // the gap from the positions against the law's own: rounding (4e-16 seen)
    }
}

// Two wet materials mix their bridges' liquid and volume (each parameter's mean).
TEST(LiquidBridge, MixedMaterialsBridgeWithTheMeanLiquid) {
  WorldConfig c;
  c.domain_min = {-0.05, -0.05, -0.05};
  c.domain_max = {0.05, 0.05, 0.05};
  c.gravity = {0, 0, 0};
  World w = must(World::create(c));
  MaterialDef one, two;
  one.contact = bridge_law(0.0);
  two.contact = bridge_law(0.0);
  two.contact.bridge_volume = 3 * kV;
  two.contact.surface_tension = 0.5 * kGamma;
  const MaterialId a = must(w.add_material(one)), b = must(w.add_material(two));
  must(w.add_sphere({{0, 0, 0}, kR, {}, {}, a}));
  must(w.add_sphere({{2 * kR + 1e-4, 0, 0}, kR, {}, {}, b}));  // apart: the law is read at a touch below
  must(w.add_sphere({{0, 0.02, 0}, kR, {}, {}, a}));
  must(w.add_sphere({{2 * kR - 1e-6, 0.02, 0}, kR, {}, {}, b}));  // touching by 1 um
  must(w.advance_steps(0).status);
  ASSERT_EQ(w.contacts().size(), 1u);
  // touching (gap 0): F = -4 pi R* gamma cos(theta), gamma the mean 0.75 kGamma
  EXPECT_NEAR(w.contacts()[0].cohesion_force / (-4 * M_PI * 0.5 * kR * 0.75 * kGamma * std::cos(kTheta)), 1.0, 1e-12);
}

TEST(LiquidBridge, NoBridgeFormsBeforeTouch) {
  WorldConfig c;
  c.domain_min = {-0.05, -0.05, -0.05};
  c.domain_max = {0.05, 0.05, 0.05};
  c.gravity = {0, 0, 0};
  World w = must(World::create(c));
  MaterialDef m;
  m.contact = bridge_law(0.0);
  const MaterialId id = must(w.add_material(m));
  must(w.add_sphere({{0, 0, 0}, kR, {0.05, 0, 0}, {}, id}));
  must(w.add_sphere({{2 * kR + 1e-4, 0, 0}, kR, {-0.05, 0, 0}, {}, id}));  // 0.1 mm apart, inside S_c
  bool touched = false;
  for (int s = 0; s < 100000 && !touched; ++s) {
    must(w.advance_steps(1).status);
    const ParticleView p = w.particles();
    const double gap = std::abs(p.pos_x[1] - p.pos_x[0]) - 2 * kR;
    if (gap > 0) {
      ASSERT_TRUE(w.contacts().empty()) << "a bridge at a gap of " << gap << " m before touch";
    }
    touched = gap <= 0;
  }
  EXPECT_TRUE(touched);
  EXPECT_EQ(w.contacts().size(), 1u);
}

}  // namespace
}  // namespace dem::test

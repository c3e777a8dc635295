// LIGGGHTS' linear spring-dashpot (`model hooke tangential history`) as our law: the two-body
// restitution table of shared/peers/liggghts/README.md §2b (LIGGGHTS 3.8 on the same set-up:
// tests/in.collide, dt = 1.8561093e-5 s, r = 2 mm, 1500 kg/m^3, Y_particle 3.2422402e6 Pa,
// Y_wall 1.3717464e6 Pa, nu 0.3, e 0.25, v_c 1 m/s, no gravity, 600 steps), and its stiffness
// formula against the peer's K1 = 800 N/m.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "../support/scenes.hpp"

namespace dem::test {
namespace {

constexpr double kYParticle = 3242240.2, kYWall = 1371746.4, kNu = 0.3, kDt = 1.8561093e-05;

double liggghts_collide(double v, bool wall) {
  WorldConfig wc;
  wc.gravity = {0, 0, 0};
  wc.time_step = kDt;
  wc.domain_min = {-0.1, -0.1, -0.1};
  wc.domain_max = {0.1, 0.1, 0.1};
  World w = must(World::create(wc));
  MaterialDef particle;
  particle.density = 1500;
  particle.contact = liggghts_hooke_law(kYParticle, kNu, kYParticle, kNu, 0.25, 1.0);
  const MaterialId mp = must(w.add_material(particle));
  const MaterialId mw = must(w.add_material(particle));
  EXPECT_TRUE(w.set_contact_law(mp, mw, liggghts_hooke_law(kYParticle, kNu, kYWall, kNu, 0.25, 1.0)).ok());
  must(w.add_sphere({{0, 0, 0.0045}, 0.002, {0, 0, -v}, {}, mp}));
  if (wall)
    must(w.add_plane_wall({{0, 0, 0.0025}, {0, 0, 1}, {}, mw}));
  else
    must(w.add_sphere({{0, 0, 0}, 0.002, {}, {}, mp}));
  EXPECT_TRUE(w.advance_steps(600).ok());
  const ParticleView p = w.particles();
  const double v1 = p.vel_z[static_cast<std::size_t>(w.index_of(ParticleId{0}))];
  const double v2 = wall ? 0.0 : p.vel_z[static_cast<std::size_t>(w.index_of(ParticleId{1}))];
  return std::abs(v1 - v2) / v;
}

TEST(HookeLaw, ReproducesLiggghtsTwoBodyRestitution) {
  struct Row {
    double v;
    bool wall;
    double liggghts;
  } rows[] = {{0.3, true, 0.248},  {1.0, true, 0.248},  {3.0, true, 0.248},  {6.0, true, 0.248},
              {0.3, false, 0.245}, {1.0, false, 0.225}, {3.0, false, 0.225}, {6.0, false, 0.245}};
  for (const Row& r : rows) {
    const double e = liggghts_collide(r.v, r.wall);
    std::printf("[hooke] %-5s v = %.1f m/s: e = %.4f (LIGGGHTS 3.8: %.3f)\n", r.wall ? "wall" : "pair", r.v, e,
                r.liggghts);
    EXPECT_NEAR(e, r.liggghts, 0.0015) << (r.wall ? "wall" : "pair") << " v " << r.v;  // its 3 printed decimals
  }
}

// The formula's kn for the peer's inversion (Y chosen so that K1 = 800 N/m for pairs and walls):
// a contact's duration pi / sqrt(kn/m_eff - (gamma/2m_eff)^2) with e = 1 (gamma = 0) measures kn.
TEST(HookeLaw, StiffnessFormulaGivesThePeersK1) {
  for (bool wall : {false, true}) {
    WorldConfig wc;
    wc.gravity = {0, 0, 0};
    wc.time_step = kDt / 50;
    World w = must(World::create(wc));
    MaterialDef particle;
    particle.contact = liggghts_hooke_law(kYParticle, kNu, kYParticle, kNu, 1.0, 0.0);
    const MaterialId mp = must(w.add_material(particle));
    const MaterialId mw = must(w.add_material(particle));
    ASSERT_TRUE(w.set_contact_law(mp, mw, liggghts_hooke_law(kYParticle, kNu, kYWall, kNu, 1.0, 0.0)).ok());
    must(w.add_sphere({{0, 0, 0.0045}, 0.002, {0, 0, -1.0}, {}, mp}));
    if (wall)
      must(w.add_plane_wall({{0, 0, 0.0025}, {0, 0, 1}, {}, mw}));
    else
      must(w.add_sphere({{0, 0, 0}, 0.002, {}, {}, mp}));
    int contact_steps = 0;
    for (int i = 0; i < 100000 && (contact_steps == 0 || !w.contacts().empty()); ++i) {
      ASSERT_TRUE(w.advance_steps(1).ok());
      contact_steps += !w.contacts().empty();
    }
    const double m = 1500 * 4.0 / 3.0 * M_PI * 8e-9, m_eff = wall ? m : 0.5 * m;
    const double kn = m_eff * std::pow(M_PI / (contact_steps * wc.time_step), 2);
    std::printf("[hooke] %s: kn from the contact duration = %.1f N/m (peer: 800)\n", wall ? "wall" : "pair", kn);
    EXPECT_NEAR(kn, 800.0, 800.0 * 0.005);
  }
}

// Unequal spheres (1 mm on 3 mm): kn per contact from R_eff and m_eff, the fifth root iterated
// as far as the size range needs: the contact duration gives the formula's kn.
TEST(HookeLaw, StiffnessFollowsREffAndMEffForUnequalSpheres) {
  WorldConfig wc;
  wc.gravity = {0, 0, 0};
  wc.time_step = 1e-7;
  World w = must(World::create(wc));
  MaterialDef particle;
  particle.contact = liggghts_hooke_law(kYParticle, kNu, kYParticle, kNu, 1.0, 0.0);
  const MaterialId m = must(w.add_material(particle));
  must(w.add_sphere({{0, 0, 0.0045}, 0.001, {0, 0, -1.0}, {}, m}));
  must(w.add_sphere({{0, 0, 0}, 0.003, {}, {}, m}));
  int contact_steps = 0;
  for (int i = 0; i < 1000000 && (contact_steps == 0 || !w.contacts().empty()); ++i) {
    ASSERT_TRUE(w.advance_steps(1).ok());
    contact_steps += !w.contacts().empty();
  }
  const double ma = 1500 * 4.0 / 3.0 * M_PI * 1e-9, mb = 1500 * 4.0 / 3.0 * M_PI * 27e-9;
  const double m_eff = ma * mb / (ma + mb), r_eff = 0.75e-3;
  const double y_eff = 1.0 / (2 * (1 - kNu * kNu) / kYParticle);
  const double kn_formula =
      16.0 / 15.0 * std::sqrt(r_eff) * y_eff * std::pow(15.0 * m_eff / (16.0 * std::sqrt(r_eff) * y_eff), 0.2);
  const double kn = m_eff * std::pow(M_PI / (contact_steps * wc.time_step), 2);
  std::printf("[hooke] 1 mm on 3 mm: kn %.2f N/m from the duration, %.2f N/m by the formula\n", kn, kn_formula);
  EXPECT_NEAR(kn / kn_formula, 1.0, 0.002);
}

}  // namespace
}  // namespace dem::test

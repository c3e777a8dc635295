// A model per material pair: in one world, pellets of two materials of different contact models
// (LIGGGHTS' hooke with epsd rolling and sjkr cohesion; the seed's Walton-Braun without either),
// their cross pairs a third law (Walton-Braun with cdt rolling), each pellet material its own law
// on a plane wall. Every group of bodies must move exactly as it moves in a world of its own law
// alone: the same bits of position, velocity and spin after 5,000 steps of collisions, sliding and
// rolling (the rows of each model run grouped, as one instantiation; nothing of another model's
// arithmetic may reach them). Expected values: the single-law worlds, which the engine ran before
// models per pair existed. Also: the mixing rule refuses two materials of different models
// without a pair law, naming the pair, and a law set for the pair is used.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "dem/dem.hpp"

namespace dem::test {
namespace {

template <class T>
T must(Result<T> r) {
  if (!r) throw std::runtime_error(r.status().message);
  return std::move(r).value();
}
void must(const Status& s) {
  if (!s.ok()) throw std::runtime_error(s.message);
}

constexpr double kR = 0.002, kDt = 2e-6;

ContactLaw hooke_wet() {  // group A: hooke, epsd rolling, sjkr cohesion
  ContactLaw l = liggghts_hooke_law(3e6, 0.3, 3e6, 0.3, 0.4, 0.5);
  l.rolling = RollingModel::epsd;
  l.rolling_friction = 0.1;
  l.rolling_damping = 0.3;
  l.cohesion = CohesionModel::sjkr;
  l.cohesion_energy_density = 3e4;
  return l;
}
ContactLaw walton_braun_dry() {  // group B: the seed's law, nothing else
  ContactLaw l;
  l.k_load = 900;
  l.restitution = 0.3;
  l.friction = 0.7;
  l.normal_damping_ratio = 0.05;
  return l;
}
ContactLaw between() {  // A with B: Walton-Braun with cdt rolling
  ContactLaw l = walton_braun_dry();
  l.k_load = 700;
  l.restitution = 0.5;
  l.friction = 0.4;
  l.rolling = RollingModel::cdt;
  l.rolling_friction = 0.05;
  return l;
}
ContactLaw on_wall(ContactLaw l) {
  l.friction = 0.25;
  if (l.model == ContactModel::walton_braun) l.k_load *= 1.5;
  return l;
}

// Bodies per group: a colliding pair with spins (high up) and a sphere sliding and spinning on
// the plane z = 0 (except the cross group, a pair only). x offsets keep the groups apart.
struct Body {
  Vec3 x, v, w;
};
std::vector<Body> pair_bodies(double x0) {
  return {{{x0, 0, 0.1}, {0.3, 0.05, 0}, {0, 40, 10}}, {{x0 + 2.05 * kR, 0.0012, 0.1}, {-0.3, 0, 0.02}, {20, 0, -5}}};
}
Body sliding_body(double x0) {
  const double overlap = 2e-5;
  return {{x0, 0.05, kR - overlap}, {0.08, 0, 0}, {0, -15, 3}};
}

WorldConfig config() {
  WorldConfig c;
  c.domain_min = {-0.5, -0.5, -0.1};
  c.domain_max = {0.5, 0.5, 0.5};
  c.time_step = kDt;
  c.allow_initial_overlaps = true;
  return c;
}

struct State {
  std::vector<double> v;  // x, v, w of each body in order
};
State state_of(const World& w, const std::vector<ParticleId>& ids) {
  State s;
  const ParticleView p = w.particles();
  for (const ParticleId id : ids) {
    const auto k = static_cast<std::size_t>(w.index_of(id));
    for (double q : {p.pos_x[k], p.pos_y[k], p.pos_z[k], p.vel_x[k], p.vel_y[k], p.vel_z[k], p.omega_x[k], p.omega_y[k],
                     p.omega_z[k]})
      s.v.push_back(q);
  }
  return s;
}

TEST(PerPairModels, EachPairRunsItsOwnModelExactlyAsInAWorldOfThatLawAlone) {
  const int steps = 5000;
  for (const KernelPath path : {KernelPath::reference, KernelPath::automatic}) {
    WorldConfig c = config();
    c.kernel_path = path;
    World w = must(World::create(c));
    MaterialDef a, b, steel;
    a.contact = hooke_wet();
    b.contact = walton_braun_dry();
    const MaterialId ma = must(w.add_material(a)), mb = must(w.add_material(b)), mw = must(w.add_material(steel));
    must(w.set_contact_law(ma, mb, between()));
    must(w.set_contact_law(ma, mw, on_wall(hooke_wet())));
    must(w.set_contact_law(mb, mw, on_wall(walton_braun_dry())));
    must(w.add_plane_wall({{0, 0, 0}, {0, 0, 1}, {}, mw}));
    std::vector<ParticleId> group_a, group_b, group_ab;
    for (const Body& q : pair_bodies(-0.2)) group_a.push_back(must(w.add_sphere({q.x, kR, q.v, q.w, ma})));
    for (const Body& q : pair_bodies(0.0)) group_b.push_back(must(w.add_sphere({q.x, kR, q.v, q.w, mb})));
    const std::vector<Body> cross = pair_bodies(0.2);
    group_ab.push_back(must(w.add_sphere({cross[0].x, kR, cross[0].v, cross[0].w, ma})));
    group_ab.push_back(must(w.add_sphere({cross[1].x, kR, cross[1].v, cross[1].w, mb})));
    const Body sa = sliding_body(-0.3), sb = sliding_body(0.3);
    group_a.push_back(must(w.add_sphere({sa.x, kR, sa.v, sa.w, ma})));
    group_b.push_back(must(w.add_sphere({sb.x, kR, sb.v, sb.w, mb})));
    // the rolling and cohesion parts act where their laws say, and only there: rolling on A's
    // pair and wall contacts (epsd) and on the cross pair (cdt), never on B's; cohesion on A's only
    auto of = [&](ParticleId id, const std::vector<ParticleId>& g) {
      return std::find(g.begin(), g.end(), id) != g.end();
    };
    bool rolled_a = false, rolled_cross = false, rolled_b = false, cohesive_a = false, cohesive_other = false;
    for (int k = 0; k < 100; ++k) {
      must(w.advance_steps(10).status);
      for (const ContactView& v : w.contacts()) {
        const bool rolls = std::abs(v.rolling_torque.x) + std::abs(v.rolling_torque.y) > 0;
        const bool pulls = v.cohesion_force < 0;
        const bool in_a = of(v.a, group_a), in_b = of(v.a, group_b), in_cross = of(v.a, group_ab);
        rolled_a = rolled_a || (rolls && in_a), rolled_b = rolled_b || (rolls && in_b);
        rolled_cross = rolled_cross || (rolls && in_cross);
        cohesive_a = cohesive_a || (pulls && in_a), cohesive_other = cohesive_other || (pulls && !in_a);
      }
    }
    EXPECT_TRUE(rolled_a && rolled_cross && !rolled_b) << rolled_a << rolled_cross << rolled_b;
    EXPECT_TRUE(cohesive_a && !cohesive_other) << cohesive_a << cohesive_other;
    must(w.advance_steps(steps - 1000).status);

    // the same groups alone; the wall law of a group alone: its pellet law on the wall
    auto group_alone = [&](const ContactLaw& pair, const ContactLaw& wall, double x0, bool sliding) {
      WorldConfig ca = config();
      ca.kernel_path = path;
      World one = must(World::create(ca));
      MaterialDef p, s;
      p.contact = pair;
      const MaterialId mp = must(one.add_material(p)), ms = must(one.add_material(s));
      must(one.set_contact_law(mp, ms, wall));
      must(one.add_plane_wall({{0, 0, 0}, {0, 0, 1}, {}, ms}));
      std::vector<ParticleId> ids;
      for (const Body& q : pair_bodies(x0)) ids.push_back(must(one.add_sphere({q.x, kR, q.v, q.w, mp})));
      if (sliding) {
        const Body q = sliding_body(x0 < 0 ? -0.3 : 0.3);
        ids.push_back(must(one.add_sphere({q.x, kR, q.v, q.w, mp})));
      }
      must(one.advance_steps(static_cast<std::uint64_t>(steps)).status);
      return state_of(one, ids);
    };
    const State want_a = group_alone(hooke_wet(), on_wall(hooke_wet()), -0.2, true);
    const State want_b = group_alone(walton_braun_dry(), on_wall(walton_braun_dry()), 0.0, true);
    // the cross pair alone: one material whose law is the cross law (the same density as A and B)
    const State want_ab = group_alone(between(), between(), 0.2, false);
    const State got_a = state_of(w, group_a), got_b = state_of(w, group_b), got_ab = state_of(w, group_ab);
    ASSERT_EQ(got_a.v.size(), want_a.v.size());
    for (std::size_t k = 0; k < want_a.v.size(); ++k) EXPECT_EQ(got_a.v[k], want_a.v[k]) << "hooke group, value " << k;
    for (std::size_t k = 0; k < want_b.v.size(); ++k)
      EXPECT_EQ(got_b.v[k], want_b.v[k]) << "Walton-Braun group, value " << k;
    for (std::size_t k = 0; k < want_ab.v.size(); ++k)
      EXPECT_EQ(got_ab.v[k], want_ab.v[k]) << "cross pair, value " << k;
    // and the groups did differ: the laws are not the same law
    EXPECT_NE(got_a.v[3], got_b.v[3]);
    std::printf("[per pair models] %s: hooke pair v_x %.9f, Walton-Braun pair v_x %.9f, cross %.9f m/s\n",
                w.kernel_path_name().c_str(), got_a.v[3], got_b.v[3], got_ab.v[3]);
  }
}

TEST(PerPairModels, TwoMaterialsOfDifferentModelsNeedTheirPairsLawAndThenUseIt) {
  for (int kind = 0; kind < 3; ++kind) {
    World w = must(World::create(config()));
    MaterialDef a, b;
    const char* field = "model";
    if (kind == 0) b.contact = liggghts_hooke_law(3e6, 0.3, 3e6, 0.3, 0.25, 1.0);
    if (kind == 1) a.contact.rolling = RollingModel::cdt, b.contact.rolling = RollingModel::epsd, field = "rolling";
    if (kind == 2)
      a.contact.cohesion = CohesionModel::sjkr, b.contact.cohesion = CohesionModel::sjkr2, field = "cohesion";
    const MaterialId ma = must(w.add_material(a)), mb = must(w.add_material(b));
    must(w.add_sphere({{0, 0, 0}, kR, {}, {}, ma}));
    must(w.add_sphere({{0.1, 0, 0}, kR, {}, {}, mb}));
    const StepStatus s = w.advance_steps(1);
    ASSERT_FALSE(s.ok()) << field;
    EXPECT_NE(s.status.message.find(std::string("contact_law[0,1].") + field), std::string::npos) << s.status.message;
    EXPECT_NE(s.status.message.find("set_contact_law"), std::string::npos) << s.status.message;
    must(w.set_contact_law(ma, mb, b.contact));
    EXPECT_TRUE(w.advance_steps(1).ok()) << field;
  }
  // `none` mixes with any model: the pair gets the one that has one
  World w = must(World::create(config()));
  MaterialDef a, b;
  a.contact.rolling = RollingModel::epsd;
  const MaterialId ma = must(w.add_material(a)), mb = must(w.add_material(b));
  must(w.add_sphere({{0, 0, 0}, kR, {}, {}, ma}));
  must(w.add_sphere({{0.1, 0, 0}, kR, {}, {}, mb}));
  EXPECT_TRUE(w.advance_steps(1).ok());
  // materials that never meet need no pair law: a wall material of another model with no walls
  World v = must(World::create(config()));
  MaterialDef hooke;
  hooke.contact = liggghts_hooke_law(3e6, 0.3, 3e6, 0.3, 0.25, 1.0);
  const MaterialId mp = must(v.add_material({}));
  (void)must(v.add_material(hooke));
  must(v.add_sphere({{0, 0, 0}, kR, {}, {}, mp}));
  EXPECT_TRUE(v.advance_steps(1).ok());
  // until a wall of it is added: then the pair can meet and is refused at the next advance
  must(v.add_plane_wall({{0, 0, -0.05}, {0, 0, 1}, {}, MaterialId{1}}));
  const StepStatus s = v.advance_steps(1);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.status.message.find("contact_law[0,1].model"), std::string::npos) << s.status.message;
}

// A pair whose law loses its cohesion mid-contact reports no cohesion force from then on (the
// law passes store it only for laws with cohesion; the former value is cleared).
TEST(PerPairModels, ALawThatLosesItsCohesionLeavesNoCohesionForceBehind) {
  WorldConfig c = config();
  c.gravity = {0, 0, 0};
  World w = must(World::create(c));
  MaterialDef m;
  m.contact = hooke_wet();
  const MaterialId id = must(w.add_material(m));
  (void)must(w.add_material(m));  // another wet material: the world keeps a law with cohesion
  must(w.add_sphere({{0, 0, 0}, kR, {}, {}, id}));
  must(w.add_sphere({{2 * kR - 2e-5, 0, 0}, kR, {}, {}, id}));
  must(w.advance_steps(1).status);
  ASSERT_EQ(w.contacts().size(), 1u);
  EXPECT_LT(w.contacts()[0].cohesion_force, 0.0);
  ContactLaw dry = hooke_wet();
  dry.cohesion = CohesionModel::none;
  must(w.set_contact_law(id, id, dry));
  must(w.advance_steps(1).status);
  ASSERT_EQ(w.contacts().size(), 1u);
  EXPECT_EQ(w.contacts()[0].cohesion_force, 0.0);
}

}  // namespace
}  // namespace dem::test

// The neighbour search's claims (README "neighbour search", WorldConfig::skin and
// interaction_range, ARCHITECTURE "One time step" 2.): candidates within r_a + r_b +
// interaction_range + skin, rebuilt when a particle or a wall has moved more than skin/2; skin 0
// rebuilds every step; the automatic skin is half the smallest radius; no result depends on when
// a rebuild happens. Each is checked against a second code path written here: an O(n^2)
// all-pairs list of touching pairs and wall contacts from the positions, at every step, and this
// test's own bookkeeping of each particle's displacement since the last rebuild.
#include <cmath>
#include <array>
#include <cstdio>
#include <map>
#include <random>
#include <set>

#include <gtest/gtest.h>

#include "../support/scenes.hpp"
#include "world_test_access.hpp"

namespace dem::test {
namespace {

constexpr double kRMin = 0.001;      // the smallest radius in the gas below [m] (one sphere has it exactly)
constexpr double kBoxHalf = 0.0146;  // the box of planes: |x|, |y|, |z| <= 14.6 mm

struct Planes {  // the six planes of add_box_of_planes, in its order: point . n + offset
  double n[6][3];
  double p[6][3];
};
Planes box_planes(double h) {
  Planes b{};
  int k = 0;
  for (int d = 0; d < 3; ++d)
    for (int sgn : {-1, 1}) {
      for (int c = 0; c < 3; ++c) b.n[k][c] = b.p[k][c] = 0.0;
      b.p[k][d] = sgn * h;
      b.n[k][d] = -sgn;
      ++k;
    }
  return b;
}

struct GasRun {
  std::uint64_t hash = 0;
  std::uint64_t rebuilds = 0, steps = 0;
  std::uint64_t pair_mismatches = 0, wall_mismatches = 0;  // steps whose contacts differ from all-pairs
  std::uint64_t rebuild_mismatches = 0;                    // steps where a rebuild happened iff not predicted
  std::uint64_t candidate_mismatches = 0;                  // rebuilds whose candidate lists differ from all-pairs
  std::uint64_t pair_contacts = 0, wall_contacts = 0;      // contact-steps seen (the test is not vacuous)
  std::uint64_t predicted_rebuilds = 0;
  std::string first_problem;
};

/// 343 spheres (r 1-2 mm, one exactly 1 mm) on a 4.1 mm lattice in a 29.2 mm box of planes, at up to
/// 3 m/s in each direction under gravity: dozens of pair and wall contacts begin and end per 100 steps.
/// `expected_skin` is the skin the test predicts the rebuilds from (0: every step).
GasRun gas(double skin, double range, double expected_skin, std::uint64_t steps = 400) {
  WorldConfig cfg;
  cfg.skin = skin;
  cfg.interaction_range = range;
  World w = must(World::create(cfg));
  MaterialDef mat;
  mat.density = kDensity;
  mat.contact.k_load = kLoad;
  mat.contact.restitution = 0.5;
  mat.contact.friction = 0.5;
  const MaterialId m = must(w.add_material(mat));
  add_box_of_planes(w, kBoxHalf, m);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u01(0.0, 1.0), uv(-3.0, 3.0);
  for (int i = 0; i < 7; ++i)
    for (int j = 0; j < 7; ++j)
      for (int k = 0; k < 7; ++k) {
        const double r = (i + j + k == 0) ? kRMin : kRMin * (1.0 + u01(rng));
        must(w.add_sphere(
            {{(i - 3) * 0.0041, (j - 3) * 0.0041, (k - 3) * 0.0041}, r, {uv(rng), uv(rng), uv(rng)}, {}, m}));
      }
  const Planes planes = box_planes(kBoxHalf);
  GasRun out;
  std::map<std::uint32_t, std::array<double, 3>> ref;  // positions at the last rebuild, by id
  auto positions = [](const World& world) {
    std::map<std::uint32_t, std::array<double, 4>> at;
    const ParticleView p = world.particles();
    for (std::size_t i = 0; i < p.size(); ++i) at[p.id[i]] = {p.pos_x[i], p.pos_y[i], p.pos_z[i], p.radius[i]};
    return at;
  };
  std::uint64_t rebuilds_seen = 0;
  const double extra = range + expected_skin;
  auto check = [&](World& world) {
    const auto at = positions(world);
    // 1. the live contacts are exactly the touching pairs and particle-plane overlaps
    using Set = std::set<std::pair<std::uint32_t, std::uint32_t>>;
    // all pairs and planes within `margin` of touching (0: touching)
    auto all_pairs = [&](double margin, Set& pairs, Set& walls) {
      for (auto a = at.begin(); a != at.end(); ++a) {
        for (auto b = std::next(a); b != at.end(); ++b) {
          const double dx = b->second[0] - a->second[0], dy = b->second[1] - a->second[1],
                       dz = b->second[2] - a->second[2];
          const double d2 = dx * dx + dy * dy + dz * dz, touch = a->second[3] + b->second[3];
          if (margin == 0.0 ? touch - std::sqrt(d2) > 0.0 : d2 < (touch + margin) * (touch + margin))
            pairs.insert({a->first, b->first});
        }
        for (std::uint32_t k = 0; k < 6; ++k) {
          double s = 0.0;
          for (int c = 0; c < 3; ++c) s += (a->second[c] - planes.p[k][c]) * planes.n[k][c];
          if (a->second[3] - s > -margin) walls.insert({a->first, k});
        }
      }
    };
    Set pairs_touching, engine_pairs, walls_touching, engine_walls;
    all_pairs(0.0, pairs_touching, walls_touching);
    for (const ContactView& c : world.contacts()) {
      if (c.kind == ContactKind::particle_particle)
        engine_pairs.insert({c.a.value, c.b.value});
      else
        engine_walls.insert({c.a.value, c.wall.value});
    }
    out.pair_contacts += pairs_touching.size();
    out.wall_contacts += walls_touching.size();
    auto note = [&](const std::string& what) {
      if (out.first_problem.empty()) out.first_problem = what + " at step " + std::to_string(world.step());
    };
    if (engine_pairs != pairs_touching) ++out.pair_mismatches, note("pair contacts differ from all-pairs");
    if (engine_walls != walls_touching) ++out.wall_mismatches, note("wall contacts differ from the planes");
    // 2. a rebuild happened in this step iff some particle moved more than skin/2 since the last
    //    one (skin 0: every step); the walls are at rest and nothing leaves the domain
    const std::uint64_t rebuilds = world.phase_times().rebuilds;
    const bool rebuilt = rebuilds > rebuilds_seen;
    EXPECT_LE(rebuilds, rebuilds_seen + 1);
    rebuilds_seen = rebuilds;
    if (world.step() > 0) {
      double max_d2 = 0.0;
      for (const auto& [id, x] : at) {
        const auto& r0 = ref.at(id);
        const double dx = x[0] - r0[0], dy = x[1] - r0[1], dz = x[2] - r0[2];
        max_d2 = std::max(max_d2, dx * dx + dy * dy + dz * dz);
      }
      const double half = 0.5 * expected_skin;
      const bool predicted = expected_skin == 0.0 || max_d2 > half * half;
      out.predicted_rebuilds += predicted ? 1 : 0;
      // a step within 1e-9 of the threshold may round either way in the engine's arithmetic
      const bool clear = expected_skin == 0.0 || std::abs(std::sqrt(max_d2) - half) > 1e-9 * half;
      if (clear && predicted != rebuilt)
        ++out.rebuild_mismatches, note(std::string(rebuilt ? "unpredicted rebuild" : "missed rebuild") +
                                       ", max displacement / (skin/2) = " + std::to_string(std::sqrt(max_d2) / half));
    }
    if (rebuilt || world.step() == 0) {
      for (const auto& [id, x] : at) ref[id] = {x[0], x[1], x[2]};
      // 3. the candidate lists made by this rebuild: every pair within r_a + r_b + range + skin
      //    and every particle within r + range + skin of a plane, no more, no fewer
      const World::Impl& impl = detail::WorldTestAccess::impl(world);
      Set slot_pairs, slot_walls, pairs_near, walls_near;
      all_pairs(extra, pairs_near, walls_near);
      for (std::size_t s = 0; s < impl.pair_slots.size(); ++s)
        slot_pairs.insert({static_cast<std::uint32_t>(impl.pair_slots.key[s] >> 32),
                           static_cast<std::uint32_t>(impl.pair_slots.key[s] & 0xffffffffu)});
      for (std::size_t s = 0; s < impl.wall_slots.size(); ++s)
        slot_walls.insert({static_cast<std::uint32_t>(impl.wall_slots.key[s] >> 32),
                           static_cast<std::uint32_t>((impl.wall_slots.key[s] >> 24) & 0xffu)});
      if (slot_pairs != pairs_near || slot_walls != walls_near)
        ++out.candidate_mismatches, note("candidates differ from all pairs within r_a + r_b + range + skin");
    }
  };
  // step 0: the set-up's forces (advance_steps(0) runs the first rebuild and force evaluation)
  EXPECT_TRUE(w.advance_steps(0).ok());
  check(w);
  w.add_observer({1, [&](const World& world) { check(const_cast<World&>(world)); }, {}});
  const StepStatus s = w.advance_steps(steps);
  EXPECT_TRUE(s.ok()) << s.status.message;
  EXPECT_EQ(s.lost_particles, 0u);
  out.hash = w.state_hash();
  out.rebuilds = w.phase_times().rebuilds;
  out.steps = w.step();
  return out;
}

void expect_consistent(const GasRun& g, const char* what) {
  EXPECT_EQ(g.pair_mismatches, 0u) << what << ": " << g.first_problem;
  EXPECT_EQ(g.wall_mismatches, 0u) << what << ": " << g.first_problem;
  EXPECT_EQ(g.rebuild_mismatches, 0u) << what << ": " << g.first_problem;
  EXPECT_EQ(g.candidate_mismatches, 0u) << what << ": " << g.first_problem;
  // not vacuous: on average more than 20 touching pairs and 2 wall contacts per step
  EXPECT_GT(g.pair_contacts, 20 * g.steps) << what;
  EXPECT_GT(g.wall_contacts, 2 * g.steps) << what;
  std::printf("[neighbour] %s: %llu rebuilds in %llu steps, %llu pair and %llu wall contact-steps\n", what,
              static_cast<unsigned long long>(g.rebuilds), static_cast<unsigned long long>(g.steps),
              static_cast<unsigned long long>(g.pair_contacts), static_cast<unsigned long long>(g.wall_contacts));
}

TEST(NeighbourSearch, SkinZeroRebuildsEveryStepAndMissesNoContact) {
  const GasRun g = gas(0.0, 0.0, 0.0);
  expect_consistent(g, "skin 0");
  EXPECT_EQ(g.rebuilds, g.steps + 1);  // the set-up's rebuild, then one per step
}

TEST(NeighbourSearch, AutomaticSkinIsHalfTheSmallestRadiusAndRebuildsAtHalfOfIt) {
  // skin < 0: 0.5 * r_min = 0.5 mm. The rebuild steps predicted from a 0.5 mm skin match the
  // engine's; a skin of 0.4 or 0.6 r_min would move the first rebuild by several steps (a
  // particle at up to 5.2 m/s covers 0.05 mm of threshold in ~4 steps of 2.5 us).
  const GasRun g = gas(-1.0, 0.0, 0.5 * kRMin);
  expect_consistent(g, "automatic skin");
  EXPECT_GT(g.rebuilds, 5u);           // the criterion is exercised, not just the set-up's rebuild
  EXPECT_LT(g.rebuilds, g.steps / 4);  // and the skin really skips steps
  EXPECT_EQ(g.rebuilds, g.predicted_rebuilds + 1);
  // no result depends on when a rebuild happens: the same bits as rebuilding every step
  EXPECT_EQ(g.hash, gas(0.0, 0.0, 0.0).hash);
}

TEST(NeighbourSearch, InteractionRangeWidensTheCandidatesButNotTheContactsOrTheRebuilds) {
  // range 1 mm, skin 0.3 mm: candidates within r_a + r_b + 1.3 mm; rebuilds still at skin/2 =
  // 0.15 mm of displacement; the Walton-Braun law acts only at touch, so the same bits as range 0
  const GasRun wide = gas(0.0003, 0.001, 0.0003);
  expect_consistent(wide, "interaction range 1 mm, skin 0.3 mm");
  const GasRun narrow = gas(0.0003, 0.0, 0.0003);
  expect_consistent(narrow, "interaction range 0, skin 0.3 mm");
  EXPECT_EQ(wide.rebuilds, narrow.rebuilds);
  EXPECT_EQ(wide.hash, narrow.hash);
}

TEST(NeighbourSearch, AWallMovingTowardsAParticleAtRestTriggersTheRebuildThatFindsTheContact) {
  // A particle at rest (no gravity) and a floor rising at 0.7 m/s from 1 mm below it, skin 0.1 mm,
  // dt 10 us: the particle never moves, so only the wall's travel (> skin/2 = 50 us of 7 um steps:
  // every 8th step, 56 um > 50 um > 49 um) can rebuild the lists and bring in the wall's candidate.
  // First overlap where 0.7 m/s * k * 10 us > 1 mm: k = 143 (1.001 mm); at k = 142, 0.994 mm.
  WorldConfig cfg;
  cfg.gravity = {0, 0, 0};
  cfg.time_step = 1e-5;  // 9.8 steps per unloading quarter-period of a 2 mm pellet on a wall
  cfg.skin = 1e-4;
  World w = must(World::create(cfg));
  const MaterialId m = must(w.add_material({}));
  const WallId floor = must(w.add_plane_wall({{0, 0, -kRadius - 0.001}, {0, 0, 1}, {0, 0, 0.7}, m}));
  const ParticleId p = must(w.add_sphere({{0, 0, 0}, kRadius, {}, {}, m}));
  std::vector<ContactEvent> events;
  w.add_observer({1, {}, [&](const World&, std::span<const ContactEvent> ev) {
                    events.insert(events.end(), ev.begin(), ev.end());
                  }});
  ASSERT_TRUE(w.advance_steps(142).ok());
  EXPECT_TRUE(events.empty());
  EXPECT_TRUE(w.contacts().empty());
  EXPECT_EQ(w.particles().pos_z[0], 0.0);               // at rest: no particle displacement could rebuild
  EXPECT_EQ(w.phase_times().rebuilds, 1u + 142u / 8u);  // the set-up's, then steps 8, 16, ..., 136
  ASSERT_TRUE(w.advance_steps(1).ok());
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].type, ContactEvent::Type::begin);
  EXPECT_EQ(events[0].step, 143u);
  EXPECT_EQ(events[0].contact.a, p);
  EXPECT_EQ(events[0].contact.wall, floor);
  // overlap 0.7 * 143e-5 - 1e-3 = 1.0 um, to rounding of mm-sized terms (1e-18 m)
  EXPECT_NEAR(events[0].contact.overlap, 1e-6, 1e-15);
  ASSERT_EQ(w.contacts().size(), 1u);
  // the wall keeps pushing: the particle leaves upwards at about the wall's speed or more
  ASSERT_TRUE(w.advance_steps(300).ok());
  EXPECT_GT(w.particles().vel_z[0], 0.7);
}

}  // namespace
}  // namespace dem::test

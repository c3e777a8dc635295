// The neighbour search's claims (README "neighbour search", WorldConfig::skin and
// interaction_range, ARCHITECTURE "One time step" 2.): candidates within r_a + r_b +
// interaction_range + skin, rebuilt when two particles' (or a particle's and a wall's) displacements add up to more
// than the skin; skin 0 rebuilds every step; the automatic skin is half the smallest radius; no result depends on when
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
#include "neighbour_search.hpp"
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
    // 2. a rebuild happened in this step iff the two largest displacements since the last one add
    //    up to more than the skin (skin 0: every step); the walls are at rest, nothing leaves
    const std::uint64_t rebuilds = world.phase_times().rebuilds;
    const bool rebuilt = rebuilds > rebuilds_seen;
    EXPECT_LE(rebuilds, rebuilds_seen + 1);
    rebuilds_seen = rebuilds;
    if (world.step() > 0) {
      double d1 = 0.0, d2 = 0.0;  // the largest and the second largest displacement
      for (const auto& [id, x] : at) {
        const auto& r0 = ref.at(id);
        const double dx = x[0] - r0[0], dy = x[1] - r0[1], dz = x[2] - r0[2];
        const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
        if (d > d1) {
          d2 = d1;
          d1 = d;
        } else if (d > d2) {
          d2 = d;
        }
      }
      const bool predicted = expected_skin == 0.0 || d1 + d2 > expected_skin;
      out.predicted_rebuilds += predicted ? 1 : 0;
      // a step within 1e-9 of the threshold may round either way in the engine's arithmetic
      const bool clear = expected_skin == 0.0 || std::abs(d1 + d2 - expected_skin) > 1e-9 * expected_skin;
      if (clear && predicted != rebuilt)
        ++out.rebuild_mismatches, note(std::string(rebuilt ? "unpredicted rebuild" : "missed rebuild") +
                                       ", (d1 + d2) / skin = " + std::to_string((d1 + d2) / expected_skin));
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

TEST(NeighbourSearch, AutomaticSkinIsHalfTheSmallestRadiusAndRebuildsWhenTwoDisplacementsFillIt) {
  // skin < 0: 0.5 * r_min = 0.5 mm. The rebuild steps predicted from a 0.5 mm skin (the two
  // largest displacements' sum above it) match the engine's; a skin of 0.4 or 0.6 r_min would move
  // the first rebuild by several steps (two particles at up to 5.2 m/s close 0.1 mm of threshold
  // in ~4 steps of 2.5 us).
  const GasRun g = gas(-1.0, 0.0, 0.5 * kRMin);
  expect_consistent(g, "automatic skin");
  EXPECT_GT(g.rebuilds, 5u);           // the criterion is exercised, not just the set-up's rebuild
  EXPECT_LT(g.rebuilds, g.steps / 4);  // and the skin really skips steps
  EXPECT_EQ(g.rebuilds, g.predicted_rebuilds + 1);
  // no result depends on when a rebuild happens: the same bits as rebuilding every step
  EXPECT_EQ(g.hash, gas(0.0, 0.0, 0.0).hash);
}

TEST(NeighbourSearch, InteractionRangeWidensTheCandidatesButNotTheContactsOrTheRebuilds) {
  // range 1 mm, skin 0.3 mm: candidates within r_a + r_b + 1.3 mm; rebuilds still when the two
  // largest displacements add up to 0.3 mm; the Walton-Braun law acts only at touch, so the same
  // bits as range 0
  const GasRun wide = gas(0.0003, 0.001, 0.0003);
  expect_consistent(wide, "interaction range 1 mm, skin 0.3 mm");
  const GasRun narrow = gas(0.0003, 0.0, 0.0003);
  expect_consistent(narrow, "interaction range 0, skin 0.3 mm");
  EXPECT_EQ(wide.rebuilds, narrow.rebuilds);
  EXPECT_EQ(wide.hash, narrow.hash);
}

TEST(NeighbourSearch, AWallMovingTowardsAParticleAtRestTriggersTheRebuildThatFindsTheContact) {
  // A particle at rest (no gravity) and a floor rising at 0.7 m/s from 1 mm below it, skin 0.1 mm,
  // dt 10 us: the particle never moves, so only the wall's travel (> skin = 100 um in 7 um steps:
  // every 15th step, 105 um > 100 um > 98 um) can rebuild the lists and bring in the wall's
  // candidate (within the skin of the wall at the rebuild of step 135: a gap of 55 um).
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
  EXPECT_EQ(w.particles().pos_z[0], 0.0);                // at rest: no particle displacement could rebuild
  EXPECT_EQ(w.phase_times().rebuilds, 1u + 142u / 15u);  // the set-up's, then steps 15, 30, ..., 135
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

// The rebuild's radix sort (sorted_order) against std::sort by (cell key, stable id): keys of 7, 17,
// 26 and 36 bits (one to three passes, digits of up to 12 bits), ids scattered over memory with
// gaps (index_of_id -1), more than one block of the passes; its blocks run in order and in reverse
// (a pool may run them in any order): the same permutation. index_cells' coordinates from the keys
// against the ones the key was made from.
TEST(NeighbourSearch, TheRadixOrderIsTheSortByCellThenIdForAnyBlockOrderAndKeyWidth) {
  std::mt19937_64 rng(7);
  const std::size_t n = 20000;
  for (const int bits : {7, 17, 26, 36}) {
    std::vector<std::uint64_t> key(n);
    // few distinct keys at 7 bits (many ties: the id order decides), distinct ones above
    for (auto& k : key) k = rng() & ((std::uint64_t{1} << bits) - 1);
    std::vector<std::uint32_t> id_at(n);  // memory index -> stable id (ids 0 .. 2n, every other one used)
    for (std::size_t i = 0; i < n; ++i) id_at[i] = static_cast<std::uint32_t>(2 * i + 1);
    std::shuffle(id_at.begin(), id_at.end(), rng);
    std::vector<std::int64_t> index_of_id(2 * n + 2, -1);
    for (std::size_t i = 0; i < n; ++i) index_of_id[id_at[i]] = static_cast<std::int64_t>(i);
    std::vector<std::uint32_t> want(n);
    for (std::size_t i = 0; i < n; ++i) want[i] = static_cast<std::uint32_t>(i);
    std::sort(want.begin(), want.end(), [&](std::uint32_t l, std::uint32_t r) {
      return key[l] != key[r] ? key[l] < key[r] : id_at[l] < id_at[r];
    });
    const detail::BlockRunner forward = [](std::size_t count, std::size_t block, const detail::BlockFn& f) {
      for (std::size_t b = 0; b * block < count; ++b) f(b, b * block, std::min(count, (b + 1) * block));
    };
    const detail::BlockRunner reverse = [](std::size_t count, std::size_t block, const detail::BlockFn& f) {
      const std::size_t nb = (count + block - 1) / block;
      for (std::size_t b = nb; b-- > 0;) f(b, b * block, std::min(count, (b + 1) * block));
    };
    EXPECT_EQ(detail::sorted_order(key, index_of_id, forward), want) << bits << " bits";
    EXPECT_EQ(detail::sorted_order(key, index_of_id, reverse), want) << bits << " bits, blocks in reverse";
  }
  detail::CellGrid g;
  g.dims[0] = 5, g.dims[1] = 7, g.dims[2] = 3;
  std::vector<std::uint64_t> sorted_key;
  for (std::int64_t z = 0; z < 3; ++z)
    for (std::int64_t y = 0; y < 7; y += 3)
      for (std::int64_t x = 0; x < 5; x += 2) sorted_key.insert(sorted_key.end(), 2, x + 5 * (y + 7 * z));
  detail::index_cells(g, sorted_key);
  ASSERT_EQ(g.cell_key.size(), sorted_key.size() / 2);
  std::size_t c = 0;
  for (std::int64_t z = 0; z < 3; ++z)
    for (std::int64_t y = 0; y < 7; y += 3)
      for (std::int64_t x = 0; x < 5; x += 2, ++c) {
        EXPECT_EQ(g.cell_x[c], x);
        EXPECT_EQ(g.cell_y[c], y);
        EXPECT_EQ(g.cell_z[c], z);
        EXPECT_EQ(g.cell_start[c], 2 * c);
      }
  EXPECT_EQ(g.cell_start.back(), sorted_key.size());
}

}  // namespace
}  // namespace dem::test

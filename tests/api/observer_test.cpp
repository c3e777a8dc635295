// Observers (world.hpp Observer) and the documented orders of events and views:
// - on_step runs after each step whose number (World::step(), counted from the world's start,
//   across advance calls) is a multiple of every_n_steps (0 counts as 1); on_contact_events runs
//   once after every step that has events, whatever every_n_steps, and once at the first advance
//   for the contacts found at set-up (step 0).
// - a step's events are sorted by contact kind (pairs first), then particle a, then b for pairs,
//   wall and feature for wall contacts; new contacts get their ids in key order per list (pairs,
//   analytic walls, plates and meshes).
// - contacts(): pair contacts by (a, b), then analytic-wall contacts by (a, wall), then plate and
//   mesh contacts by (a, wall, feature).
#include <algorithm>
#include <numeric>
#include <random>
#include <tuple>

#include <gtest/gtest.h>

#include "../support/scenes.hpp"

namespace dem::test {
namespace {

TEST(Observer, EveryNStepsRunsOnTheMultiplesOfNCountedFromStepZeroAcrossAdvanceCalls) {
  WorldConfig cfg;
  cfg.gravity = {0, 0, 0};
  World w = must(World::create(cfg));
  const MaterialId m = must(w.add_material({}));
  must(w.add_sphere({{0, 0, 0}, kRadius, {0.1, 0, 0}, {}, m}));
  std::vector<std::uint64_t> every3, every1, every0, every4;
  auto record = [](std::vector<std::uint64_t>& into) {
    return [&into](const World& world) { into.push_back(world.step()); };
  };
  w.add_observer({3, record(every3), {}});
  w.add_observer({1, record(every1), {}});
  w.add_observer({0, record(every0), {}});  // 0 counts as 1
  ASSERT_TRUE(w.advance_steps(10).ok());
  EXPECT_EQ(every3, (std::vector<std::uint64_t>{3, 6, 9}));
  for (int k = 0; k < 5; ++k) ASSERT_TRUE(w.advance_steps(1).ok());  // steps 11..15, one call each
  EXPECT_EQ(every3, (std::vector<std::uint64_t>{3, 6, 9, 12, 15}));
  w.add_observer({4, record(every4), {}});  // added at step 15: still the multiples of 4
  ASSERT_TRUE(w.advance_steps(10).ok());
  EXPECT_EQ(every3, (std::vector<std::uint64_t>{3, 6, 9, 12, 15, 18, 21, 24}));
  EXPECT_EQ(every4, (std::vector<std::uint64_t>{16, 20, 24}));
  std::vector<std::uint64_t> all(25);
  std::iota(all.begin(), all.end(), 1);
  EXPECT_EQ(every1, all);
  EXPECT_EQ(every0, all);
  ASSERT_TRUE(w.advance_steps(0).ok());  // no step, no call
  EXPECT_EQ(every1.size(), 25u);
}

// 60 pellets in a settling heap over a cross-hatched plate beside a plane wall, ids shuffled
// against their positions (so memory order, sorted by cell, is not id order).
struct Heap {
  World world;
  WallId plane, plate;
};
Heap heap() {
  WorldConfig cfg;
  cfg.domain_min = {-0.05, -0.05, -0.01};
  cfg.domain_max = {0.05, 0.05, 0.05};
  World w = must(World::create(cfg));
  MaterialDef mat;
  mat.contact.restitution = 0.5;
  const MaterialId m = must(w.add_material(mat));
  const WallId plane = must(w.add_plane_wall({{-0.0099, 0, 0}, {1, 0, 0}, {}, m}));
  HatchedPlateDef def;
  def.radius = 0.04;
  def.material = m;
  const WallId plate = must(w.add_hatched_plate(def));
  std::vector<int> slot(60);
  std::iota(slot.begin(), slot.end(), 0);
  std::shuffle(slot.begin(), slot.end(), std::mt19937(3));
  for (int s : slot) {  // 5 x 4 x 3 spheres 3.9 mm apart: each touches its neighbours by 0.1 mm
    const int i = s % 5, j = (s / 5) % 4, k = s / 20;
    must(w.add_sphere({{-0.008 + 0.0039 * i, -0.006 + 0.0039 * j, 0.0034 + 0.0039 * k}, kRadius, {}, {}, m}));
  }
  return {std::move(w), plane, plate};
}

TEST(Observer, EventsAndContactViewsComeInTheDocumentedOrder) {
  Heap h = heap();
  World& w = h.world;
  // the documented sort keys: group (0 pairs, 1 analytic walls, 2 plates), a, b or wall, feature
  auto group = [&](const ContactView& c) {
    return c.kind == ContactKind::particle_particle ? 0 : c.wall == h.plate ? 2 : 1;
  };
  auto key = [&](const ContactView& c) {
    return std::tuple{c.kind == ContactKind::particle_particle ? 0 : 1, c.a.value,
                      c.kind == ContactKind::particle_particle ? c.b.value : c.wall.value, c.feature};
  };
  std::uint64_t event_calls = 0, events_seen = 0, begins = 0, ends = 0, disorder = 0, wrong_step = 0;
  std::uint64_t mixed_steps = 0, steps_seen = 0, every5 = 0;
  std::uint64_t last_event_step = ~std::uint64_t{0}, last_id = 0;
  std::vector<std::uint64_t> event_steps;
  auto on_events = [&](const World& world, std::span<const ContactEvent> ev) {
    ++event_calls;
    event_steps.push_back(world.step());
    EXPECT_FALSE(ev.empty());
    EXPECT_NE(world.step(), last_event_step) << "two calls in one step";
    last_event_step = world.step();
    bool pair = false, wall = false;
    for (std::size_t k = 0; k < ev.size(); ++k) {
      ++events_seen;
      wrong_step += ev[k].step != world.step() ? 1 : 0;
      if (k > 0 && !(key(ev[k - 1].contact) < key(ev[k].contact))) ++disorder;
      pair |= ev[k].contact.kind == ContactKind::particle_particle;
      wall |= ev[k].contact.kind == ContactKind::particle_wall;
      (ev[k].type == ContactEvent::Type::begin ? begins : ends) += 1;
    }
    mixed_steps += pair && wall ? 1 : 0;
    // this step's new contacts: ids in key order within each list, pairs, analytic walls, plates
    std::vector<ContactView> fresh;
    for (const ContactEvent& e : ev)
      if (e.type == ContactEvent::Type::begin) fresh.push_back(e.contact);
    std::sort(fresh.begin(), fresh.end(), [&](const ContactView& l, const ContactView& r) {
      return std::tuple{group(l), key(l)} < std::tuple{group(r), key(r)};
    });
    for (const ContactView& c : fresh) {
      EXPECT_GT(c.contact_id, last_id) << "contact ids not in key order at step " << world.step();
      last_id = c.contact_id;
    }
  };
  bool group_seen[3] = {false, false, false};
  std::uint64_t grouped_steps = 0;
  auto on_step = [&](const World& world) {
    ++steps_seen;
    const std::vector<ContactView> cs = world.contacts();
    for (const ContactView& c : cs) group_seen[group(c)] = true;
    // the groups matter: here a plate contact of a lower particle id follows a plane contact
    bool by_key_alone = true;
    for (std::size_t k = 1; k < cs.size(); ++k) by_key_alone &= key(cs[k - 1]) < key(cs[k]);
    grouped_steps += by_key_alone ? 0 : 1;
    for (std::size_t k = 1; k < cs.size(); ++k)
      if (!(std::tuple{group(cs[k - 1]), key(cs[k - 1])} < std::tuple{group(cs[k]), key(cs[k])})) ++disorder;
  };
  w.add_observer({1, on_step, on_events});
  w.add_observer({5, [&](const World&) { ++every5; }, {}});  // a sparse observer changes nothing above
  const StepStatus s = w.advance_steps(1500);
  ASSERT_TRUE(s.ok()) << s.status.message;
  EXPECT_EQ(disorder, 0u);
  EXPECT_EQ(wrong_step, 0u);
  EXPECT_EQ(steps_seen, 1500u);
  EXPECT_EQ(every5, 300u);
  ASSERT_FALSE(event_steps.empty());
  EXPECT_EQ(event_steps.front(), 0u);  // the set-up's contacts, delivered at the first advance
  // not vacuous: many events of both kinds, several steps with pair and wall events together,
  // and every contact list used (pairs, the plane, the plate)
  EXPECT_GT(begins, 100u);
  EXPECT_GT(ends, 50u);
  EXPECT_GT(mixed_steps, 3u);
  EXPECT_TRUE(group_seen[0] && group_seen[1] && group_seen[2]);
  EXPECT_GT(grouped_steps, 0u);
  std::printf("[observer] %llu events in %llu calls, %llu steps with pair and wall events\n",
              static_cast<unsigned long long>(events_seen), static_cast<unsigned long long>(event_calls),
              static_cast<unsigned long long>(mixed_steps));
}

}  // namespace
}  // namespace dem::test

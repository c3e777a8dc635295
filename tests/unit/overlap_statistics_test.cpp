// overlap_statistics() (views.hpp OverlapStatistics, README "no tunnelling"): contacts that
// ended, by class (particle, wall, plate stud, plate floor), the counts whose maximum overlap
// exceeded r/4, r/2 and the stud height, the largest delta_max / r per class, and the contacts
// whose centre went past a stud's mid-plane or below the plate's floor. A state is built with
// eleven contacts of known depth, released without gravity, and run until every contact has
// ended: each sphere is pushed straight out by contacts that all push the same way, so every
// contact's delta_max is its set-up overlap (worked out by hand below) and the counts are exact.
#include <gtest/gtest.h>

#include "../support/scenes.hpp"

namespace dem::test {
namespace {

TEST(OverlapStatistics, EveryClassCountsItsEndedContactsByDepthExactly) {
  WorldConfig cfg;
  cfg.gravity = {0, 0, 0};
  cfg.allow_initial_overlaps = true;  // two centres start behind a feature (the tunnelled ones)
  std::vector<std::string> logged;
  cfg.log = [&](LogLevel, std::string_view text) { logged.emplace_back(text); };
  World w = must(World::create(cfg));
  const MaterialId m = must(w.add_material({}));
  // a plate with 20 mm grooves so that floor, stud tops and stud sides can be touched alone:
  // 3 mm studs at (0, 0), (+-23, 0), (0, +-23), (+-23, +-23), (+-46, 0), (0, +-46) mm, 1.5 mm high
  HatchedPlateDef plate;
  plate.radius = 0.05;
  plate.groove_width = 0.020;
  plate.material = m;
  must(w.add_hatched_plate(plate).status());
  must(w.add_plane_wall({{-0.1, 0, 0}, {1, 0, 0}, {}, m}).status());
  must(w.add_disk_wall({{0.2, 0, 0}, {0, 0, 1}, 0.05, 0.0, {}, m}).status());
  auto sphere = [&](double x, double y, double z, double r) { must(w.add_sphere({{x, y, z}, r, {}, {}, m})); };
  // delta / r per contact (r: the sphere's radius; stud height 1.5 mm):
  sphere(0.0, 0.0, 0.0039, 0.004);      // on stud (0, 0)'s top: 1.6 mm = 0.4 r (> r/4, > stud); floor 0.1 mm = 0.025 r
  sphere(0.0115, 0.0, 0.0012, 0.002);   // floor between studs: 0.8 mm = 0.4 r
  sphere(0.0, 0.0115, -0.0002, 0.002);  // centre 0.2 mm below the floor: 2.2 mm = 1.1 r, tunnelled
  sphere(0.0483, 0.0, 0.0012, 0.001);   // beside stud (2, 0)'s outer face x = 47.5 mm: 0.2 mm = 0.2 r
  sphere(0.0, 0.023, 0.0005, 0.002);    // centre inside stud (0, 1), below its mid-plane (0.75 mm):
                                        // stud (top side) 1.5 + 2 - 0.5 = 3.0 mm = 1.5 r (> stud),
                                        // tunnelled; floor 1.5 mm = 0.75 r
  sphere(-0.0987, -0.03, 0.03, 0.002);  // the plane x = -0.1 m: 0.7 mm = 0.35 r
  sphere(0.2, 0.0, 0.0009, 0.002);      // the disk: 1.1 mm = 0.55 r
  sphere(0.08, -0.00185, 0.03, 0.002);  // a pair 3.7 mm apart: 0.3 mm = 0.15 r
  sphere(0.08, 0.00185, 0.03, 0.002);
  sphere(0.08, -0.0013, 0.06, 0.002);  // a pair 2.6 mm apart: 1.4 mm = 0.7 r
  sphere(0.08, 0.0013, 0.06, 0.002);
  ASSERT_TRUE(w.advance_steps(0).ok());
  EXPECT_FALSE(logged.empty());  // the two centres behind a feature were reported (as a warning)
  ASSERT_EQ(w.contacts().size(), 11u);
  // nothing has ended yet: only the tunnelled count (which counts contacts as they are found) is set
  OverlapStatistics s = w.overlap_statistics();
  EXPECT_EQ(s.particle.contacts + s.wall.contacts + s.plate_stud.contacts + s.plate_floor.contacts, 0u);
  EXPECT_EQ(s.tunnelled_contacts, 2u);

  for (int k = 0; k < 20000 && !w.contacts().empty(); ++k) ASSERT_TRUE(w.advance_steps(1).ok());
  ASSERT_TRUE(w.contacts().empty());
  ASSERT_TRUE(w.advance_steps(100).ok());  // no contact begins again: every sphere flies apart
  EXPECT_TRUE(w.contacts().empty());
  s = w.overlap_statistics();
  // delta_max / r is the set-up overlap, from positions given to ~1e-19 m against r >= 1 mm:
  // 1e-12 is far below the 0.05 r between any two cases and above rounding
  constexpr double kTol = 1e-12;
  EXPECT_EQ(s.particle.contacts, 2u);
  EXPECT_EQ(s.particle.above_quarter_radius, 1u);
  EXPECT_EQ(s.particle.above_half_radius, 1u);
  EXPECT_EQ(s.particle.above_stud_height, 0u);
  EXPECT_NEAR(s.particle.max_overlap_over_radius, 0.7, kTol);

  EXPECT_EQ(s.wall.contacts, 2u);
  EXPECT_EQ(s.wall.above_quarter_radius, 2u);
  EXPECT_EQ(s.wall.above_half_radius, 1u);
  EXPECT_EQ(s.wall.above_stud_height, 0u);
  EXPECT_NEAR(s.wall.max_overlap_over_radius, 0.55, kTol);

  EXPECT_EQ(s.plate_stud.contacts, 3u);              // top of (0, 0), side of (2, 0), inside (0, 1)
  EXPECT_EQ(s.plate_stud.above_quarter_radius, 2u);  // 0.4 r and 1.5 r
  EXPECT_EQ(s.plate_stud.above_half_radius, 1u);     // 1.5 r
  EXPECT_EQ(s.plate_stud.above_stud_height, 2u);     // 1.6 mm and 3.0 mm > 1.5 mm
  EXPECT_NEAR(s.plate_stud.max_overlap_over_radius, 1.5, kTol);

  EXPECT_EQ(s.plate_floor.contacts, 4u);              // under the 4 mm sphere, between studs, below, in the stud
  EXPECT_EQ(s.plate_floor.above_quarter_radius, 3u);  // 0.4 r, 1.1 r, 0.75 r
  EXPECT_EQ(s.plate_floor.above_half_radius, 2u);     // 1.1 r, 0.75 r
  EXPECT_EQ(s.plate_floor.above_stud_height, 0u);     // the floor has no stud height
  EXPECT_NEAR(s.plate_floor.max_overlap_over_radius, 1.1, kTol);

  EXPECT_EQ(s.tunnelled_contacts, 2u);  // the centre below the floor and the one inside the stud
}

}  // namespace
}  // namespace dem::test

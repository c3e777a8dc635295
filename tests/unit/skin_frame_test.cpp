// The skin frame (WorldConfig::skin_frame_axis): the neighbour lists' skin criterion measured in a
// frame turning with the flow. It may only change how often the lists are rebuilt, never a result:
// a ring of pellets swirling round a cylinder on a turning cross-hatched plate gives the same state
// hash to the bit with and without it, and with it far fewer rebuilds. A wall that is not
// symmetric about the axis is refused, naming its parameter.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "../support/scenes.hpp"

namespace dem::test {
namespace {

struct Swirl {
  std::uint64_t hash;
  std::uint64_t rebuilds;
  std::size_t contacts;
};

/// 1,500 pellets in a ring round the axis of a 50 mm cylinder, turning rigidly at `omega` with a
/// small random velocity on top, over a cross-hatched plate at 600 rpm, for `steps` steps.
Swirl swirl(bool frame, int threads, double omega = 60.0, std::uint64_t steps = 1500) {
  WorldConfig cfg;
  cfg.domain_min = {-0.06, -0.06, -0.01};
  cfg.domain_max = {0.06, 0.06, 0.11};
  cfg.thread_count = threads;
  cfg.skin = 0.001;
  if (frame) cfg.skin_frame_axis = {0.0, 0.0, 1.0};
  World w = must(World::create(cfg));
  const MaterialId m = add_swirl_vessel(w);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  int n = 0;
  for (int k = 0; k < 12 && n < 1500; ++k)
    for (int ring = 0; ring < 5 && n < 1500; ++ring) {
      const double rho = 0.025 + ring * 0.0043, z = 0.0025 + k * 0.0043;
      const int around = static_cast<int>(2.0 * M_PI * rho / 0.0043);
      for (int j = 0; j < around && n < 1500; ++j, ++n) {
        const double a = 2.0 * M_PI * j / around + 0.1 * k;
        const double x = rho * std::cos(a), y = rho * std::sin(a);
        must(w.add_sphere({{x, y, z}, kRadius, {-omega * y + u(rng), omega * x + u(rng), u(rng)}, {}, m}).status());
      }
    }
  const StepStatus s = w.advance_steps(steps);
  EXPECT_TRUE(s.ok()) << s.status.message;
  return {w.state_hash(), w.phase_times().rebuilds, w.contacts().size()};
}

TEST(SkinFrame, SameBitsWithFarFewerRebuilds) {
  const Swirl plain = swirl(false, 1), turning = swirl(true, 1), turning2 = swirl(true, 2);
  EXPECT_GT(plain.contacts, 200u);  // a bed that touches, not a gas
  EXPECT_EQ(turning.hash, plain.hash) << "the skin frame changed a result";
  EXPECT_EQ(turning.contacts, plain.contacts);
  EXPECT_EQ(turning2.hash, plain.hash) << "the skin frame at 2 threads changed a result";
  // the ring turns at 60 rad/s (1.5-2.6 m/s): seen from the frame only the 0.3 m/s jitter and the
  // plate's drag remain, so at least 2x fewer rebuilds
  EXPECT_LT(2 * turning.rebuilds, plain.rebuilds) << turning.rebuilds << " vs " << plain.rebuilds;
  std::printf("[skin frame] rebuilds over 1500 steps: %llu plain, %llu in the frame\n",
              static_cast<unsigned long long>(plain.rebuilds), static_cast<unsigned long long>(turning.rebuilds));
}

TEST(SkinFrame, AFlowThatDoesNotTurnLosesNothing) {
  // no swirl: the frame picks (about) no turn and the rebuild count is not worse than without it
  const Swirl plain = swirl(false, 1, 0.0, 600), turning = swirl(true, 1, 0.0, 600);
  EXPECT_EQ(turning.hash, plain.hash);
  EXPECT_LE(turning.rebuilds, plain.rebuilds + plain.rebuilds / 10);
}

TEST(SkinFrame, WallsThatAreNotSymmetricAboutTheAxisAreRefused) {
  WorldConfig cfg;
  cfg.skin_frame_axis = {0.0, 0.0, 2.0};  // any length
  cfg.skin_frame_point = {0.01, 0.0, 0.0};
  World w = must(World::create(cfg));
  const MaterialId m = must(w.add_material({}));
  auto refused = [](const Result<WallId>& r, const std::string& parameter) {
    EXPECT_FALSE(r.ok()) << parameter;
    if (r.ok()) return;
    EXPECT_EQ(r.status().code, StatusCode::invalid_parameter);
    EXPECT_NE(r.status().message.find("'" + parameter + "'"), std::string::npos) << r.status().message;
    EXPECT_NE(r.status().message.find("skin_frame_axis"), std::string::npos) << r.status().message;
  };
  refused(w.add_plane_wall({{0, 0, 0}, {1, 0, 1}, {}, m}), "plane.normal");
  refused(w.add_plane_wall({{0, 0, 0}, {0, 0, 1}, {1.0, 0.0, 0.0}, m}), "plane.velocity");
  refused(w.add_cylinder_wall({{0, 0, 0}, {0, 0, 1}, 0.05, 0.1, 0.0, m}), "cylinder.base");  // off the axis
  refused(w.add_disk_wall({{0.01, 0, 0}, {0, 1, 0}, 0.05, 0.0, {}, m}), "disk.normal");
  HatchedPlateDef plate;
  plate.center = {0.0, 0.02, 0.0};
  plate.material = m;
  refused(w.add_hatched_plate(plate), "hatched_plate.center");
  // the same walls centred on the axis are taken
  EXPECT_TRUE(w.add_plane_wall({{0, 0, 0.3}, {0, 0, -1}, {0.0, 0.0, -0.1}, m}).ok());
  EXPECT_TRUE(w.add_cylinder_wall({{0.01, 0, 0}, {0, 0, 1}, 0.05, 0.1, 0.0, m}).ok());
  plate.center = {0.01, 0.0, 0.0};
  EXPECT_TRUE(w.add_hatched_plate(plate).ok());
  WorldConfig bad;
  bad.skin_frame_axis = {0.0, std::nan(""), 1.0};
  const Status s = World::create(bad).status();
  EXPECT_EQ(s.code, StatusCode::invalid_parameter);
  EXPECT_NE(s.message.find("config.skin_frame_axis"), std::string::npos) << s.message;
}

}  // namespace
}  // namespace dem::test

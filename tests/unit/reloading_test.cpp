// Reloading inside the residual overlap follows K2 from delta_0 up to the loading line, then K1,
// and the contact with its history survives the zero-force interval.
#include <gtest/gtest.h>

#include "../support/scenes.hpp"

namespace dem::test {
namespace {

TEST(Reloading, FollowsUnloadingLineFromResidualOverlapThenLoadingLine) {
  const double e = 0.5, k1 = kLoad, k2 = kLoad / (e * e);
  const double m = pellet_mass();
  const double dt = 0.5 * M_PI * std::sqrt(m / k2) / 40.0;
  WorldConfig cfg;
  cfg.gravity = {0, 0, 0};
  cfg.time_step = dt;
  World w = must(World::create(cfg));
  MaterialDef mat;
  mat.contact.k_load = k1;
  mat.contact.restitution = e;
  const MaterialId mid = must(w.add_material(mat));
  must(w.add_plane_wall({{0, 0, 0}, {0, 0, 1}, {}, mid}));
  const ParticleId p = must(w.add_sphere({{0, 0, kRadius + 1e-7}, kRadius, {0, 0, -0.5}, {}, mid}));

  std::vector<std::uint64_t> begun, ended;
  w.add_observer({1, nullptr, [&](const World&, std::span<const ContactEvent> ev) {
                    for (const auto& x : ev)
                      (x.type == ContactEvent::Type::begin ? begun : ended).push_back(x.contact.contact_id);
                  }});
  auto contact = [&]() { return w.contacts().at(0); };

  // 1. load and unload until the force is zero with the overlap still positive (inside delta_0)
  bool reached_zero = false;
  for (int k = 0; k < 100000 && !reached_zero; ++k) {
    must(w.advance_steps(1).status);
    const auto cs = w.contacts();
    reached_zero = !cs.empty() && cs[0].normal_force == 0.0 && cs[0].overlap < cs[0].overlap_max;
  }
  ASSERT_TRUE(reached_zero);
  const double delta_max = contact().overlap_max;
  const double delta_0 = delta_max * (1.0 - k1 / k2);
  while (contact().overlap > 0.5 * delta_0) must(w.advance_steps(1).status);  // deep in the zero-force band
  const ContactView first = contact();
  ASSERT_GT(first.overlap, 0.0);
  ASSERT_LT(first.overlap, delta_0);

  // 2. push back in faster than the exit speed (0.25 m/s), so the loading line is reached again
  must(w.set_velocity(p, {0, 0, -0.4}, {}));
  int zero_points = 0, unload_points = 0, load_points = 0;
  for (int k = 0; k < 100000; ++k) {
    must(w.advance_steps(1).status);
    ASSERT_FALSE(w.contacts().empty()) << "contact lost at reload step " << k;
    const ContactView c = contact();
    ASSERT_EQ(c.contact_id, first.contact_id);  // same contact throughout
    const double scale = k1 * delta_max;
    if (c.overlap <= delta_0) {
      EXPECT_EQ(c.normal_force, 0.0);
      ++zero_points;
    } else if (c.overlap <= delta_max) {
      EXPECT_NEAR(c.normal_force, k2 * (c.overlap - delta_0), 1e-12 * scale);
      EXPECT_DOUBLE_EQ(c.overlap_max, delta_max);
      ++unload_points;
    } else {
      EXPECT_NEAR(c.normal_force, k1 * c.overlap, 1e-12 * scale);
      ++load_points;
    }
    if (load_points >= 5) break;
  }
  EXPECT_GE(zero_points, 1);
  EXPECT_GE(unload_points, 10);
  EXPECT_GE(load_points, 5);
  EXPECT_EQ(begun.size(), 1u);
  EXPECT_TRUE(ended.empty());
}

}  // namespace
}  // namespace dem::test

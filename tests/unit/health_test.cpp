// A NaN or Inf stops the advance naming the lowest particle id, the step and the quantity.
#include <gtest/gtest.h>

#include "../support/scenes.hpp"
#include "world_test_access.hpp"

namespace dem::test {
namespace {

TEST(Health, NonFiniteStateStopsTheAdvanceNamingLowestIdStepAndQuantity) {
  WorldConfig cfg;
  cfg.gravity = {0, 0, 0};
  World w = must(World::create(cfg));
  const MaterialId mid = must(w.add_material({}));
  for (int i = 0; i < 8; ++i) must(w.add_sphere({{0.01 * i, 0, 0}, kRadius, {}, {}, mid}));
  must(w.advance_steps(5).status);
  World::Impl& impl = detail::WorldTestAccess::impl(w);
  impl.store.vel_y[static_cast<std::size_t>(w.index_of(ParticleId{6}))] = std::numeric_limits<double>::quiet_NaN();
  impl.store.omega_z[static_cast<std::size_t>(w.index_of(ParticleId{3}))] = std::numeric_limits<double>::infinity();
  const StepStatus s = w.advance_steps(10);
  EXPECT_EQ(s.status.code, StatusCode::non_finite_state);
  EXPECT_EQ(s.steps_done, 0u);
  EXPECT_NE(s.status.message.find("particle id 3"), std::string::npos) << s.status.message;
  EXPECT_NE(s.status.message.find("angular_velocity.z"), std::string::npos) << s.status.message;
  EXPECT_NE(s.status.message.find("step 6"), std::string::npos) << s.status.message;
}

}  // namespace
}  // namespace dem::test

// Result's accessors on an error: a documented precondition violation that prints the error's
// message and aborts (in every build type), never std::bad_variant_access's "wrong index".
#include <string>

#include <gtest/gtest.h>

#include <dem/dem.hpp>

namespace dem::test {
namespace {

TEST(ResultDeathTest, ValueOfAnErrorPrintsItsMessageAndAborts) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  const Result<int> error = Status::error(StatusCode::invalid_parameter, "parameter 'x' = 7 is outside [0, 1]");
  EXPECT_DEATH((void)error.value(), "dem: Result::value\\(\\) called on an error: parameter 'x' = 7 is outside");
  Result<std::string> text = Status::error(StatusCode::invalid_state, "no world yet");
  EXPECT_DEATH((void)*text, "called on an error: no world yet");
  EXPECT_DEATH((void)text->size(), "called on an error: no world yet");
  EXPECT_DEATH((void)std::move(text).value(), "called on an error: no world yet");
  // and a real call's error: a material that does not exist
  World w = std::move(World::create({})).value();
  const Result<ParticleId> p = w.add_sphere({{0, 0, 0}, 0.001, {}, {}, MaterialId{3}});
  ASSERT_FALSE(p.ok());
  EXPECT_DEATH((void)p.value(), "called on an error: parameter 'sphere.material' = 3 names no material");
}

TEST(Result, ValueOfASuccessAndTheStatusOfBoth) {
  Result<int> ok = 42;
  ASSERT_TRUE(ok.ok());
  EXPECT_EQ(ok.value(), 42);
  EXPECT_EQ(*ok, 42);
  EXPECT_TRUE(ok.status().ok());
  const Result<int> bad = Status::error(StatusCode::internal_error, "x");
  EXPECT_FALSE(bad.ok());
  EXPECT_EQ(bad.status().code, StatusCode::internal_error);
  EXPECT_EQ(bad.status().message, "x");
}

}  // namespace
}  // namespace dem::test

// Directions of change by the rule of issue 6, on constructed values.
#include <gtest/gtest.h>

#include "directions.hpp"

namespace spheronizer {
namespace {

TEST(Directions, FivePercentRuleForTheSeedsNumbers) {
  EXPECT_EQ(direction(1.325, 1.461), "up");    // v_toroidal ROT+ in the seed: +10 %
  EXPECT_EQ(direction(1.325, 1.166), "down");  // ROT-: -12 %
  EXPECT_EQ(direction(0.186, 0.189), "same");  // ST+ poloidal: +1.6 %
  EXPECT_EQ(direction(0.186, 0.195), "same");  // +4.8 %
  EXPECT_EQ(direction(0.186, 0.1954), "up");   // +5.05 %
  EXPECT_EQ(direction(-2.0, -1.0), "up");      // relative to |REF|
}

TEST(Directions, OurValuesAreAlsoSameWithinTwoStandardErrors) {
  // +10 % but the combined standard error is 0.06: 0.1 <= 2 * 0.06 -> same
  EXPECT_EQ(direction(1.0, 1.1, 0.04, 0.045), "same");
  // the same change with small errors is real
  EXPECT_EQ(direction(1.0, 1.1, 0.01, 0.01), "up");
  EXPECT_EQ(direction(1.0, 0.8, 0.01, 0.01), "down");
  EXPECT_EQ(direction(1.0, 1.1), "up");  // no errors given: the 5 % rule alone
}

}  // namespace
}  // namespace spheronizer

// The embedded REF case as a Config, for the spheronizer's tests.
#pragma once
#include <gtest/gtest.h>

#include "config.hpp"

namespace spheronizer::test {

inline Config ref() {
  Config c;
  EXPECT_TRUE(apply_toml(c, ref_toml(), "REF").ok());
  return c;
}

}  // namespace spheronizer::test

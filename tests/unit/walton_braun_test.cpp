#include <gtest/gtest.h>
#include <dem/dem.hpp>
TEST(Build, Links) { EXPECT_FALSE(dem::build_info().empty()); }

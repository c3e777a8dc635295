find_package(GTest REQUIRED CONFIG)
include(GoogleTest)
add_executable(dem_tests
  unit/walton_braun_test.cpp)
target_link_libraries(dem_tests PRIVATE dem::dem GTest::gtest_main)
gtest_discover_tests(dem_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS unit)

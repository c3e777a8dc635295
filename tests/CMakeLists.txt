find_package(GTest REQUIRED CONFIG)
include(GoogleTest)

add_executable(dem_tests
  unit/normal_impact_test.cpp
  unit/reloading_test.cpp
  unit/energy_test.cpp
  unit/tangential_test.cpp
  unit/momentum_test.cpp
  unit/health_test.cpp
  api/contact_view_test.cpp
  api/bad_input_test.cpp)
target_link_libraries(dem_tests PRIVATE dem::dem TBB::tbb GTest::gtest_main)
# white-box fault injection (health_test) sees the private headers
target_include_directories(dem_tests PRIVATE ${PROJECT_SOURCE_DIR}/core/src ${PROJECT_SOURCE_DIR}/kernels)
gtest_discover_tests(dem_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS unit)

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

# The hello example through find_package (after cmake --install) and through add_subdirectory.
add_test(NAME HostBuild.HelloThroughFindPackageAndAddSubdirectory
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cmake_routes.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(HostBuild.HelloThroughFindPackageAndAddSubdirectory PROPERTIES LABELS "api;slow" TIMEOUT 600)

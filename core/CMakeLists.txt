add_library(dem_core STATIC
  src/world.cpp
  src/world_contacts.cpp
  src/world_step.cpp
  src/contact_sums.cpp
  src/contact_access.cpp
  src/external_loads.cpp
  src/world_feature_walls.cpp
  src/world_wedge.cpp
  src/world_state.cpp
  src/hatched_plate.cpp
  src/mesh_body.cpp
  src/stl_reader.cpp
  src/neighbour_search.cpp
  src/contact_slots.cpp
  src/validate.cpp
  src/status.cpp
  src/initial_check.cpp
  src/time_step_check.cpp
  src/laws/rolling.cpp
  src/laws/cohesion.cpp
  src/laws/walton_braun.cpp
  src/laws/hooke.cpp
  src/laws/hertz.cpp
  src/build_info.cpp)
target_include_directories(dem_core
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/kernels)
target_link_libraries(dem_core PUBLIC dem_kernels PRIVATE TBB::tbb)
# the public headers are C++20 (<=> in ids.hpp, std::span): a host needs no standard setting of its own
target_compile_features(dem_core PUBLIC cxx_std_20)
target_compile_definitions(dem_core PRIVATE DEM_VERSION_STRING="${PROJECT_VERSION}"
                           DEM_COMPILER_STRING="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
                           DEM_BASELINE_MARCH_STRING="${DEM_BASELINE_MARCH}")

# The library a host links: dem::dem.
add_library(dem INTERFACE)
target_link_libraries(dem INTERFACE dem_core)
target_compile_features(dem INTERFACE cxx_std_20)
add_library(dem::dem ALIAS dem)

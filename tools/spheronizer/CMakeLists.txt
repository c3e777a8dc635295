find_package(tomlplusplus REQUIRED CONFIG)
add_library(dem_spheronizer STATIC config.cpp analysis.cpp run.cpp vtu.cpp piv.cpp sweep.cpp)
target_include_directories(dem_spheronizer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dem_spheronizer PUBLIC dem::dem PRIVATE tomlplusplus::tomlplusplus)
add_executable(spheronizer main.cpp)
target_link_libraries(spheronizer PRIVATE dem_spheronizer)
target_compile_definitions(spheronizer PRIVATE DEM_TOOLS_DIR="${PROJECT_SOURCE_DIR}/tools")
# the tool lives at build/tools/spheronizer
set_target_properties(spheronizer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tools)

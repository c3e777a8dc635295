# Contact-model calibration from single-pellet compression tests (spheronizer calibrate).
add_library(dem_calibration STATIC compression_curve.cpp compression_fit.cpp compression_sim.cpp synthetic_curve.cpp
                                   calibrate.cpp)
target_include_directories(dem_calibration PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dem_calibration PUBLIC dem::dem dem_tool_io)
target_compile_definitions(dem_calibration PRIVATE DEM_TOOLS_DIR="${PROJECT_SOURCE_DIR}/tools")
# the generator of the example's records
add_executable(make_compression_curves make_compression_curves.cpp)
target_link_libraries(make_compression_curves PRIVATE dem_calibration)
set_target_properties(make_compression_curves PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tools)

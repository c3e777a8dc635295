# Checked, atomic result files and number formatting shared by the tools.
add_library(dem_tool_io STATIC common/atomic_file.cpp)
target_include_directories(dem_tool_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(dem_tool_io PUBLIC dem::dem)
add_subdirectory(spheronizer spheronizer-build)
add_subdirectory(calibration calibration-build)
add_subdirectory(diagnose diagnose-build)

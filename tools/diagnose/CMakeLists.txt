# The diagnosis of a simulation-recording mismatch (issue 18): recordings, the model's camera,
# observables, where they differ.
find_package(tomlplusplus REQUIRED CONFIG)
add_library(dem_diagnose STATIC recording.cpp wall_camera.cpp observables.cpp locate.cpp model_recording.cpp diagnose_command.cpp candidates.cpp explain.cpp line_search.cpp diagnosis.cpp dump_recording.cpp)
target_include_directories(dem_diagnose PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dem_diagnose PUBLIC dem::dem dem_tool_io dem_spheronizer dem_ranks PRIVATE tomlplusplus::tomlplusplus)
target_compile_definitions(dem_diagnose PRIVATE DEM_TOOLS_DIR="${PROJECT_SOURCE_DIR}/tools")

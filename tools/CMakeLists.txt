# Checked, atomic result files and number formatting shared by the tools.
add_library(dem_tool_io STATIC common/atomic_file.cpp)
target_include_directories(dem_tool_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(dem_tool_io PUBLIC dem::dem)
# The ranks a tool runs among (mpirun): Debian's Open MPI where installed (tools/install_deps.sh
# installs it), else one rank alone and a clear message if launched by mpirun.
add_library(dem_ranks STATIC common/ranks.cpp)
target_include_directories(dem_ranks PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
set(MPI_CXX_SKIP_MPICXX ON)  # the C API from C++ (no deprecated C++ bindings)
find_package(MPI COMPONENTS CXX)
if(MPI_CXX_FOUND)
  target_link_libraries(dem_ranks PRIVATE MPI::MPI_CXX)
  target_compile_definitions(dem_ranks PRIVATE DEM_HAVE_MPI)
else()
  message(STATUS "dem: no MPI found: spheronizer diagnose and sweep run as one process")
endif()
add_subdirectory(spheronizer spheronizer-build)
add_subdirectory(calibration calibration-build)
add_subdirectory(diagnose diagnose-build)

cmake_minimum_required(VERSION 3.25)
project(dem VERSION 0.1.0 LANGUAGES CXX)

# ---- options ---------------------------------------------------------------------------------
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
option(DEM_BUILD_TESTS "Build the GoogleTest suite" ${PROJECT_IS_TOP_LEVEL})
option(DEM_BUILD_BENCH "Build the Google Benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(DEM_BUILD_EXAMPLES "Build the examples" ${PROJECT_IS_TOP_LEVEL})
option(DEM_BUILD_TOOLS "Build the tools" ${PROJECT_IS_TOP_LEVEL})
# The whole build stays at a baseline ISA so that one binary runs on every x86-64 machine; ISA
# flags go on the per-ISA kernel files only (see ARCHITECTURE.md).
set(DEM_BASELINE_MARCH "x86-64-v2" CACHE STRING "baseline -march for everything but per-ISA kernel files")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# -ffp-contract=off everywhere: g++ fuses a*b+c into FMA otherwise, which breaks bitwise equality
# between the scalar oracle and the SIMD paths. Never -ffast-math.
add_compile_options(-march=${DEM_BASELINE_MARCH} -ffp-contract=off -fno-fast-math -Wall -Wextra)

# Reliability (tests/fuzz/README.md). DEM_SANITIZE: everything under AddressSanitizer and
# UndefinedBehaviorSanitizer, any report fatal. DEM_BUILD_FUZZERS (Clang only): the libFuzzer
# targets of tests/fuzz; the libraries get coverage instrumentation and both sanitizers too.
option(DEM_SANITIZE "Build everything with -fsanitize=address,undefined" OFF)
option(DEM_BUILD_FUZZERS "Build the libFuzzer targets in tests/fuzz (Clang only)" OFF)
if(DEM_SANITIZE OR DEM_BUILD_FUZZERS)
  set(DEM_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  if(DEM_BUILD_FUZZERS)
    if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
      message(FATAL_ERROR "DEM_BUILD_FUZZERS needs Clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14")
    endif()
    list(APPEND DEM_SANITIZER_FLAGS -fsanitize=fuzzer-no-link)
  endif()
  add_compile_options(${DEM_SANITIZER_FLAGS})
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()

find_package(TBB REQUIRED CONFIG)
find_package(xsimd 8 REQUIRED CONFIG)
# Debian xsimd 8.1: the target's INTERFACE_LINK_LIBRARIES is the bare word "xtl" (not needed).
set_target_properties(xsimd PROPERTIES INTERFACE_LINK_LIBRARIES "")

include(GNUInstallDirs)

add_subdirectory(kernels)
add_subdirectory(core)

if(DEM_BUILD_TESTS)
  enable_testing()
endif()
if(DEM_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
if(DEM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(DEM_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(DEM_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(DEM_BUILD_TESTS OR DEM_BUILD_FUZZERS)
  enable_testing()
  add_subdirectory(tests/fuzz)  # fuzz targets, or (without DEM_BUILD_FUZZERS) the replay of their regressions
endif()

# ---- install and package export --------------------------------------------------------------
include(CMakePackageConfigHelpers)
install(TARGETS dem dem_core dem_kernels EXPORT demTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY core/include/dem DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT demTargets NAMESPACE dem:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/dem)
configure_package_config_file(cmake/dem-config.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/dem-config.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/dem)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/dem-config-version.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/dem-config.cmake ${CMAKE_CURRENT_BINARY_DIR}/dem-config-version.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/dem)

find_package(benchmark REQUIRED CONFIG)
execute_process(COMMAND git rev-parse --short HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE DEM_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT DEM_GIT_COMMIT)
  set(DEM_GIT_COMMIT unknown)
endif()
add_compile_definitions(DEM_GIT_COMMIT="${DEM_GIT_COMMIT}")
add_executable(dem_bench_step bm_step.cpp)
target_link_libraries(dem_bench_step PRIVATE dem::dem benchmark::benchmark)
# per-pass benchmarks reach into the engine's private headers
add_executable(dem_bench_passes bm_passes.cpp)
target_include_directories(dem_bench_passes PRIVATE ${PROJECT_SOURCE_DIR}/core/src ${PROJECT_SOURCE_DIR}/kernels)
target_link_libraries(dem_bench_passes PRIVATE dem::dem TBB::tbb benchmark::benchmark)
# the machine's own 1 -> 2 thread ceiling for compute, bandwidth and latency-bound work
add_executable(dem_bench_machine bm_machine.cpp)
target_link_libraries(dem_bench_machine PRIVATE benchmark::benchmark)

if(TARGET dem_spheronizer)
  # our side of the LIGGGHTS comparison (bench/peer_side_by_side.sh) and the end-to-end spheronizer benchmarks
  add_executable(dem_peer_engine peer_engine.cpp)
  target_link_libraries(dem_peer_engine PRIVATE dem_spheronizer)
  add_executable(dem_bench_spheronizer bm_spheronizer.cpp)
  target_link_libraries(dem_bench_spheronizer PRIVATE dem_spheronizer benchmark::benchmark)
  target_compile_definitions(dem_bench_spheronizer PRIVATE DEM_BENCH_CACHE="${PROJECT_BINARY_DIR}/bench-cache"
                                                           DEM_TOOLS_DIR="${PROJECT_SOURCE_DIR}/tools")
endif()

if(DEM_BUILD_TESTS)
  # Each benchmark binary runs once, briefly, so that none can rot (no timing is asserted); the script
  # fails if a benchmark reports an error or the filter matches nothing (both exit 0 otherwise).
  set(DEM_RUNS_ONCE bash ${CMAKE_CURRENT_SOURCE_DIR}/check_runs_once.sh)
  add_test(NAME Bench.StepRunsOnce COMMAND ${DEM_RUNS_ONCE} $<TARGET_FILE:dem_bench_step> --benchmark_min_time=0.01
                                           --benchmark_filter=threads:1/isa:0)
  add_test(NAME Bench.PassesRunOnce COMMAND ${DEM_RUNS_ONCE} $<TARGET_FILE:dem_bench_passes> --benchmark_min_time=0.01)
  add_test(NAME Bench.MachineRunsOnce COMMAND ${DEM_RUNS_ONCE} $<TARGET_FILE:dem_bench_machine> --benchmark_min_time=0.01
                                              --benchmark_filter=Compute|PointerChase/1/)
  set_tests_properties(Bench.StepRunsOnce Bench.PassesRunOnce Bench.MachineRunsOnce PROPERTIES LABELS "bench;slow" TIMEOUT 600)
endif()

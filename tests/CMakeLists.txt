find_package(GTest REQUIRED CONFIG)
include(GoogleTest)
# Labels: unit, api, oracle, determinism, bench, fuzz_replay; "slow" marks every test that takes
# more than about 7 s on 2 idle cores (end-to-end runs of the tools, host builds, qemu), so that
# `ctest -LE slow` is the quick pass (about a minute at -j2); "sanitize" puts a slow test back into
# the sanitized pass (tests/run_sanitized_and_fuzz.sh); "long" is outside .ci/run.

add_executable(dem_tests
  unit/normal_impact_test.cpp
  unit/reloading_test.cpp
  unit/energy_test.cpp
  unit/tangential_test.cpp
  unit/momentum_test.cpp
  unit/health_test.cpp
  unit/hatched_plate_test.cpp
  unit/mesh_test.cpp
  unit/liggghts_mesh_contact_test.cpp
  unit/state_test.cpp
  unit/hooke_law_test.cpp
  unit/speed_dependent_laws_test.cpp
  unit/air_drag_test.cpp
  unit/skin_frame_test.cpp
  unit/quarter_wedge_test.cpp
  unit/neighbour_search_test.cpp
  unit/overlap_statistics_test.cpp
  unit/stl_reader_test.cpp
  unit/contact_claims_test.cpp
  unit/stl_plate_test.cpp
  unit/rolling_resistance_test.cpp
  unit/per_pair_models_test.cpp
  unit/cohesion_test.cpp
  unit/law_fixtures_test.cpp
  unit/liquid_bridge_test.cpp
  api/contact_view_test.cpp
  api/bad_input_test.cpp
  api/initial_state_test.cpp
  api/result_test.cpp
  api/observer_test.cpp
  api/silence_test.cpp
  api/external_load_test.cpp
  api/particle_edit_test.cpp
  api/host_access_test.cpp)
target_link_libraries(dem_tests PRIVATE dem::dem TBB::tbb GTest::gtest_main)
# white-box fault injection (health_test) sees the private headers
target_include_directories(dem_tests PRIVATE ${PROJECT_SOURCE_DIR}/core/src ${PROJECT_SOURCE_DIR}/kernels)
target_compile_definitions(dem_tests PRIVATE DEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")  # stl_plate_test runs tools/make_plate_stl.py
gtest_discover_tests(dem_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS unit)

# The fast paths against the scalar oracle, and thread-count determinism.
add_executable(dem_oracle_tests oracle/oracle_test.cpp determinism/thread_count_test.cpp oracle/kernel_path_test.cpp)
target_link_libraries(dem_oracle_tests PRIVATE dem::dem TBB::tbb GTest::gtest_main)
target_include_directories(dem_oracle_tests PRIVATE ${PROJECT_SOURCE_DIR}/core/src ${PROJECT_SOURCE_DIR}/kernels)
gtest_discover_tests(dem_oracle_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "oracle;determinism")

# The AVX2 and SSE2 paths on an AVX2-only CPU (qemu-user as Haswell): no AVX-512 code may leak in,
# and DEM_ISA / kernel_path avx512 is clamped to avx2. Always registered: without qemu-x86_64 it
# reports "Skipped" (exit 77) with the reason in its output.
add_test(NAME Oracle.NoAvx512LeakUnderQemuHaswell
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/oracle/run_under_qemu_haswell.sh $<TARGET_FILE:dem_oracle_tests>)
set_tests_properties(Oracle.NoAvx512LeakUnderQemuHaswell PROPERTIES LABELS "oracle;slow" TIMEOUT 900 SKIP_RETURN_CODE 77
                     FAIL_REGULAR_EXPRESSION "Illegal instruction;FAILED")

# A host built with -ffast-math gets the same bits.
add_executable(dem_fp_fast_host host/fp_mode_host.cpp)
target_compile_options(dem_fp_fast_host PRIVATE -ffast-math)
target_link_options(dem_fp_fast_host PRIVATE -ffast-math)
target_link_libraries(dem_fp_fast_host PRIVATE dem::dem)
add_executable(dem_fp_plain_host host/fp_mode_host.cpp)
target_link_libraries(dem_fp_plain_host PRIVATE dem::dem)
add_test(NAME HostBuild.FastMathHostGetsTheSameBits
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/host/compare_fp_hosts.sh $<TARGET_FILE:dem_fp_fast_host>
                 $<TARGET_FILE:dem_fp_plain_host>)
set_tests_properties(HostBuild.FastMathHostGetsTheSameBits PROPERTIES LABELS api)

# The hello example through find_package (after cmake --install; reuses the built library) and
# through add_subdirectory (the host's build compiles the engine: slow). Each compares its result
# line with the main build's hello_dem; not in the sanitized build (no examples, and a host would
# need the sanitizer runtime).
if(DEM_BUILD_EXAMPLES AND NOT DEM_SANITIZE)
  add_test(NAME HostBuild.HelloThroughFindPackage
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cmake_routes.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} find_package)
  set_tests_properties(HostBuild.HelloThroughFindPackage PROPERTIES LABELS api TIMEOUT 300)
  add_test(NAME HostBuild.HelloThroughAddSubdirectory
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cmake_routes.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} add_subdirectory)
  set_tests_properties(HostBuild.HelloThroughAddSubdirectory PROPERTIES LABELS "api;slow" TIMEOUT 600)
  # examples/host (external loads, removal, the plate's power, an observer's stop) on the installed package
  add_test(NAME HostBuild.HostExampleThroughFindPackage
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cmake_routes.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} find_package host)
  set_tests_properties(HostBuild.HostExampleThroughFindPackage PROPERTIES LABELS "api;slow" TIMEOUT 600)
endif()

# The plate STL writer gives the peer deck's plate: 2757 studs, 27,698 triangles, counted in the
# files it wrote (binary and ASCII), read back by the test's own parser.
add_test(NAME Tools.PlateStlMatchesThePeerDeck
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_plate_stl.py ${PROJECT_SOURCE_DIR}/tools/make_plate_stl.py ${CMAKE_CURRENT_BINARY_DIR}/plate-stl)
set_tests_properties(Tools.PlateStlMatchesThePeerDeck PROPERTIES LABELS unit)

# The spheronizer tool's configuration, statistics and filling.
add_executable(dem_spheronizer_tests spheronizer/config_test.cpp spheronizer/reliability_test.cpp spheronizer/statistics_test.cpp spheronizer/piv_test.cpp spheronizer/dump_test.cpp
               spheronizer/directions_test.cpp spheronizer/pair_laws_test.cpp spheronizer/size_distribution_test.cpp
               spheronizer/fill_state_test.cpp)
target_link_libraries(dem_spheronizer_tests PRIVATE dem_spheronizer GTest::gtest_main)
target_compile_definitions(dem_spheronizer_tests PRIVATE DEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")  # the case files
gtest_discover_tests(dem_spheronizer_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS unit)
add_executable(dem_calibration_tests calibration/calibration_test.cpp)
target_link_libraries(dem_calibration_tests PRIVATE dem_calibration GTest::gtest_main)
gtest_discover_tests(dem_calibration_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS unit)
add_test(NAME Calibration.ExampleDataSetToTablesTomlAndFigures
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/calibration/check_calibrate.sh $<TARGET_FILE:make_compression_curves> $<TARGET_FILE:spheronizer> ${CMAKE_CURRENT_BINARY_DIR}/calibrate-run)
set_tests_properties(Calibration.ExampleDataSetToTablesTomlAndFigures PROPERTIES LABELS "slow" TIMEOUT 600)
# examples/calibration/README.md's recovery figures and Table 1 on its own 12 records
add_test(NAME Calibration.ExampleDataSetAtTheReadmeFigures
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/calibration/check_example_set.py $<TARGET_FILE:spheronizer> ${PROJECT_SOURCE_DIR}/examples/calibration ${CMAKE_CURRENT_BINARY_DIR}/calibrate-example)
set_tests_properties(Calibration.ExampleDataSetAtTheReadmeFigures PROPERTIES LABELS unit TIMEOUT 120)
add_test(NAME Calibration.MatchRestitutionByDampingFromTheCommandLine
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/calibration/check_match_damping.sh $<TARGET_FILE:make_compression_curves> $<TARGET_FILE:spheronizer> ${CMAKE_CURRENT_BINARY_DIR}/calibrate-damping)
set_tests_properties(Calibration.MatchRestitutionByDampingFromTheCommandLine PROPERTIES LABELS unit)

# A short spun-up run at 1500 rpm (1,989 pellets, 0.25 s): no particle lost or tunnelled, outputs
# (summary, fields, VTU series, figures) complete and consistent; ParaView (pvpython) reads the VTU
# series with the right particle count (its own test on the same folder, skipped without pvpython).
add_test(NAME Spheronizer.ShortRunAt1500RpmLosesNoParticle
         COMMAND bash -c "$<TARGET_FILE:spheronizer> run --set LOAD=100 --set ROT=1500 --set time.settle_s=0.1 --set time.spinup_min_s=0.1 --set time.spinup_max_s=0.1 --set average_s=0.05 --out ${CMAKE_CURRENT_BINARY_DIR}/short-run && python3 ${CMAKE_CURRENT_SOURCE_DIR}/spheronizer/check_short_run.py ${CMAKE_CURRENT_BINARY_DIR}/short-run")
set_tests_properties(Spheronizer.ShortRunAt1500RpmLosesNoParticle PROPERTIES LABELS "slow" TIMEOUT 600 FIXTURES_SETUP short_run)
find_program(PVPYTHON pvpython)
add_test(NAME Spheronizer.ShortRunVtuSeriesReadsInParaView
         COMMAND bash -c "[ -x '${PVPYTHON}' ] || { echo 'pvpython not found (${PVPYTHON}): the ParaView check is skipped; Debian: apt-get install paraview'; exit 77; }; '${PVPYTHON}' ${CMAKE_CURRENT_SOURCE_DIR}/spheronizer/check_vtu_pvpython.py ${CMAKE_CURRENT_BINARY_DIR}/short-run")
set_tests_properties(Spheronizer.ShortRunVtuSeriesReadsInParaView PROPERTIES LABELS "slow" TIMEOUT 300 SKIP_RETURN_CODE 77 FIXTURES_REQUIRED short_run)
# The quarter wedge end to end: a quarter of the pellets, the whole plate's drive against four times
# the wedge's dissipation, every pellet in the wedge or within its fold margin.
add_test(NAME Spheronizer.QuarterWedgeShortRunBalancesTheWholePlatesDrive
         COMMAND bash -c "$<TARGET_FILE:spheronizer> run --set geometry.quarter_wedge=1 --set LOAD=100 --set ROT=1500 --set time.settle_s=0.1 --set time.spinup_min_s=0.1 --set time.spinup_max_s=0.1 --set average_s=0.05 --set analysis.vtu_interval_s=0.01 --no-figures --out ${CMAKE_CURRENT_BINARY_DIR}/wedge-run && python3 ${CMAKE_CURRENT_SOURCE_DIR}/spheronizer/check_wedge_run.py ${CMAKE_CURRENT_BINARY_DIR}/wedge-run 100")
set_tests_properties(Spheronizer.QuarterWedgeShortRunBalancesTheWholePlatesDrive PROPERTIES LABELS "slow" TIMEOUT 600)
# The plate used is the one asked for: flat, an STL file shifted by plate_stl_dz, the hatched STL
# (pellets settled on a plate at rest, their heights against the plate's surface).
add_test(NAME Spheronizer.FlatAndStlPlatesAreTheOnesAsked
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/spheronizer/check_plates.py $<TARGET_FILE:spheronizer> ${PROJECT_SOURCE_DIR}/tools/make_plate_stl.py ${CMAKE_CURRENT_BINARY_DIR}/plates-run)
set_tests_properties(Spheronizer.FlatAndStlPlatesAreTheOnesAsked PROPERTIES LABELS unit TIMEOUT 120)
# One tiny run's output folder against README: plate_profile.csv and wall_profile.csv by eq. 6-7
# by hand, config.toml read back, run_info.json, the steady-state and time-step fields.
add_test(NAME Spheronizer.TinyRunOutputsHoldWhatTheReadmeSays
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/spheronizer/check_outputs.py $<TARGET_FILE:spheronizer> ${CMAKE_CURRENT_BINARY_DIR}/outputs-run)
set_tests_properties(Spheronizer.TinyRunOutputsHoldWhatTheReadmeSays PROPERTIES LABELS unit TIMEOUT 120)
# The sweep runs cheapest first: the costs printed against N/dt by hand, the order they run in.
add_test(NAME Spheronizer.SweepRunsTheCheapestCaseFirst
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/spheronizer/check_sweep_order.py $<TARGET_FILE:spheronizer> ${CMAKE_CURRENT_BINARY_DIR}/sweep-order)
set_tests_properties(Spheronizer.SweepRunsTheCheapestCaseFirst PROPERTIES LABELS unit TIMEOUT 60)
# every example case is a valid configuration
file(GLOB DEM_SPHERONIZER_CASES ${PROJECT_SOURCE_DIR}/examples/spheronizer/cases/*.toml)
foreach(case ${DEM_SPHERONIZER_CASES})
  get_filename_component(name ${case} NAME_WE)
  # ... and the one used: every key resolves to the case's value, every other to REF's
  add_test(NAME Spheronizer.Case.${name}
           COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/spheronizer/check_case_config.py $<TARGET_FILE:spheronizer> ${case})
  set_tests_properties(Spheronizer.Case.${name} PROPERTIES LABELS unit)
endforeach()
add_test(NAME Spheronizer.RestartContinuesWithTheSameResults
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/spheronizer/check_restart.sh $<TARGET_FILE:spheronizer> ${CMAKE_CURRENT_BINARY_DIR}/restart-run)
set_tests_properties(Spheronizer.RestartContinuesWithTheSameResults PROPERTIES LABELS "slow" TIMEOUT 600)
add_test(NAME Spheronizer.PivCameraBothModesAndMeasuredOverlay
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/spheronizer/check_piv.sh $<TARGET_FILE:spheronizer> ${CMAKE_CURRENT_BINARY_DIR}/piv-run)
set_tests_properties(Spheronizer.PivCameraBothModesAndMeasuredOverlay PROPERTIES LABELS "slow" TIMEOUT 600)
add_test(NAME Spheronizer.SweepResumesWithTheSameTables
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/spheronizer/check_sweep_resume.sh $<TARGET_FILE:spheronizer> ${CMAKE_CURRENT_BINARY_DIR}/sweep-run)
set_tests_properties(Spheronizer.SweepResumesWithTheSameTables PROPERTIES LABELS "slow" TIMEOUT 600)
# The restart does not grow with the averaging window (issue 13): 0.02 s and 0.04 s of averaging
# leave the statistics in restart.bin of the same size, with more collisions counted in the longer one.
add_test(NAME Spheronizer.RestartSizeDoesNotGrowWithTheWindow
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/spheronizer/check_restart_size.sh $<TARGET_FILE:spheronizer> ${CMAKE_CURRENT_BINARY_DIR}/restart-size)
set_tests_properties(Spheronizer.RestartSizeDoesNotGrowWithTheWindow PROPERTIES LABELS "slow" TIMEOUT 600)
# The figures of an output folder where some collision classes have no collisions: empty panels, no traceback.
add_test(NAME Spheronizer.PlotDrawsClassesWithoutCollisions
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/spheronizer/check_plot_empty_class.py ${PROJECT_SOURCE_DIR}/tools/plot_spheronizer.py ${CMAKE_CURRENT_BINARY_DIR}/plot-empty-class)
set_tests_properties(Spheronizer.PlotDrawsClassesWithoutCollisions PROPERTIES LABELS unit TIMEOUT 120)

if(TARGET dem_peer_engine)
  add_test(NAME Bench.PeerEngineFromADumpThroughSpinWindowAndFlow
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/host/check_peer_engine.sh $<TARGET_FILE:dem_peer_engine>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/peer-engine)
  set_tests_properties(Bench.PeerEngineFromADumpThroughSpinWindowAndFlow PROPERTIES LABELS bench TIMEOUT 300)
  add_test(NAME Bench.SpheronizerBenchmarksAreRegistered
           COMMAND bash -c "$<TARGET_FILE:dem_bench_spheronizer> --benchmark_list_tests | grep -c BM_Spheronizer | grep -qx 64")
  set_tests_properties(Bench.SpheronizerBenchmarksAreRegistered PROPERTIES LABELS bench)
endif()
# Issue 13: the tool's defects as a user met them (hang, lost results, restarts, config folder).
add_test(NAME Spheronizer.ReliabilityNoHangNoLostResultsCheckedRestarts
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/spheronizer/check_reliability.sh $<TARGET_FILE:spheronizer> ${CMAKE_CURRENT_BINARY_DIR}/reliability-run)
# slow, and also in the sanitized pass (label sanitize): its error paths are what ASan should see
set_tests_properties(Spheronizer.ReliabilityNoHangNoLostResultsCheckedRestarts PROPERTIES LABELS "slow;sanitize" TIMEOUT 600)
# Issue 13: a run killed with SIGKILL mid-averaging resumes from its restart with the same bits.
add_test(NAME Spheronizer.KilledRunResumesWithTheSameBits
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/spheronizer/check_kill_resume.sh $<TARGET_FILE:spheronizer> ${CMAKE_CURRENT_BINARY_DIR}/kill-resume-run)
set_tests_properties(Spheronizer.KilledRunResumesWithTheSameBits PROPERTIES LABELS "slow;kill_resume" TIMEOUT 600)
# Issue 13: long-run health, 10 s at 1500 rpm and 1200 g (about an hour on 2 cores): outside
# .ci/run, built with -DDEM_LONG_TESTS=ON and run with `ctest -L long`.
option(DEM_LONG_TESTS "Register the hour-long health test (ctest -L long)" OFF)
if(DEM_LONG_TESTS)
  add_executable(dem_long_run_health long/long_run_health.cpp)
  target_link_libraries(dem_long_run_health PRIVATE dem_spheronizer)
  add_test(NAME Long.TenSecondsAt1500RpmAnd1200gKeepEveryPellet
           COMMAND dem_long_run_health ${CMAKE_CURRENT_BINARY_DIR}/long_run_health.csv)
  set_tests_properties(Long.TenSecondsAt1500RpmAnd1200gKeepEveryPellet PROPERTIES LABELS "slow;long" TIMEOUT 10800)
endif()

# The law fixtures are what tools/law_fixture_oracle.py writes (no expected value edited by hand)
add_test(NAME LawFixtures.AreTheOraclesOutput
         COMMAND sh -c "d=$(mktemp -d) && /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/law_fixture_oracle.py $d/laws > /dev/null && diff -r $d/laws ${PROJECT_SOURCE_DIR}/tests/fixtures/laws; r=$?; rm -rf $d; exit $r")
set_tests_properties(LawFixtures.AreTheOraclesOutput PROPERTIES LABELS unit)

# The diagnosis of a simulation-recording mismatch: recordings, the model's camera, observables.
add_executable(dem_diagnose_tests diagnose/recording_test.cpp diagnose/camera_observables_test.cpp diagnose/candidates_test.cpp diagnose/explain_test.cpp diagnose/line_search_test.cpp diagnose/dump_recording_test.cpp)
target_link_libraries(dem_diagnose_tests PRIVATE dem_diagnose GTest::gtest_main)
gtest_discover_tests(dem_diagnose_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS unit)
add_test(NAME Diagnose.ConcealedPlateFrictionLocatedNamedAndFitted
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/diagnose/check_diagnose.py $<TARGET_FILE:spheronizer> ${CMAKE_CURRENT_BINARY_DIR}/diagnose-e2e)
set_tests_properties(Diagnose.ConcealedPlateFrictionLocatedNamedAndFitted PROPERTIES LABELS "unit;slow" TIMEOUT 900)
# mpirun -np 2: the diagnosis's and the sweep's simulations over two ranks, the result of one process
add_test(NAME Diagnose.TwoRanksGiveTheResultOfOneProcess
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/diagnose/check_ranks.py $<TARGET_FILE:spheronizer> ${CMAKE_CURRENT_BINARY_DIR}/diagnose-ranks)
set_tests_properties(Diagnose.TwoRanksGiveTheResultOfOneProcess PROPERTIES LABELS "unit;slow" TIMEOUT 600)

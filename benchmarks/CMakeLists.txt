find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_library(ompl_ext_run_settings STATIC RunSettings.cpp)
target_include_directories(ompl_ext_run_settings PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ompl_ext_run_settings PUBLIC CLI11::CLI11 nlohmann_json::nlohmann_json PRIVATE ompl_ext_warnings)

add_library(ompl_ext_benchmark_problems STATIC Problems.cpp)
target_include_directories(ompl_ext_benchmark_problems PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ompl_ext_benchmark_problems PUBLIC ompl_ext_reference PRIVATE ompl_ext_warnings)

add_executable(ompl_ext_paper PaperReproduction.cpp)
target_link_libraries(ompl_ext_paper PRIVATE ompl_ext_run_settings ompl_ext_benchmark_problems CLI11::CLI11 ompl_ext_warnings)

add_executable(ompl_ext_compare OptimizerComparison.cpp)
target_link_libraries(ompl_ext_compare PRIVATE ompl_ext_run_settings ompl_ext_benchmark_problems CLI11::CLI11 ompl_ext_warnings)

add_executable(ompl_ext_make_environments MakeEnvironments.cpp)
target_link_libraries(ompl_ext_make_environments PRIVATE ompl_ext::ompl_ext CLI11::CLI11 ompl_ext_warnings)

add_executable(ompl_ext_compare_obstacles ObstacleComparison.cpp)
target_link_libraries(ompl_ext_compare_obstacles PRIVATE ompl_ext_run_settings ompl_ext_reference CLI11::CLI11 ompl_ext_warnings)

add_executable(ompl_ext_optimal_class OptimalClassConvergence.cpp)
target_link_libraries(ompl_ext_optimal_class PRIVATE ompl_ext_run_settings ompl_ext_reference CLI11::CLI11 ompl_ext_warnings)

add_library(ompl_ext_benchmark_log STATIC BenchmarkLog.cpp)
target_include_directories(ompl_ext_benchmark_log PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ompl_ext_benchmark_log PUBLIC ompl::ompl PRIVATE ompl_ext_warnings)

add_executable(ompl_ext_benchmark BenchmarkHarness.cpp)
target_link_libraries(ompl_ext_benchmark PRIVATE ompl_ext_benchmark_log ompl_ext::ompl_ext ompl_ext::arm CLI11::CLI11
                                                 ompl_ext_warnings)

if(OMPL_EXT_BUILD_TESTS)
  add_test(NAME BenchmarkHarness.ArgumentsShardsAndSeeds
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_harness.py $<TARGET_FILE:ompl_ext_benchmark>
                   ${PROJECT_SOURCE_DIR}/environments/boxes_r2.yaml)
endif()
if(OMPL_EXT_BUILD_TESTS)
  # Sharding on a real single-node Slurm (skipped, with the reason, where Slurm cannot start).
  add_test(NAME BenchmarkHarness.ShardsOnSlurm
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/slurm/test_slurm.py $<TARGET_FILE:ompl_ext_benchmark>
                   ${PROJECT_SOURCE_DIR}/environments/boxes_r2.yaml)
  set_tests_properties(BenchmarkHarness.ShardsOnSlurm PROPERTIES SKIP_RETURN_CODE 77 RUN_SERIAL TRUE TIMEOUT 600)
endif()
if(OMPL_EXT_BUILD_TESTS)
  add_test(NAME ObstacleComparison.GivenInitialPath
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_compare_obstacles.py
                   $<TARGET_FILE:ompl_ext_compare_obstacles> ${PROJECT_SOURCE_DIR}/environments/paper_r2.yaml
                   ${PROJECT_SOURCE_DIR}/environments/paper_r2.path ${PROJECT_SOURCE_DIR}/environments/boxes_r2.yaml)
endif()
if(OMPL_EXT_BUILD_TESTS)
  add_test(NAME Report.SectionsOnFixtures
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/report/test_report_sections.py ${PROJECT_SOURCE_DIR})
  # The planar benchmark database in Planner Arena itself (scripts/plannerarena.sh), rendered by headless Chromium;
  # skipped where Chromium or R is not installed (the README's test command installs them).
  add_test(NAME Report.OpensInPlannerArena
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/report/test_plannerarena.py ${PROJECT_SOURCE_DIR}
                   ${PROJECT_SOURCE_DIR}/results/benchmark.db ${CMAKE_CURRENT_BINARY_DIR}/plannerarena_progress.png)
  set_tests_properties(Report.OpensInPlannerArena PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
endif()

add_executable(ompl_ext_terrain TerrainExperiment.cpp)
target_link_libraries(ompl_ext_terrain PRIVATE ompl_ext_run_settings ompl_ext::ompl_ext CLI11::CLI11 ompl_ext_warnings)

find_package(benchmark REQUIRED)
add_executable(ompl_ext_terrain_distance TerrainDistanceBenchmark.cpp)
target_link_libraries(ompl_ext_terrain_distance PRIVATE ompl_ext::ompl_ext benchmark::benchmark ompl_ext_warnings)

add_executable(ompl_ext_formation FormationExperiment.cpp)
target_link_libraries(ompl_ext_formation PRIVATE ompl_ext_run_settings ompl_ext_reference CLI11::CLI11 ompl_ext_warnings)
if(OMPL_EXT_BUILD_TESTS)
  # The harness's merge of one-planner logs, on logs ompl::tools::Benchmark writes.
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(ompl_ext_benchmark_log_tests ${PROJECT_SOURCE_DIR}/tests/main.cpp
                                              ${PROJECT_SOURCE_DIR}/tests/benchmarks/BenchmarkLogTest.cpp)
  target_include_directories(ompl_ext_benchmark_log_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(ompl_ext_benchmark_log_tests PRIVATE ompl_ext_benchmark_log GTest::gtest ompl_ext_warnings)
  gtest_discover_tests(ompl_ext_benchmark_log_tests DISCOVERY_TIMEOUT 60)
  # The user-space problems of ompl_ext_compare, and pursuit's guarantees on them.
  add_executable(ompl_ext_benchmark_problem_tests ${PROJECT_SOURCE_DIR}/tests/main.cpp
                                                  ${PROJECT_SOURCE_DIR}/tests/benchmarks/UserSpaceProblemsTest.cpp
                                                  ${PROJECT_SOURCE_DIR}/tests/benchmarks/RopeShortcutTest.cpp
                                                  RopeShortcut.cpp)
  target_link_libraries(ompl_ext_benchmark_problem_tests PRIVATE ompl_ext_benchmark_problems GTest::gtest
                                                                 ompl_ext_warnings)
  gtest_discover_tests(ompl_ext_benchmark_problem_tests DISCOVERY_TIMEOUT 60)
endif()

# The optimisers on the user's own checker, on problems set up as OMPL's tests and demos set them up.
add_executable(ompl_ext_deadlines DeadlineBenchmark.cpp)
target_link_libraries(ompl_ext_deadlines PRIVATE ompl_ext_run_settings ompl_ext CLI11::CLI11 ompl_ext_warnings)
add_executable(ompl_ext_throughput ThroughputBenchmark.cpp)
target_link_libraries(ompl_ext_throughput PRIVATE ompl_ext_run_settings ompl_ext CLI11::CLI11 ompl_ext_warnings)
add_executable(ompl_ext_user_checker UserCheckerComparison.cpp RopeShortcut.cpp)
target_include_directories(ompl_ext_user_checker SYSTEM PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/third_party/ompl)
target_link_libraries(ompl_ext_user_checker PRIVATE ompl_ext_run_settings ompl_ext_benchmark_problems CLI11::CLI11
                                                     ompl_ext_warnings)

# One state check of the sphere-model Panda per bundled MotionBenchMaker scene (Google Benchmark).
add_executable(ompl_ext_arm_checks ArmCheckBenchmark.cpp)
target_compile_definitions(ompl_ext_arm_checks PRIVATE OMPL_EXT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(ompl_ext_arm_checks PRIVATE ompl_ext::arm ompl_ext_reference benchmark::benchmark ompl_ext_warnings)
# The optimisers on MotionBenchMaker's Panda problems, every output re-checked by the FCL reference.
add_executable(ompl_ext_arm_compare ArmComparison.cpp RopeShortcut.cpp)
target_link_libraries(ompl_ext_arm_compare PRIVATE ompl_ext_run_settings ompl_ext::arm ompl_ext_reference CLI11::CLI11
                                                   ompl_ext_warnings)

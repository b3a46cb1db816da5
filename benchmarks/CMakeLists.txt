# The planner benchmark harness: ompl::tools::Benchmark logs for ompl_benchmark_statistics and Planner Arena, each
# planner in its own process per run, sharded on Slurm by slurm/.
find_package(CLI11 REQUIRED)

add_library(ompl_ext_benchmark_log STATIC BenchmarkLog.cpp)
target_include_directories(ompl_ext_benchmark_log PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ompl_ext_benchmark_log PUBLIC ompl::ompl PRIVATE ompl_ext_warnings)

add_executable(ompl_ext_benchmark BenchmarkHarness.cpp)
target_link_libraries(ompl_ext_benchmark PRIVATE ompl_ext_benchmark_log ompl_ext::ompl_ext ompl_ext::arm CLI11::CLI11
                                                 ompl_ext_warnings)

if(OMPL_EXT_BUILD_TESTS)
  add_test(NAME BenchmarkHarness.ArgumentsShardsAndSeeds
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/benchmarks/test_harness.py
                   $<TARGET_FILE:ompl_ext_benchmark> ${PROJECT_SOURCE_DIR}/environments/boxes_r2.yaml)
  # Sharded over a single-node Slurm (skipped where slurmctld cannot start).
  add_test(NAME BenchmarkHarness.ShardsOnSlurm
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/benchmarks/test_slurm.py
                   $<TARGET_FILE:ompl_ext_benchmark> ${PROJECT_SOURCE_DIR}/environments/boxes_r2.yaml)
  set_tests_properties(BenchmarkHarness.ShardsOnSlurm PROPERTIES SKIP_RETURN_CODE 77 RUN_SERIAL TRUE TIMEOUT 600)

  # The harness's merge of one-planner logs, on logs ompl::tools::Benchmark writes.
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(ompl_ext_benchmark_log_tests ${PROJECT_SOURCE_DIR}/tests/main.cpp
                                              ${PROJECT_SOURCE_DIR}/tests/benchmarks/BenchmarkLogTest.cpp)
  target_include_directories(ompl_ext_benchmark_log_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(ompl_ext_benchmark_log_tests PRIVATE ompl_ext_benchmark_log GTest::gtest ompl_ext_warnings)
  gtest_discover_tests(ompl_ext_benchmark_log_tests DISCOVERY_TIMEOUT 60)

  # The report (report/): its sections on fixtures, and the planar database opened in Planner Arena itself
  # (scripts/plannerarena.sh) and rendered by headless Chromium, skipped where Chromium or R is not installed (the
  # README's test command installs them).
  add_test(NAME Report.SectionsOnFixtures
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/report/test_report_sections.py ${PROJECT_SOURCE_DIR})
  add_test(NAME Report.OpensInPlannerArena
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/report/test_plannerarena.py ${PROJECT_SOURCE_DIR}
                   ${PROJECT_SOURCE_DIR}/results/benchmark.db ${CMAKE_CURRENT_BINARY_DIR}/plannerarena_progress.png)
  set_tests_properties(Report.OpensInPlannerArena PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
endif()

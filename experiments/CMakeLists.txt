# One program per study, each writing CSV (with a .settings.json beside it) or Google Benchmark JSON for the report,
# and their shared support code. Never installed.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_library(ompl_ext_run_settings STATIC RunSettings.cpp)
target_include_directories(ompl_ext_run_settings PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ompl_ext_run_settings PUBLIC CLI11::CLI11 nlohmann_json::nlohmann_json PRIVATE ompl_ext_warnings)

# The guarantees at scale: randomised runs on every kind of space, each output re-checked independently. Also a
# test (a seeded slice), so the tests build it too.
add_executable(ompl_ext_stress StressCampaign.cpp)
target_link_libraries(ompl_ext_stress PRIVATE ompl_ext_run_settings ompl_ext_reference ompl_ext_warnings)

# Problems as OMPL's own tests and demos set them up (their checkers, OMPL's discrete motion check).
add_library(ompl_ext_benchmark_problems STATIC Problems.cpp)
target_include_directories(ompl_ext_benchmark_problems PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ompl_ext_benchmark_problems PUBLIC ompl_ext_reference PRIVATE ompl_ext_warnings)
if(OMPL_EXT_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # The user-space problems of ompl_ext_compare, and pursuit's guarantees on them.
  add_executable(ompl_ext_benchmark_problem_tests ${PROJECT_SOURCE_DIR}/tests/main.cpp
                                                  ${PROJECT_SOURCE_DIR}/tests/benchmarks/UserSpaceProblemsTest.cpp
                                                  ${PROJECT_SOURCE_DIR}/tests/benchmarks/RopeShortcutTest.cpp
                                                  RopeShortcut.cpp)
  target_link_libraries(ompl_ext_benchmark_problem_tests PRIVATE ompl_ext_benchmark_problems GTest::gtest
                                                                 ompl_ext_warnings)
  gtest_discover_tests(ompl_ext_benchmark_problem_tests DISCOVERY_TIMEOUT 60)
endif()
if(NOT OMPL_EXT_BUILD_BENCHMARKS)
  return()
endif()

add_executable(ompl_ext_paper PaperReproduction.cpp)
target_link_libraries(ompl_ext_paper PRIVATE ompl_ext_run_settings ompl_ext_benchmark_problems CLI11::CLI11 ompl_ext_warnings)

add_executable(ompl_ext_compare OptimizerComparison.cpp)
target_link_libraries(ompl_ext_compare PRIVATE ompl_ext_run_settings ompl_ext_benchmark_problems CLI11::CLI11 ompl_ext_warnings)

add_executable(ompl_ext_compare_obstacles ObstacleComparison.cpp)
target_link_libraries(ompl_ext_compare_obstacles PRIVATE ompl_ext_run_settings ompl_ext_reference CLI11::CLI11 ompl_ext_warnings)
if(OMPL_EXT_BUILD_TESTS)
  add_test(NAME ObstacleComparison.GivenInitialPath
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/experiments/test_compare_obstacles.py
                   $<TARGET_FILE:ompl_ext_compare_obstacles> ${PROJECT_SOURCE_DIR}/environments/paper_r2.yaml
                   ${PROJECT_SOURCE_DIR}/environments/paper_r2.path ${PROJECT_SOURCE_DIR}/environments/boxes_r2.yaml)
endif()

add_executable(ompl_ext_optimal_class OptimalClassConvergence.cpp)
target_link_libraries(ompl_ext_optimal_class PRIVATE ompl_ext_run_settings ompl_ext_reference CLI11::CLI11 ompl_ext_warnings)

add_executable(ompl_ext_terrain TerrainExperiment.cpp)
target_link_libraries(ompl_ext_terrain PRIVATE ompl_ext_run_settings ompl_ext::ompl_ext CLI11::CLI11 ompl_ext_warnings)

find_package(benchmark REQUIRED)
add_executable(ompl_ext_terrain_distance TerrainDistanceBenchmark.cpp)
target_link_libraries(ompl_ext_terrain_distance PRIVATE ompl_ext::ompl_ext benchmark::benchmark ompl_ext_warnings)

add_executable(ompl_ext_formation FormationExperiment.cpp)
target_link_libraries(ompl_ext_formation PRIVATE ompl_ext_run_settings ompl_ext_reference CLI11::CLI11 ompl_ext_warnings)

# How far past their budgets the optimiser's entry points return; optimisations per second at 1 and 2 threads.
add_executable(ompl_ext_deadlines DeadlineBenchmark.cpp)
target_link_libraries(ompl_ext_deadlines PRIVATE ompl_ext_run_settings ompl_ext CLI11::CLI11 ompl_ext_warnings)
add_executable(ompl_ext_throughput ThroughputBenchmark.cpp)
target_link_libraries(ompl_ext_throughput PRIVATE ompl_ext_run_settings ompl_ext CLI11::CLI11 ompl_ext_warnings)
# The optimisers on the user's own checker, on problems set up as OMPL's tests and demos set them up.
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

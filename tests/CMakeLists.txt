find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary per folder, each linked to the component it tests.
function(ompl_ext_test_binary name library)
  add_executable(${name} main.cpp ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE OMPL_EXT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             $<$<BOOL:${OMPL_EXT_SANITIZE}>:OMPL_EXT_SANITIZED_BUILD>)
  target_link_libraries(${name} PRIVATE ${library} GTest::gtest ompl_ext_warnings)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

ompl_ext_test_binary(ompl_ext_pursuit_tests ompl_ext_reference
  AORRTCTest.cpp DiscreteRecheckTest.cpp LocalPursuitObstacleTest.cpp LocalPursuitPlannerTest.cpp LocalPursuitTest.cpp
  PlannerRegistryTest.cpp TrailTest.cpp)
ompl_ext_test_binary(ompl_ext_collision_tests ompl_ext::collision collision/ClearanceMotionValidatorTest.cpp
  collision/ClearanceTest.cpp collision/PlanarCheckerTest.cpp collision/SphereCapCheckerTest.cpp
  collision/SpatialWorldTest.cpp)
ompl_ext_test_binary(ompl_ext_environment_tests ompl_ext::environment environment/EnvironmentLoaderTest.cpp
  environment/PoseEdgesTest.cpp)
ompl_ext_test_binary(ompl_ext_arm_tests "ompl_ext::arm;ompl_ext_reference" arm/SphereArmTest.cpp arm/ArmSceneTest.cpp)
ompl_ext_test_binary(ompl_ext_formation_tests ompl_ext_reference formation/FormationSimulatorTest.cpp)
ompl_ext_test_binary(ompl_ext_spaces_tests ompl_ext::core spaces/DubinsStateSpaceTest.cpp spaces/SphereStateSpaceTest.cpp)
ompl_ext_test_binary(ompl_ext_terrain_tests "ompl_ext::core;ompl_ext_reference" terrain/TerrainTest.cpp)
ompl_ext_test_binary(ompl_ext_reference_tests ompl_ext_reference reference/VisibilityGraphTest.cpp)
# Threads sharing one SpaceInformation (built alone under ThreadSanitizer with OMPL_EXT_TSAN, see .ci/run).
ompl_ext_test_binary(ompl_ext_thread_tests ompl_ext_reference threads/ThreadSafetyTest.cpp)

# A seeded slice of the stress campaign: every output never longer, independently valid, endpoints kept.
add_test(NAME StressCampaign.SeededSlice
         COMMAND ompl_ext_stress --runs 1000 --runs-per-world 25 --seed 7 --out ${CMAKE_CURRENT_BINARY_DIR}/stress_slice.csv)
set_tests_properties(StressCampaign.SeededSlice PROPERTIES TIMEOUT 900)

# Each component, installed, builds and runs in a downstream project (tests/consumer). Not in sanitizer builds:
# the installed libraries would need the sanitizer runtime in the consumer too.
if(NOT OMPL_EXT_SANITIZE)
  set(consumer_prefix ${CMAKE_CURRENT_BINARY_DIR}/consumer/install)
  add_test(NAME Consumer.Install COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${consumer_prefix})
  set_tests_properties(Consumer.Install PROPERTIES FIXTURES_SETUP installed_package)
  foreach(component core collision environment arm)
    set(argument ${PROJECT_SOURCE_DIR}/environments/boxes_r2.yaml)
    if(component STREQUAL "arm")
      set(argument ${PROJECT_SOURCE_DIR}/environments/motionbenchmaker/panda/box/request0001.yaml)
    endif()
    add_test(NAME Consumer.${component}
             COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer -DPREFIX=${consumer_prefix}
                     -DBINARY_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer/${component} -DCOMPONENT=${component}
                     -DARGUMENT=${argument}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
    set_tests_properties(Consumer.${component} PROPERTIES FIXTURES_REQUIRED installed_package TIMEOUT 600)
  endforeach()
  # Configured with only OMPL, Eigen and Boost to be found, the project builds and installs the core component alone.
  add_test(NAME Consumer.CoreOnlyConfiguration
           COMMAND ${CMAKE_COMMAND} -DPROJECT_DIR=${PROJECT_SOURCE_DIR}
                   -DBINARY_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer/core_only
                   -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_core_only.cmake)
  set_tests_properties(Consumer.CoreOnlyConfiguration PROPERTIES TIMEOUT 1200)
endif()

# The code style (.clang-format, 120 columns); skipped where clang-format is not installed.
add_test(NAME Style.ClangFormatAndColumns
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_style.py ${PROJECT_SOURCE_DIR})
set_tests_properties(Style.ClangFormatAndColumns PROPERTIES SKIP_RETURN_CODE 77)
# The layering: the library includes only itself, and reference/ includes no validator of the library.
add_test(NAME Style.Layering COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.py ${PROJECT_SOURCE_DIR})

# ompl_ext_optimize on every solution OMPL.app ships and on RRTConnect paths, each output re-checked independently
# (skipped unless OMPL_APP_RESOURCES names its resources folder).
add_test(NAME Tools.OptimizesOmplAppsShippedSolutions
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_omplapp_solutions.py
                 $<TARGET_FILE:ompl_ext_optimize> $<TARGET_FILE:ompl_ext_omplapp_recheck>)
set_tests_properties(Tools.OptimizesOmplAppsShippedSolutions PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)

# Deterministic given a seed, across processes: every bundled environment, twice, field for field.
add_test(NAME Tools.DeterministicAcrossProcesses
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_determinism.py
                 $<TARGET_FILE:ompl_ext_optimize> ${PROJECT_SOURCE_DIR}/environments)
set_tests_properties(Tools.DeterministicAcrossProcesses PROPERTIES TIMEOUT 1800)

# Every tool says, in one line, when the motion check it runs is not sound: OMPL.app's own check (discrete at 1%,
# δ = 0), asked for by name, is not; an OMPL.app file's default (certified at a margin) and boxes_r2's exact check are.
add_test(NAME Tools.SaysWhenTheCheckIsNotSound
         COMMAND ompl_ext_optimize ${PROJECT_SOURCE_DIR}/tests/data/tiny.cfg --seed 1 --time 1 --motion-check omplapp
                 --out ${CMAKE_CURRENT_BINARY_DIR}/tiny_optimized.path)
set_tests_properties(Tools.SaysWhenTheCheckIsNotSound PROPERTIES PASS_REGULAR_EXPRESSION "discrete at resolution 0.01, clearance 0\\) is not sound")
add_test(NAME Tools.SaysNothingWhenTheCheckIsSound
         COMMAND ompl_ext_optimize ${PROJECT_SOURCE_DIR}/environments/boxes_r2.yaml --seed 1 --time 1
                 --out ${CMAKE_CURRENT_BINARY_DIR}/boxes_optimized.path)
set_tests_properties(Tools.SaysNothingWhenTheCheckIsSound PROPERTIES FAIL_REGULAR_EXPRESSION "not sound")
add_test(NAME Tools.OmplAppFilesAreCheckedSoundlyByDefault
         COMMAND ompl_ext_optimize ${PROJECT_SOURCE_DIR}/tests/data/tiny.cfg --seed 1 --time 1
                 --out ${CMAKE_CURRENT_BINARY_DIR}/tiny_certified.path)
set_tests_properties(Tools.OmplAppFilesAreCheckedSoundlyByDefault PROPERTIES
                     PASS_REGULAR_EXPRESSION "motion check certified, clearance 0\\.0[0-9]*[1-9]"
                     FAIL_REGULAR_EXPRESSION "not sound")
# A MotionBenchMaker request is a problem file: the Panda beside it, the certified arm check at the default margin;
# the discrete check at VAMP's resolution is said not to be sound.
add_test(NAME Tools.OptimizesAMotionBenchMakerRequest
         COMMAND ompl_ext_optimize ${PROJECT_SOURCE_DIR}/environments/motionbenchmaker/panda/box/request0003.yaml
                 --seed 1 --time 30 --out ${CMAKE_CURRENT_BINARY_DIR}/panda_box_3.path)
set_tests_properties(Tools.OptimizesAMotionBenchMakerRequest PROPERTIES
                     PASS_REGULAR_EXPRESSION "motion check certified, clearance 0\\.002.*LocalPursuit: CONVERGED"
                     FAIL_REGULAR_EXPRESSION "not sound")
add_test(NAME Tools.SaysTheArmsDiscreteCheckIsNotSound
         COMMAND ompl_ext_optimize ${PROJECT_SOURCE_DIR}/environments/motionbenchmaker/panda/box/request0003.yaml
                 --seed 1 --time 5 --motion-check discrete --out ${CMAKE_CURRENT_BINARY_DIR}/panda_box_3_discrete.path)
set_tests_properties(Tools.SaysTheArmsDiscreteCheckIsNotSound PROPERTIES
                     PASS_REGULAR_EXPRESSION "32 samples per unit of joint-space distance\\) is not sound")

find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(ompl_ext_tests
  main.cpp
  LocalPursuitObstacleTest.cpp
  LocalPursuitPlannerTest.cpp
  LocalPursuitTest.cpp
  collision/ClearanceTest.cpp
  collision/PlanarCheckerTest.cpp
  environment/EnvironmentLoaderTest.cpp
  formation/FormationSimulatorTest.cpp
  spaces/DubinsStateSpaceTest.cpp
  spaces/SphereStateSpaceTest.cpp
  terrain/TerrainTest.cpp
)
target_include_directories(ompl_ext_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(ompl_ext_tests PRIVATE OMPL_EXT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                  $<$<BOOL:${OMPL_EXT_SANITIZE}>:OMPL_EXT_SANITIZED_BUILD>)
target_link_libraries(ompl_ext_tests PRIVATE ompl_ext::ompl_ext GTest::gtest ompl_ext_warnings)
gtest_discover_tests(ompl_ext_tests DISCOVERY_TIMEOUT 60)

# A seeded slice of the stress campaign: every output never longer, independently valid, endpoints kept.
add_test(NAME StressCampaign.SeededSlice
         COMMAND ompl_ext_stress --runs 1000 --runs-per-world 25 --seed 7 --out ${CMAKE_CURRENT_BINARY_DIR}/stress_slice.csv)
set_tests_properties(StressCampaign.SeededSlice PROPERTIES TIMEOUT 900)

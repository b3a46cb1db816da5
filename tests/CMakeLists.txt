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
target_compile_definitions(ompl_ext_tests PRIVATE OMPL_EXT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(ompl_ext_tests PRIVATE ompl_ext::ompl_ext GTest::gtest ompl_ext_warnings)
gtest_discover_tests(ompl_ext_tests DISCOVERY_TIMEOUT 60)

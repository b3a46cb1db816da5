cmake_minimum_required(VERSION 3.16)
project(ompl_ext VERSION 0.1.0 LANGUAGES CXX)

option(OMPL_EXT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(OMPL_EXT_BUILD_BENCHMARKS "Build the benchmark and reproduction programs" ON)
option(OMPL_EXT_WERROR "Treat warnings in project code as errors" OFF)
option(OMPL_EXT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(OMPL_EXT_BUILD_FUZZERS "Build the libFuzzer targets (clang; implies the sanitizers)" OFF)
option(OMPL_EXT_TSAN "Build with ThreadSanitizer (for the thread tests; not with OMPL_EXT_SANITIZE)" OFF)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# The core needs only OMPL, Eigen and Boost; FCL and Assimp are the collision component's, yaml-cpp the
# environment component's.
include(cmake/FindOmplTarget.cmake)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fcl 0.7 QUIET)
find_package(assimp QUIET)
find_package(yaml-cpp QUIET)
find_package(CLI11 QUIET)
find_package(tinyxml2 QUIET)
set(OMPL_EXT_COLLISION ${fcl_FOUND})
if(NOT assimp_FOUND)
  set(OMPL_EXT_COLLISION OFF)
endif()
set(OMPL_EXT_ENVIRONMENT ${OMPL_EXT_COLLISION})
if(NOT yaml-cpp_FOUND)
  set(OMPL_EXT_ENVIRONMENT OFF)
endif()
if(NOT OMPL_EXT_COLLISION)
  message(STATUS "ompl_ext: FCL 0.7 or Assimp not found: only the core component is built (collision and "
                 "environment are off)")
elseif(NOT OMPL_EXT_ENVIRONMENT)
  message(STATUS "ompl_ext: yaml-cpp not found: the environment component is off")
endif()
set(OMPL_EXT_ARM ${OMPL_EXT_ENVIRONMENT})
if(NOT tinyxml2_FOUND)
  set(OMPL_EXT_ARM OFF)
  if(OMPL_EXT_ENVIRONMENT)
    message(STATUS "ompl_ext: tinyxml2 not found: the arm component is off")
  endif()
endif()
# The tool, the tests and the laboratory need every component.
if(NOT OMPL_EXT_ARM OR NOT CLI11_FOUND)
  foreach(part TESTS BENCHMARKS FUZZERS)
    if(OMPL_EXT_BUILD_${part})
      message(STATUS "ompl_ext: OMPL_EXT_BUILD_${part} is off: it needs FCL, Assimp, yaml-cpp, tinyxml2 and CLI11")
      set(OMPL_EXT_BUILD_${part} OFF)
    endif()
  endforeach()
endif()

# Warnings (and sanitizers) apply to project code only.
add_library(ompl_ext_warnings INTERFACE)
target_compile_options(ompl_ext_warnings INTERFACE -Wall -Wextra -Wpedantic $<$<BOOL:${OMPL_EXT_WERROR}>:-Werror>)
if(OMPL_EXT_BUILD_FUZZERS AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "OMPL_EXT_BUILD_FUZZERS needs clang (libFuzzer), e.g. CXX=clang++-14")
endif()
if(OMPL_EXT_TSAN)
  if(OMPL_EXT_SANITIZE OR OMPL_EXT_BUILD_FUZZERS)
    message(FATAL_ERROR "OMPL_EXT_TSAN cannot be combined with OMPL_EXT_SANITIZE or OMPL_EXT_BUILD_FUZZERS")
  endif()
  target_compile_options(ompl_ext_warnings INTERFACE -fsanitize=thread -fno-omit-frame-pointer)
  target_link_options(ompl_ext_warnings INTERFACE -fsanitize=thread)
endif()
if(OMPL_EXT_SANITIZE OR OMPL_EXT_BUILD_FUZZERS)
  target_compile_options(ompl_ext_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                     -fno-sanitize-recover=undefined
                                                     $<$<BOOL:${OMPL_EXT_BUILD_FUZZERS}>:-fsanitize=fuzzer-no-link>)
  target_link_options(ompl_ext_warnings INTERFACE -fsanitize=address,undefined)
endif()

# Four components, each a library of its own (find_package(ompl_ext COMPONENTS ...)):
#   core:        local pursuit, its planner, the state spaces, terrain and the formation simulator;
#   collision:   FCL validity checkers, certified and exact motion checks, meshes (Assimp);
#   environment: YAML environments and OMPL.app .cfg problems (yaml-cpp);
#   arm:         sphere-model arms from URDF/SRDF (tinyxml2), MoveIt scenes and MotionBenchMaker problems.
function(ompl_ext_component name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(ompl_ext_${name} ${ARG_SOURCES})
  add_library(ompl_ext::${name} ALIAS ompl_ext_${name})
  set_target_properties(ompl_ext_${name} PROPERTIES EXPORT_NAME ${name} POSITION_INDEPENDENT_CODE ON)
  target_compile_features(ompl_ext_${name} PUBLIC cxx_std_17)
  target_include_directories(ompl_ext_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:include>)
  target_link_libraries(ompl_ext_${name} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE} $<BUILD_INTERFACE:ompl_ext_warnings>)
endfunction()

ompl_ext_component(core
  SOURCES
    ompl_ext/AORRTC.cpp
    ompl_ext/LocalPursuit.cpp
    ompl_ext/LocalPursuitPlanner.cpp
    ompl_ext/PlannerRegistry.cpp
    ompl_ext/Trail.cpp
    ompl_ext/formation/FormationSimulator.cpp
    ompl_ext/spaces/CurveBoundsMotionValidator.cpp
    ompl_ext/spaces/DubinsStateSpace.cpp
    ompl_ext/spaces/PoseBounds.cpp
    ompl_ext/spaces/SphereStateSpace.cpp
    ompl_ext/spaces/TerrainStateSpace.cpp
    ompl_ext/terrain/Geodesic.cpp
    ompl_ext/terrain/GridGeodesic.cpp
    ompl_ext/terrain/GridHeightMap.cpp
    ompl_ext/terrain/HeightField.cpp
  PUBLIC ompl::ompl Eigen3::Eigen)
set(OMPL_EXT_COMPONENTS core)
if(OMPL_EXT_COLLISION)
list(APPEND OMPL_EXT_COMPONENTS collision)
ompl_ext_component(collision
  SOURCES
    ompl_ext/collision/BvhModel.cpp
    ompl_ext/collision/CertifiedMotionValidator.cpp
    ompl_ext/collision/ClearanceMotionValidator.cpp
    ompl_ext/collision/ExactPlanarMotionValidator.cpp
    ompl_ext/collision/Geometry2D.cpp
    ompl_ext/collision/MarginValidityChecker.cpp
    ompl_ext/collision/MeshLoader.cpp
    ompl_ext/collision/PlanarValidityChecker.cpp
    ompl_ext/collision/PlanarWorld.cpp
    ompl_ext/collision/Shapes.cpp
    ompl_ext/collision/SpatialValidityChecker.cpp
    ompl_ext/collision/SpatialWorld.cpp
    ompl_ext/collision/SphereCapValidityChecker.cpp
    ompl_ext/collision/VisibilityGraph.cpp
  PUBLIC ompl_ext_core fcl
  PRIVATE assimp::assimp)
endif()
if(OMPL_EXT_ENVIRONMENT)
list(APPEND OMPL_EXT_COMPONENTS environment)
ompl_ext_component(environment
  SOURCES
    ompl_ext/environment/Environment.cpp
    ompl_ext/environment/EnvironmentLoader.cpp
    ompl_ext/environment/FileSupport.cpp
    ompl_ext/environment/OmplAppConfigReader.cpp
    ompl_ext/environment/YamlEnvironmentReader.cpp
    ompl_ext/environment/YamlEnvironmentWriter.cpp
  PUBLIC ompl_ext_collision
  PRIVATE yaml-cpp)

# All three at once, as before the split.
add_library(ompl_ext INTERFACE)
add_library(ompl_ext::ompl_ext ALIAS ompl_ext)
target_link_libraries(ompl_ext INTERFACE ompl_ext_core ompl_ext_collision ompl_ext_environment)
endif()
if(OMPL_EXT_ARM)
list(APPEND OMPL_EXT_COMPONENTS arm)
ompl_ext_component(arm
  SOURCES
    ompl_ext/arm/ArmScene.cpp
    ompl_ext/arm/ArmSetup.cpp
    ompl_ext/arm/ArmValidityChecker.cpp
    ompl_ext/arm/MotionBenchMakerProblem.cpp
    ompl_ext/arm/MotionBenchMakerSetup.cpp
    ompl_ext/arm/SphereArm.cpp
  PUBLIC ompl_ext_environment
  PRIVATE yaml-cpp tinyxml2::tinyxml2)
endif()

# The command-line tool a user tries first.
if(OMPL_EXT_ARM AND CLI11_FOUND)
  add_executable(ompl_ext_optimize ompl_ext/tools/OptimizeTool.cpp)
  target_link_libraries(ompl_ext_optimize PRIVATE ompl_ext ompl_ext::arm CLI11::CLI11 ompl_ext_warnings)
  install(TARGETS ompl_ext_optimize RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

# The independent reference checks (reference/): built once for the experiments and tests, never installed.
# The stress campaign (benchmarks/StressCampaign.cpp) is also a test, a seeded slice, so the tests build it too.
if(OMPL_EXT_BUILD_BENCHMARKS OR OMPL_EXT_BUILD_TESTS)
  find_package(urdfdom REQUIRED)
  add_library(ompl_ext_reference STATIC reference/FineCollisionCheck.cpp reference/ArmReference.cpp)
  target_include_directories(ompl_ext_reference PUBLIC ${PROJECT_SOURCE_DIR}/reference)
  target_link_libraries(ompl_ext_reference PUBLIC ompl_ext PRIVATE urdfdom::urdfdom_model tinyxml2::tinyxml2 yaml-cpp
                                                                 ompl_ext_warnings)
  # OMPL.app problems re-checked with meshes read by Assimp here, not by the library's loader.
  add_executable(ompl_ext_omplapp_recheck reference/OmplAppRecheck.cpp)
  target_link_libraries(ompl_ext_omplapp_recheck PRIVATE fcl assimp::assimp Eigen3::Eigen CLI11::CLI11
                                                         ompl_ext_warnings)
  find_package(nlohmann_json 3 REQUIRED)
  add_executable(ompl_ext_stress benchmarks/StressCampaign.cpp benchmarks/RunSettings.cpp)
  target_link_libraries(ompl_ext_stress PRIVATE ompl_ext_reference CLI11::CLI11 nlohmann_json::nlohmann_json
                                                ompl_ext_warnings)
endif()
if(OMPL_EXT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(OMPL_EXT_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(OMPL_EXT_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()

# Installation and package config: find_package(ompl_ext [COMPONENTS core collision environment]) then link
# ompl_ext::core, ompl_ext::collision, ompl_ext::environment, or ompl_ext::ompl_ext for all three.
set(OMPL_EXT_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/ompl_ext)
foreach(component IN LISTS OMPL_EXT_COMPONENTS)
  install(TARGETS ompl_ext_${component} EXPORT ompl_ext_${component}Targets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(EXPORT ompl_ext_${component}Targets NAMESPACE ompl_ext:: DESTINATION ${OMPL_EXT_CMAKE_DIR})
endforeach()
set(OMPL_EXT_HEADER_EXCLUDES)
foreach(component collision environment arm)
  if(NOT component IN_LIST OMPL_EXT_COMPONENTS)
    list(APPEND OMPL_EXT_HEADER_EXCLUDES PATTERN ${component} EXCLUDE)
  endif()
endforeach()
install(DIRECTORY include/ompl_ext DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} ${OMPL_EXT_HEADER_EXCLUDES})
configure_package_config_file(cmake/ompl_extConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/ompl_extConfig.cmake
  INSTALL_DESTINATION ${OMPL_EXT_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/ompl_extConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ompl_extConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/ompl_extConfigVersion.cmake
  cmake/FindOmplTarget.cmake
  DESTINATION ${OMPL_EXT_CMAKE_DIR})

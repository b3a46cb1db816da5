cmake_minimum_required(VERSION 3.16)
project(ompl_ext VERSION 0.1.0 LANGUAGES CXX)

option(OMPL_EXT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(OMPL_EXT_BUILD_BENCHMARKS "Build the benchmark and reproduction programs" ON)
option(OMPL_EXT_WERROR "Treat warnings in project code as errors" OFF)
option(OMPL_EXT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(OMPL_EXT_BUILD_FUZZERS "Build the libFuzzer targets (clang; implies the sanitizers)" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(cmake/FindOmplTarget.cmake)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fcl 0.7 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(assimp REQUIRED)

# Warnings (and sanitizers) apply to project code only.
add_library(ompl_ext_warnings INTERFACE)
target_compile_options(ompl_ext_warnings INTERFACE -Wall -Wextra -Wpedantic $<$<BOOL:${OMPL_EXT_WERROR}>:-Werror>)
if(OMPL_EXT_BUILD_FUZZERS AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "OMPL_EXT_BUILD_FUZZERS needs clang (libFuzzer), e.g. CXX=clang++-14")
endif()
if(OMPL_EXT_SANITIZE OR OMPL_EXT_BUILD_FUZZERS)
  target_compile_options(ompl_ext_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                     -fno-sanitize-recover=undefined
                                                     $<$<BOOL:${OMPL_EXT_BUILD_FUZZERS}>:-fsanitize=fuzzer-no-link>)
  target_link_options(ompl_ext_warnings INTERFACE -fsanitize=address,undefined)
endif()

add_library(ompl_ext
  ompl_ext/LocalPursuit.cpp
  ompl_ext/LocalPursuitPlanner.cpp
  ompl_ext/collision/CertifiedMotionValidator.cpp
  ompl_ext/collision/ExactPlanarMotionValidator.cpp
  ompl_ext/collision/Geometry2D.cpp
  ompl_ext/collision/MarginValidityChecker.cpp
  ompl_ext/collision/MeshLoader.cpp
  ompl_ext/collision/PlanarValidityChecker.cpp
  ompl_ext/collision/PlanarWorld.cpp
  ompl_ext/collision/Shapes.cpp
  ompl_ext/collision/SphereCapValidityChecker.cpp
  ompl_ext/collision/VisibilityGraph.cpp
  ompl_ext/environment/Environment.cpp
  ompl_ext/environment/EnvironmentLoader.cpp
  ompl_ext/formation/FormationSimulator.cpp
  ompl_ext/spaces/CurveBoundsMotionValidator.cpp
  ompl_ext/spaces/DubinsStateSpace.cpp
  ompl_ext/spaces/SphereStateSpace.cpp
  ompl_ext/spaces/TerrainStateSpace.cpp
  ompl_ext/terrain/Geodesic.cpp
  ompl_ext/terrain/GridGeodesic.cpp
  ompl_ext/terrain/GridHeightMap.cpp
  ompl_ext/terrain/HeightField.cpp
)
add_library(ompl_ext::ompl_ext ALIAS ompl_ext)
target_compile_features(ompl_ext PUBLIC cxx_std_17)
target_include_directories(ompl_ext PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(ompl_ext PUBLIC ompl::ompl Eigen3::Eigen fcl PRIVATE yaml-cpp assimp::assimp $<BUILD_INTERFACE:ompl_ext_warnings>)
set_target_properties(ompl_ext PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The command-line tool a user tries first.
find_package(CLI11 REQUIRED)
add_executable(ompl_ext_optimize ompl_ext/tools/OptimizeTool.cpp)
target_link_libraries(ompl_ext_optimize PRIVATE ompl_ext CLI11::CLI11 ompl_ext_warnings)

# The stress campaign (benchmarks/StressCampaign.cpp) is also a test, a seeded slice, so the tests build it too.
if(OMPL_EXT_BUILD_BENCHMARKS OR OMPL_EXT_BUILD_TESTS)
  add_executable(ompl_ext_stress benchmarks/StressCampaign.cpp benchmarks/FineCollisionCheck.cpp)
  target_link_libraries(ompl_ext_stress PRIVATE ompl_ext CLI11::CLI11 ompl_ext_warnings)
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

# Installation and package config: find_package(ompl_ext) then link ompl_ext::ompl_ext.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS ompl_ext_optimize RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS ompl_ext EXPORT ompl_extTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ompl_ext DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT ompl_extTargets NAMESPACE ompl_ext:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ompl_ext)
configure_package_config_file(cmake/ompl_extConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/ompl_extConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ompl_ext)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/ompl_extConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ompl_extConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/ompl_extConfigVersion.cmake
  cmake/FindOmplTarget.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ompl_ext)

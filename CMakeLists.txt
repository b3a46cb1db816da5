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

# The public headers' API documentation (Doxygen): `cmake --build B --target ompl_ext_docs` writes B/docs/html and
# fails on any warning, an undocumented member included (.ci/run builds it).
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  set(DOXYGEN_PROJECT_NAME ompl_ext)
  set(DOXYGEN_PROJECT_BRIEF "Local pursuit for OMPL: path optimisation by robot formations")
  set(DOXYGEN_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/docs)
  set(DOXYGEN_STRIP_FROM_PATH ${PROJECT_SOURCE_DIR}/include)
  set(DOXYGEN_STRIP_FROM_INC_PATH ${PROJECT_SOURCE_DIR}/include)
  set(DOXYGEN_FILE_PATTERNS *.h)
  set(DOXYGEN_RECURSIVE YES)
  set(DOXYGEN_EXTRACT_ALL NO)
  set(DOXYGEN_WARN_IF_UNDOCUMENTED YES)
  set(DOXYGEN_WARN_AS_ERROR FAIL_ON_WARNINGS)
  set(DOXYGEN_DISTRIBUTE_GROUP_DOC YES)  # a setter's documentation also documents its getter
  set(DOXYGEN_HAVE_DOT NO)
  set(DOXYGEN_GENERATE_LATEX NO)
  set(DOXYGEN_QUIET YES)
  doxygen_add_docs(ompl_ext_docs ${PROJECT_SOURCE_DIR}/include/ompl_ext COMMENT "API documentation (Doxygen)")
endif()

# Beside the library (what find_package(ompl_ext) installs), the laboratory, never installed:
#   tools/        the command-line tool a user tries first (installed), and the generator of environments/;
#   reference/    the independent oracles: re-checks that share no code with the validators, exact optima;
#   experiments/  one program per study, with their support code (the stress campaign is also a test);
#   benchmarks/   the planner benchmark harness (ompl::tools::Benchmark logs) and its Slurm scripts;
#   report/       the report (Python) written from their outputs; tests/ holds every test.
if(OMPL_EXT_BUILD_BENCHMARKS OR OMPL_EXT_BUILD_TESTS)
  add_subdirectory(reference)
  add_subdirectory(experiments)
endif()
add_subdirectory(tools)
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

# ctest driver: configures ompl_ext itself as if FCL, Assimp and yaml-cpp were not installed
# (CMAKE_DISABLE_FIND_PACKAGE_*), builds and installs what that gives (the core component alone), and builds and runs
# tests/consumer's core program against that installation.
# Arguments: -DPROJECT_DIR=... -DBINARY_DIR=... -DCONSUMER_DIR=...
set(build ${BINARY_DIR}/build)
set(prefix ${BINARY_DIR}/install)
file(REMOVE_RECURSE ${BINARY_DIR})
set(disabled -DCMAKE_DISABLE_FIND_PACKAGE_fcl=ON -DCMAKE_DISABLE_FIND_PACKAGE_assimp=ON
             -DCMAKE_DISABLE_FIND_PACKAGE_yaml-cpp=ON -DCMAKE_DISABLE_FIND_PACKAGE_ccd=ON)
execute_process(COMMAND ${CMAKE_COMMAND} -S ${PROJECT_DIR} -B ${build} -DCMAKE_BUILD_TYPE=Release ${disabled}
                OUTPUT_VARIABLE output ERROR_VARIABLE output RESULT_VARIABLE status)
message("${output}")
if(NOT status EQUAL 0)
  message(FATAL_ERROR "configuring ompl_ext without FCL, Assimp and yaml-cpp failed (${status})")
endif()
if(NOT output MATCHES "only the core component is built")
  message(FATAL_ERROR "the configure step did not say that only the core component is built")
endif()
foreach(command "--build;${build};-j2" "--install;${build};--prefix;${prefix}")
  execute_process(COMMAND ${CMAKE_COMMAND} ${command} RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "cmake ${command} failed (${status})")
  endif()
endforeach()
foreach(absent ompl_ext_collisionTargets.cmake ompl_ext_environmentTargets.cmake collision/*.h environment/*.h)
  file(GLOB_RECURSE found ${prefix}/*/${absent})
  if(found)
    message(FATAL_ERROR "a core-only installation has ${found}")
  endif()
endforeach()
execute_process(COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CONSUMER_DIR} -DPREFIX=${prefix}
                        -DBINARY_DIR=${BINARY_DIR}/consumer -DCOMPONENT=core -P ${CONSUMER_DIR}/run_consumer.cmake
                RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "the core consumer failed against the core-only installation (${status})")
endif()

# ctest driver: builds tests/consumer against the installed ompl_ext for one COMPONENT and runs it.
# For core, the packages the other components need are made unfindable (CMAKE_DISABLE_FIND_PACKAGE_*), so the
# build fails if the core's package config or its link interface asks for FCL, Assimp or yaml-cpp.
# Arguments: -DSOURCE_DIR=... -DPREFIX=... -DBINARY_DIR=... -DCOMPONENT=... [-DARGUMENT=...]
set(configure_options -DCMAKE_PREFIX_PATH=${PREFIX} -DCOMPONENT=${COMPONENT})
if(COMPONENT STREQUAL "core")
  list(APPEND configure_options -DCMAKE_DISABLE_FIND_PACKAGE_fcl=ON -DCMAKE_DISABLE_FIND_PACKAGE_assimp=ON
                                -DCMAKE_DISABLE_FIND_PACKAGE_yaml-cpp=ON -DCMAKE_DISABLE_FIND_PACKAGE_ccd=ON)
endif()
file(REMOVE_RECURSE ${BINARY_DIR})
foreach(step configure build run)
  if(step STREQUAL "configure")
    set(command ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${BINARY_DIR} ${configure_options})
  elseif(step STREQUAL "build")
    set(command ${CMAKE_COMMAND} --build ${BINARY_DIR})
  else()
    set(command ${BINARY_DIR}/consumer ${ARGUMENT})
  endif()
  execute_process(COMMAND ${command} RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "consumer of ompl_ext::${COMPONENT}: ${step} failed (${status})")
  endif()
endforeach()

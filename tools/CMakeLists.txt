# The command-line tool a user tries first (installed).
if(OMPL_EXT_ARM AND CLI11_FOUND)
  add_executable(ompl_ext_optimize OptimizeTool.cpp)
  target_link_libraries(ompl_ext_optimize PRIVATE ompl_ext ompl_ext::arm CLI11::CLI11 ompl_ext_warnings)
  install(TARGETS ompl_ext_optimize RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
# The generator of environments/ (their optima come from the reference oracles).
if(TARGET ompl_ext_reference)
  add_executable(ompl_ext_make_environments MakeEnvironments.cpp)
  target_link_libraries(ompl_ext_make_environments PRIVATE ompl_ext_reference CLI11::CLI11 ompl_ext_warnings)
endif()

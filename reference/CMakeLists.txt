# The independent reference checks and exact optima: built once for the experiments, tools and tests, never
# installed. Nothing here includes a validity checker or motion validator of the library.
find_package(urdfdom REQUIRED)
add_library(ompl_ext_reference STATIC ArmReference.cpp FineCollisionCheck.cpp GridGeodesic.cpp VisibilityGraph.cpp)
target_include_directories(ompl_ext_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ompl_ext_reference PUBLIC ompl_ext PRIVATE urdfdom::urdfdom_model tinyxml2::tinyxml2 yaml-cpp
                                                               ompl_ext_warnings)
# OMPL.app problems re-checked with meshes read by Assimp here, not by the library's loader.
add_executable(ompl_ext_omplapp_recheck OmplAppRecheck.cpp)
target_link_libraries(ompl_ext_omplapp_recheck PRIVATE fcl assimp::assimp Eigen3::Eigen CLI11::CLI11 ompl_ext_warnings)

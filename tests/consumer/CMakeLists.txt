# A downstream project that builds against an installed ompl_ext, one component at a time:
#   cmake -S tests/consumer -B B -DCMAKE_PREFIX_PATH=PREFIX -DCOMPONENT=core|collision|environment|arm
cmake_minimum_required(VERSION 3.16)
project(ompl_ext_consumer LANGUAGES CXX)
set(COMPONENT core CACHE STRING "The ompl_ext component to build against")
find_package(ompl_ext REQUIRED COMPONENTS ${COMPONENT})
add_executable(consumer ${COMPONENT}.cpp)
target_link_libraries(consumer PRIVATE ompl_ext::${COMPONENT})

# A separate project that uses the installed ompl_deform package, as a library user would.
cmake_minimum_required(VERSION 3.16)
project(ompl_deform_downstream LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(ompl_deform REQUIRED)
add_executable(downstream_fem main.cpp)
target_link_libraries(downstream_fem PRIVATE ompl_deform::fem)
# Planning: plain OMPL SimpleSetup with our checker, objective and DeformationPRMstar (run with
# the path of demos/models/curtain_2d.gpm).
add_executable(downstream_plan plan_main.cpp)
target_link_libraries(downstream_plan PRIVATE ompl_deform::planning)

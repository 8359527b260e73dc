# The README's examples, a separate project on the installed package as a library user builds
# it: cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=<install prefix>. The test command
# builds and runs them against its install.
cmake_minimum_required(VERSION 3.16)
project(ompl_deform_examples LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(ompl_deform REQUIRED COMPONENTS planning)
# Our validity checker, objective and planner in a plain OMPL SimpleSetup.
add_executable(swap_into_ompl swap_into_ompl.cpp)
target_link_libraries(swap_into_ompl PRIVATE ompl_deform::planning)
# Stock OMPL planners against DeformationPRMstar under the deformation objective.
add_executable(compare_planners compare_planners.cpp)
target_link_libraries(compare_planners PRIVATE ompl_deform::planning)

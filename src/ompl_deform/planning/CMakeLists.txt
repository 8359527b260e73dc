# OMPL-facing classes (thesis 6.1): scenes, rigid collision (Bullet default, FCL), validity
# checker, deformation objective, DeformationPRMstar, baselines.
find_package(ompl REQUIRED)
find_package(Bullet REQUIRED)
find_package(fcl REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Boost REQUIRED COMPONENTS serialization)
include(${PROJECT_SOURCE_DIR}/cmake/OmplTarget.cmake)
ompl_deform_add_module(planning
  DEPS ompl_deform_gp ompl_deform_cost ompl::ompl Threads::Threads
  INTERNAL ParallelFor.h ConvexSeparation.h
  PCH <Eigen/Geometry> <ompl/base/SpaceInformation.h> <ompl/geometric/PathGeometric.h> <vector>
  <string>)
target_include_directories(ompl_deform_planning SYSTEM PRIVATE ${BULLET_INCLUDE_DIRS})
# Bullet headers trip GCC's -Wmaybe-uninitialized after inlining, even as system headers.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(ompl_deform_planning PRIVATE -Wno-maybe-uninitialized)
endif()
target_link_libraries(ompl_deform_planning PRIVATE ${BULLET_LIBRARIES} fcl yaml-cpp
  Boost::serialization)

# OMPL-facing classes (thesis 6.1): scenes, rigid collision (Bullet default, FCL), validity
# checker, deformation objective, DeformationPRMstar, baselines.
find_package(ompl REQUIRED)
find_package(Bullet REQUIRED)
find_package(fcl REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Boost REQUIRED COMPONENTS serialization)
# Debian's OMPL_LIBRARIES carries a bare `ode` (no such library is needed): keep real files.
set(ompl_deform_ompl_libs)
foreach(lib ${OMPL_LIBRARIES})
  if(IS_ABSOLUTE "${lib}" AND EXISTS "${lib}")
    list(APPEND ompl_deform_ompl_libs "${lib}")
  endif()
endforeach()
ompl_deform_add_module(planning
  DEPS ompl_deform_gp ompl_deform_cost ${ompl_deform_ompl_libs} Boost::serialization
  Threads::Threads)
target_include_directories(ompl_deform_planning SYSTEM PUBLIC ${OMPL_INCLUDE_DIRS})
target_include_directories(ompl_deform_planning SYSTEM PRIVATE ${BULLET_INCLUDE_DIRS})
# Bullet headers trip -Wmaybe-uninitialized after inlining, even as system headers.
target_compile_options(ompl_deform_planning PRIVATE -Wno-maybe-uninitialized)
target_link_libraries(ompl_deform_planning PRIVATE ${BULLET_LIBRARIES} fcl yaml-cpp)

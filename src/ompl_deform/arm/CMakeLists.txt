# Articulated robots (thesis 6.2): URDF models, forward kinematics, body points.
find_package(urdfdom REQUIRED)
find_package(fcl REQUIRED)
ompl_deform_add_module(arm DEPS ompl_deform_planning ompl_deform_fem Eigen3::Eigen)
target_include_directories(ompl_deform_arm SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(ompl_deform_arm PRIVATE ${urdfdom_LIBRARIES} fcl)

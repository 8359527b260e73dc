# Arm tests: URDF reading, forward kinematics (against hand-computed poses and orocos-kdl).
find_package(orocos_kdl REQUIRED)
find_package(urdfdom REQUIRED)
ompl_deform_add_test(test_arm_model arm test_robot_model.cpp test_urdf_errors.cpp
  test_kinematics_kdl.cpp test_arm_geometry.cpp
  test_arm_edge_cost.cpp test_arm_validity.cpp test_arm_simulation.cpp test_arm_scene.cpp)
if(TARGET test_arm_model)
  target_include_directories(test_arm_model SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS}
    ${orocos_kdl_INCLUDE_DIRS})
  target_link_libraries(test_arm_model PRIVATE ${urdfdom_LIBRARIES} ${orocos_kdl_LIBRARIES})
endif()

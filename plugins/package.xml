<?xml version="1.0"?>
<package format="2">
  <name>ompl_deform_plugins</name>
  <version>0.1.0</version>
  <description>
    Plugins of ompl_deform (planning through deformable obstacles): pluginlib factories of
    DeformationPRMstar, DeformationCostObjective and DeformableStateValidityChecker, a
    MoveIt-shaped planner allocator and the ompl_deform_planner ROS node (nav_msgs/GetPlan).
  </description>
  <maintainer email="ompl_deform@example.org">ompl_deform</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>cmake</buildtool_depend>
  <depend>pluginlib</depend>
  <depend>class_loader</depend>
  <depend>roscpp</depend>
  <depend>nav_msgs</depend>
  <depend>std_msgs</depend>
  <export>
    <build_type>cmake</build_type>
    <ompl_deform_plugins plugin="${prefix}/ompl_deform_plugins.xml"/>
  </export>
</package>

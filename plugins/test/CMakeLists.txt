# Plugin tests (label plugins): the allocator and the node's planner without ROS, pluginlib
find_package(GTest REQUIRED)
include(GoogleTest)
# loading by name, and (label ros) the node against a live ROS master.
set(prefix_env "AMENT_PREFIX_PATH=${OMPL_DEFORM_PLUGINS_PREFIX}:/usr")
function(plugin_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE ompl_deform_plugin_support GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE OMPL_DEFORM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS plugins
    ENVIRONMENT "${prefix_env}")
endfunction()
plugin_test(test_plugin_allocator test_plugin_allocator.cpp)
plugin_test(test_plugin_loader test_plugin_loader.cpp)
target_link_libraries(test_plugin_loader PRIVATE pluginlib::pluginlib class_loader::class_loader)
add_dependencies(test_plugin_loader ompl_deform_plugins)

add_executable(test_planner_node_client test_planner_node_client.cpp)
target_include_directories(test_planner_node_client SYSTEM PRIVATE ${ros_includes})
target_link_libraries(test_planner_node_client PRIVATE ompl_deform::planning GTest::gtest
  ${roscpp_LIBRARIES})
add_dependencies(test_planner_node_client ompl_deform_planner)
add_test(NAME ros_planner_node
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_node_test.sh ${OMPL_DEFORM_PLUGINS_PREFIX}
    $<TARGET_FILE:test_planner_node_client> ${PROJECT_SOURCE_DIR}/demos/scenes/curtain_corridor_2d.yaml)
set_tests_properties(ros_planner_node PROPERTIES LABELS "ros;plugins" TIMEOUT 90)

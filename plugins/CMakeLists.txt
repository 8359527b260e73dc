# Plugins of the planning classes: a pluginlib plugin library, a MoveIt-shaped planner
# allocator and the ompl_deform_planner ROS 1 node (plugins/README.md).
if(OMPL_DEFORM_TSAN)
  message(STATUS "plugins: skipped in ThreadSanitizer builds")
  return()
endif()
# pluginlib's CMake code (ament_cmake_core) runs Python helpers that import Debian's
# ament_package, which a pyenv python3 first on PATH does not see: use /usr/bin/python3 unless
# Python3_EXECUTABLE names another, and skip the folder if that one cannot import it either.
if(NOT TARGET Python3::Interpreter)
  if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  if(Python3_EXECUTABLE)
    execute_process(COMMAND ${Python3_EXECUTABLE} -c "import ament_package"
      RESULT_VARIABLE ament_python_rc OUTPUT_QUIET ERROR_QUIET)
  endif()
  if(NOT Python3_EXECUTABLE OR NOT ament_python_rc EQUAL 0)
    message(STATUS "plugins: ${Python3_EXECUTABLE} cannot import ament_package, which "
      "Debian's pluginlib needs (scripts/install-deps.sh installs it; or name a Python that has "
      "it with -DPython3_EXECUTABLE): skipping the plugins and the ROS node")
    return()
  endif()
endif()
find_package(pluginlib QUIET)
find_package(class_loader QUIET)
find_package(roscpp QUIET)
# Message headers only (their CMake configs would set up a catkin workspace in the build).
find_path(OMPL_DEFORM_NAV_MSGS_INCLUDE nav_msgs/GetPlan.h)
find_path(OMPL_DEFORM_STD_MSGS_INCLUDE std_msgs/Float64.h)
if(NOT pluginlib_FOUND OR NOT class_loader_FOUND OR NOT roscpp_FOUND
   OR NOT OMPL_DEFORM_NAV_MSGS_INCLUDE OR NOT OMPL_DEFORM_STD_MSGS_INCLUDE)
  message(STATUS "plugins: pluginlib, class_loader, roscpp, nav_msgs or std_msgs not found "
    "(scripts/install-deps.sh installs them): skipping the plugins and the ROS node")
  return()
endif()

# Build-tree prefix laid out as an installed one, so that pluginlib (ament index), rospack
# and roslaunch find the package before it is installed.
set(OMPL_DEFORM_PLUGINS_PREFIX ${CMAKE_CURRENT_BINARY_DIR}/prefix)
set(share ${OMPL_DEFORM_PLUGINS_PREFIX}/share)
set(index share/ament_index/resource_index)
file(MAKE_DIRECTORY ${share}/ompl_deform_plugins)
configure_file(package.xml ${share}/ompl_deform_plugins/package.xml COPYONLY)
configure_file(ompl_deform_plugins.xml ${share}/ompl_deform_plugins/ompl_deform_plugins.xml COPYONLY)
configure_file(launch/ompl_deform_planner.launch
  ${share}/ompl_deform_plugins/launch/ompl_deform_planner.launch COPYONLY)
file(WRITE ${OMPL_DEFORM_PLUGINS_PREFIX}/${index}/packages/ompl_deform_plugins "")
file(WRITE ${OMPL_DEFORM_PLUGINS_PREFIX}/${index}/ompl_deform_plugins__pluginlib__plugin/ompl_deform_plugins
  "share/ompl_deform_plugins/ompl_deform_plugins.xml")
# roslaunch finds nodes in lib/<package> of catkin workspaces (marked by .catkin).
file(WRITE ${OMPL_DEFORM_PLUGINS_PREFIX}/.catkin "")

# Factories, allocator and the ROS-free planner of the node: linkable (the plugin library
# below only registers the factories with class_loader).
add_library(ompl_deform_plugin_support SHARED
  src/ParameterMap.cpp src/DeformationPlanner.cpp src/SceneObjective.cpp src/PlannerAllocator.cpp
  src/DeformationPRMstarFactory.cpp src/DeformationCostObjectiveFactory.cpp
  src/DeformableStateValidityCheckerFactory.cpp src/RoadmapPlanner.cpp src/OccupancyGrid.cpp)
add_library(ompl_deform::plugin_support ALIAS ompl_deform_plugin_support)
target_include_directories(ompl_deform_plugin_support PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(ompl_deform_plugin_support PUBLIC ompl_deform::planning)

add_library(ompl_deform_plugins SHARED src/PluginExports.cpp)
target_link_libraries(ompl_deform_plugins PRIVATE ompl_deform_plugin_support
  pluginlib::pluginlib class_loader::class_loader)
set_target_properties(ompl_deform_plugin_support ompl_deform_plugins PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${OMPL_DEFORM_PLUGINS_PREFIX}/lib)

set(ros_includes ${roscpp_INCLUDE_DIRS} ${OMPL_DEFORM_NAV_MSGS_INCLUDE}
  ${OMPL_DEFORM_STD_MSGS_INCLUDE})
list(REMOVE_DUPLICATES ros_includes)
add_executable(ompl_deform_planner ros/main.cpp ros/PlannerNode.cpp)
target_include_directories(ompl_deform_planner SYSTEM PRIVATE ${ros_includes})
target_link_libraries(ompl_deform_planner PRIVATE ompl_deform_plugin_support ${roscpp_LIBRARIES})
set_target_properties(ompl_deform_planner PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${OMPL_DEFORM_PLUGINS_PREFIX}/lib/ompl_deform_plugins)

# pluginlib looks for plugin libraries in <prefix>/lib (and lib64, lib/<package>), never in a
# multiarch CMAKE_INSTALL_LIBDIR: the plugin libraries go to lib, the node to lib/<package>
# (where roslaunch looks), each finding the others by RPATH.
set_target_properties(ompl_deform_plugin_support ompl_deform_plugins PROPERTIES
  INSTALL_RPATH "$ORIGIN;$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
set_target_properties(ompl_deform_planner PROPERTIES
  INSTALL_RPATH "$ORIGIN/..;$ORIGIN/../../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS ompl_deform_plugin_support ompl_deform_plugins LIBRARY DESTINATION lib)
install(TARGETS ompl_deform_planner RUNTIME DESTINATION lib/ompl_deform_plugins)
install(DIRECTORY include/ompl_deform_plugins DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# The catkin workspace marker (as catkin's install spaces have) lets roslaunch find the node
# under a prefix named in CMAKE_PREFIX_PATH.
install(FILES ${OMPL_DEFORM_PLUGINS_PREFIX}/.catkin DESTINATION .)
install(FILES package.xml ompl_deform_plugins.xml DESTINATION share/ompl_deform_plugins)
install(FILES launch/ompl_deform_planner.launch DESTINATION share/ompl_deform_plugins/launch)
install(FILES ${OMPL_DEFORM_PLUGINS_PREFIX}/${index}/packages/ompl_deform_plugins
  DESTINATION ${index}/packages)
install(FILES
  ${OMPL_DEFORM_PLUGINS_PREFIX}/${index}/ompl_deform_plugins__pluginlib__plugin/ompl_deform_plugins
  DESTINATION ${index}/ompl_deform_plugins__pluginlib__plugin)

if(OMPL_DEFORM_BUILD_TESTS)
  add_subdirectory(test)
endif()

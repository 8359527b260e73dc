# Mobile-robot navigation among deformable objects (thesis 6.3-6.5.2): occupancy grid maps,
# the grid as a deterministic roadmap with deformation costs, navigation scenes.
find_package(yaml-cpp REQUIRED)
ompl_deform_add_module(navigation DEPS ompl_deform_planning ompl_deform_cost)
target_link_libraries(ompl_deform_navigation PRIVATE yaml-cpp)

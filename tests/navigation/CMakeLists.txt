# Navigation tests: one executable per topic.
ompl_deform_add_test(test_navigation_map navigation test_occupancy_grid.cpp)
ompl_deform_add_test(test_navigation_grid navigation test_grid_planner.cpp)

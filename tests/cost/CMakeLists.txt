# Tests of the cost module. Targets list their sources explicitly (no file(GLOB *.cpp)) so that
# a test file never ends up in two executables; add new cost tests as their own target or to
# an existing target's list.
ompl_deform_add_test(test_cost_objects cost test_object_library.cpp
  test_parametrisation.cpp)
ompl_deform_add_test(test_cost_contact cost test_contact.cpp test_moving_body.cpp)
ompl_deform_add_test(test_cost_generator cost test_generator.cpp)
ompl_deform_add_test(test_cost_sharding cost test_sharded_generation.cpp)

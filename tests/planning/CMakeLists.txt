# Planning tests: one executable per topic.
ompl_deform_add_test(test_planning_geometry planning test_state_geometry.cpp)
ompl_deform_add_test(test_planning_scene planning test_scene.cpp test_collision.cpp
  test_validity.cpp)
# The curtain test data set and model (CurtainTestModel.h) are made once, by the fixture test,
# before the tests that read them, instead of by each parallel test process.
set(OMPL_DEFORM_TEST_PROPERTIES FIXTURES_REQUIRED curtain_model)
ompl_deform_add_test(test_planning_objective planning test_cost_functions.cpp test_objective.cpp
  test_path_simulation.cpp)
unset(OMPL_DEFORM_TEST_PROPERTIES)
if(TARGET test_planning_objective)
  add_test(NAME planning_curtain_model COMMAND test_planning_objective
    --gtest_filter=CurtainTestModel.ModelIsFittedToTheGeneratedData)
  set_tests_properties(planning_curtain_model PROPERTIES FIXTURES_SETUP curtain_model
    LABELS planning)
endif()
ompl_deform_add_test(test_planning_prm planning test_prm.cpp test_roadmap_io.cpp
  test_parallel_for.cpp)
ompl_deform_add_test(test_planning_setup planning test_setup.cpp test_baselines.cpp)
ompl_deform_add_test(test_planning_bench planning test_benchmark_config.cpp)
# These check solve()'s time limits: nothing else may run beside them.
set(OMPL_DEFORM_TEST_PROPERTIES RUN_SERIAL TRUE)
ompl_deform_add_test(test_planning_contract planning test_planner_contract.cpp
  test_objective_honoured.cpp)
unset(OMPL_DEFORM_TEST_PROPERTIES)
ompl_deform_add_test(test_planning_motion planning test_motion_validation.cpp)
ompl_deform_add_test(test_planning_agreement planning test_path_cost_agreement.cpp)

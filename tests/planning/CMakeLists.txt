# Planning tests: one executable per topic; a topic's files are listed here (missing files are
# skipped so that topics can land one by one).
function(planning_test name)
  set(srcs)
  foreach(src ${ARGN})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${src})
      list(APPEND srcs ${CMAKE_CURRENT_SOURCE_DIR}/${src})
    endif()
  endforeach()
  if(srcs)
    ompl_deform_add_test(${name} planning ${srcs})
  endif()
endfunction()
planning_test(test_planning_geometry test_state_geometry.cpp)
planning_test(test_planning_scene test_scene.cpp test_collision.cpp test_validity.cpp)
planning_test(test_planning_objective test_cost_functions.cpp test_objective.cpp
  test_path_simulation.cpp)
planning_test(test_planning_prm test_prm.cpp test_roadmap_io.cpp)
planning_test(test_planning_setup test_setup.cpp test_baselines.cpp)

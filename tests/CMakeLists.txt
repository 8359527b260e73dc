find_package(GTest REQUIRED)
include(GoogleTest)
# Test executables whose code under test starts threads (DeformationPRMstar's edge costing,
# DataSetGenerator, the GP's parallel training and prediction, the thread-safety tests): they
# also carry the label "threads" and are what the ThreadSanitizer build (OMPL_DEFORM_TSAN)
# builds and runs.
set(OMPL_DEFORM_THREADED_TESTS test_cost_generator test_cost_objects test_gp
  test_planning_scene test_planning_objective test_planning_prm test_planning_setup)
add_custom_target(threaded_tests)
# ompl_deform_add_test(<name> <module> <sources...>)
function(ompl_deform_add_test name module)
  if(OMPL_DEFORM_TSAN AND NOT name IN_LIST OMPL_DEFORM_THREADED_TESTS)
    return()
  endif()
  set(labels ${module})
  add_executable(${name} ${ARGN})
  if(name IN_LIST OMPL_DEFORM_THREADED_TESTS)
    list(APPEND labels threads)
    add_dependencies(threaded_tests ${name})
  endif()
  target_link_libraries(${name} PRIVATE ompl_deform::${module} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    OMPL_DEFORM_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data"
    OMPL_DEFORM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # OMPL_DEFORM_TEST_PROPERTIES: extra test properties of this executable's tests (e.g.
  # RUN_SERIAL for tests that check time limits).
  gtest_discover_tests(${name} PROPERTIES LABELS "${labels}" DISCOVERY_TIMEOUT 60
    ${OMPL_DEFORM_TEST_PROPERTIES})
endfunction()
add_subdirectory(io)
add_subdirectory(fem)
if(NOT OMPL_DEFORM_FEM_ONLY)
  foreach(module cost gp planning navigation cli)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
      add_subdirectory(${module})
    endif()
  endforeach()
endif()

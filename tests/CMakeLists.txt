find_package(GTest REQUIRED)
include(GoogleTest)
# ompl_deform_add_test(<name> <module> <sources...>)
function(ompl_deform_add_test name module)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE ompl_deform::${module} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    OMPL_DEFORM_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data"
    OMPL_DEFORM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # OMPL_DEFORM_TEST_PROPERTIES: extra test properties of this executable's tests (e.g.
  # RUN_SERIAL for tests that check time limits).
  gtest_discover_tests(${name} PROPERTIES LABELS ${module} DISCOVERY_TIMEOUT 60
    ${OMPL_DEFORM_TEST_PROPERTIES})
endfunction()
add_subdirectory(io)
add_subdirectory(fem)
if(NOT OMPL_DEFORM_FEM_ONLY)
  foreach(module cost gp planning cli)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
      add_subdirectory(${module})
    endif()
  endforeach()
endif()

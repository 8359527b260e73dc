find_package(GTest REQUIRED)
include(GoogleTest)
# Test executables whose code under test starts threads (DeformationPRMstar's edge costing,
# DataSetGenerator, the GP's parallel training and prediction, the thread-safety tests): the
# only ones the ThreadSanitizer build (OMPL_DEFORM_TSAN) builds (target threaded_tests). Their
# tests keep the one label of their module: gtest_discover_tests would split a list of labels
# into separate arguments and so misread the properties after it.
set(OMPL_DEFORM_THREADED_TESTS test_cost_generator test_cost_sharding test_cost_objects test_gp
  test_planning_scene test_planning_objective test_planning_prm test_planning_setup
  test_planning_motion)
# The test cases among them that start threads (scripts/test-all.sh runs these under TSan).
set(OMPL_DEFORM_THREAD_TEST_REGEX "Parallel|Concurrent|Thread|Shard" CACHE STRING
  "ctest -R regex of the test cases whose code starts threads")
add_custom_target(threaded_tests)
# Under ThreadSanitizer a program with a deliberate race must fail: the instrumentation works.
if(OMPL_DEFORM_TSAN)
  add_executable(tsan_canary tsan_canary.cpp)
  target_link_libraries(tsan_canary PRIVATE Threads::Threads)
  add_dependencies(threaded_tests tsan_canary)
  add_test(NAME ThreadSanitizer.ReportsADeliberateRace COMMAND tsan_canary)
  set_tests_properties(ThreadSanitizer.ReportsADeliberateRace PROPERTIES WILL_FAIL TRUE
    LABELS util ENVIRONMENT "TSAN_OPTIONS=halt_on_error=1 exitcode=66")
endif()
# With OMPL_DEFORM_PCH the test executables of a module share one precompiled header (GoogleTest,
# Eigen above util and, for the modules on OMPL, its setup headers), compiled once in test_pch_<module> (a
# program without tests, so that its flags, -fPIE included, are the test programs').
function(ompl_deform_test_pch name module)
  if(NOT OMPL_DEFORM_PCH OR NOT TARGET ompl_deform::${module})
    return()
  endif()
  set(holder test_pch_${module})
  if(NOT TARGET ${holder})
    set(stub ${CMAKE_CURRENT_BINARY_DIR}/${holder}.cpp)
    if(NOT EXISTS ${stub})
      file(WRITE ${stub} "// The precompiled header of the ${module} tests.\n")
    endif()
    add_executable(${holder} ${stub})
    target_link_libraries(${holder} PRIVATE ompl_deform::${module} GTest::gtest_main)
    target_compile_definitions(${holder} PRIVATE ${OMPL_DEFORM_TEST_DEFINITIONS})
    set(headers <gtest/gtest.h> <memory> <string> <vector>)
    if(NOT module STREQUAL "util")  # util is the one module without Eigen
      list(APPEND headers <Eigen/Dense>)
    endif()
    if(module MATCHES "^(planning|navigation|arm)$")
      list(APPEND headers <ompl/base/SpaceInformation.h> <ompl/geometric/SimpleSetup.h>)
    endif()
    target_precompile_headers(${holder} PRIVATE ${headers})
  endif()
  target_precompile_headers(${name} REUSE_FROM ${holder})
endfunction()
set(OMPL_DEFORM_TEST_DEFINITIONS OMPL_DEFORM_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data"
  OMPL_DEFORM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  OMPL_DEFORM_TEST_CACHE_DIR="${CMAKE_CURRENT_BINARY_DIR}/cache")
# ompl_deform_add_test(<name> <module> <sources...>): the one way to register a GoogleTest
# executable. Test files are named test_<subject>.cpp; sources are relative to the calling
# folder (or absolute, e.g. library sources compiled into a test) and are listed explicitly: a
# missing one, or a test_*.cpp under tests/ that no executable lists, is a configure error. The
# executable links ompl_deform::<module> (the CLI has no library: its sources are listed with
# the test's). OMPL_DEFORM_TEST_PROPERTIES, if set by the caller: extra test properties of this
# executable's tests (e.g. RUN_SERIAL for tests that check time limits).
function(ompl_deform_add_test name module)
  set(srcs)
  foreach(src ${ARGN})
    get_filename_component(path ${src} ABSOLUTE BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
    if(NOT EXISTS ${path})
      message(FATAL_ERROR "ompl_deform_add_test(${name}): source ${path} does not exist")
    endif()
    get_filename_component(file ${path} NAME)
    string(FIND ${path} "${PROJECT_SOURCE_DIR}/tests/" in_tests)
    if(in_tests EQUAL 0 AND NOT file MATCHES "^test_[a-z0-9_]+\\.cpp$")
      message(FATAL_ERROR "ompl_deform_add_test(${name}): ${path}: test files are named "
        "test_<subject>.cpp")
    endif()
    list(APPEND srcs ${path})
  endforeach()
  set_property(GLOBAL APPEND PROPERTY OMPL_DEFORM_TEST_SOURCES ${srcs})
  if(OMPL_DEFORM_TSAN AND NOT name IN_LIST OMPL_DEFORM_THREADED_TESTS)
    return()
  endif()
  set(labels ${module})
  add_executable(${name} ${srcs})
  if(name IN_LIST OMPL_DEFORM_THREADED_TESTS)
    add_dependencies(threaded_tests ${name})
  endif()
  if(TARGET ompl_deform::${module})
    target_link_libraries(${name} PRIVATE ompl_deform::${module})
  elseif(module STREQUAL "cli")
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  else()
    message(FATAL_ERROR "ompl_deform_add_test(${name}): no library ompl_deform::${module}")
  endif()
  target_link_libraries(${name} PRIVATE GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR})
  target_compile_definitions(${name} PRIVATE ${OMPL_DEFORM_TEST_DEFINITIONS})
  ompl_deform_test_pch(${name} ${module})
  # (PROPERTIES last: gtest_discover_tests would take what follows DISCOVERY_TIMEOUT as its own.)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${labels}"
    ${OMPL_DEFORM_TEST_PROPERTIES})
endfunction()
add_subdirectory(format)
add_subdirectory(util)
add_subdirectory(fem)
if(NOT OMPL_DEFORM_FEM_ONLY)
  foreach(module dataset estimation cost gp planning arm navigation cli)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
      add_subdirectory(${module})
    endif()
  endforeach()
endif()
# Every test file is in some executable (only checked when all modules are built).
if(NOT OMPL_DEFORM_FEM_ONLY)
  get_property(registered GLOBAL PROPERTY OMPL_DEFORM_TEST_SOURCES)
  file(GLOB_RECURSE test_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
  foreach(f ${test_files})
    if(NOT f IN_LIST registered)
      message(FATAL_ERROR "${f} is in no test executable: list it in an "
        "ompl_deform_add_test() call of its folder's CMakeLists.txt")
    endif()
  endforeach()
endif()

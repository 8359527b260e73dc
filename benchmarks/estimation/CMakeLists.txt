# The synthetic elasticity-estimation experiment of thesis 4.4.1, and (--objects) the library's
# foam mat, foam cube and ball. Not a test (no add_test): run it by hand, see the README.
if(TARGET ompl_deform_estimation AND TARGET ompl_deform_cost)
  add_executable(bench_estimation bench_estimation.cpp)
  target_link_libraries(bench_estimation PRIVATE ompl_deform::estimation ompl_deform::cost)
endif()

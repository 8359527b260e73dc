# The synthetic elasticity-estimation experiment of thesis 4.4.1. Not a test (no add_test):
# run it by hand, see the README.
if(TARGET ompl_deform_estimation)
  add_executable(bench_estimation bench_estimation.cpp)
  target_link_libraries(bench_estimation PRIVATE ompl_deform::estimation)
endif()

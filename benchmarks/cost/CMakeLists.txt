# Data-set generation throughput (trajectories simulated per second, thesis Table 5.1).
# Not a test: run build/benchmarks/cost/bench_generate by hand (see its --help).
if(NOT TARGET ompl_deform_cost)
  return()
endif()
add_executable(bench_generate bench_generate.cpp)
target_link_libraries(bench_generate PRIVATE ompl_deform::cost Threads::Threads)

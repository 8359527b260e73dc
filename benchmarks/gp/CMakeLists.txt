# GP latency/accuracy benchmark against scikit-learn (python3-sklearn) on the same data.
if(TARGET ompl_deform_gp)
  add_executable(gp_benchmark GpBenchmark.cpp)
  target_link_libraries(gp_benchmark PRIVATE ompl_deform_gp Threads::Threads)
  target_include_directories(gp_benchmark PRIVATE ${PROJECT_SOURCE_DIR}/tests/gp)
  target_compile_definitions(gp_benchmark PRIVATE
    OMPL_DEFORM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
if(TARGET ompl_deform_gp)
  add_executable(gp_latency GpLatencyBenchmark.cpp)
  target_link_libraries(gp_latency PRIVATE ompl_deform_gp)
endif()

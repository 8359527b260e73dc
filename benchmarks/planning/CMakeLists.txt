# Planning benchmarks of thesis 6.1 (edge costing, query time against PRMstar, GP plan against
# the online-simulation plan). Not a test (no add_test): run build/benchmarks/planning/
# bench_planning by hand (see its --help).
if(NOT TARGET ompl_deform_planning)
  return()
endif()
add_executable(bench_planning bench_planning.cpp)
target_link_libraries(bench_planning PRIVATE ompl_deform::planning Threads::Threads)
target_compile_definitions(bench_planning PRIVATE OMPL_DEFORM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(path_cost_agreement path_cost_agreement.cpp)
target_link_libraries(path_cost_agreement PRIVATE ompl_deform::planning)
target_compile_definitions(path_cost_agreement PRIVATE
  OMPL_DEFORM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(bench_motion bench_motion.cpp)
target_link_libraries(bench_motion PRIVATE ompl_deform::planning)
target_compile_definitions(bench_motion PRIVATE OMPL_DEFORM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Grid-planning benchmark of thesis 6.5.3 (edge costing and query time on the corridor map,
# against plain A* on the same grid). Not a test: run build/benchmarks/navigation/bench_grid.
if(NOT TARGET ompl_deform_navigation)
  return()
endif()
add_executable(bench_grid bench_grid.cpp)
target_link_libraries(bench_grid PRIVATE ompl_deform::navigation)
target_include_directories(bench_grid PRIVATE ${PROJECT_SOURCE_DIR}/benchmarks)
target_compile_definitions(bench_grid PRIVATE OMPL_DEFORM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Beam classification of thesis 6.4.2 (Tables 6.1 and 6.2, leave-one-out over simulated
# traversals). Not a test: run build/benchmarks/navigation/bench_beam_classification.
add_executable(bench_beam_classification bench_beam_classification.cpp)
target_link_libraries(bench_beam_classification PRIVATE ompl_deform::navigation)
target_include_directories(bench_beam_classification PRIVATE ${PROJECT_SOURCE_DIR}/benchmarks)
target_compile_definitions(bench_beam_classification PRIVATE
  OMPL_DEFORM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Randomised closed-loop runs (issue 17, thesis 6.5.2): run
# build/benchmarks/navigation/bench_navigation_runs [SCENE] [RUNS] [SENSOR_MODEL].
add_executable(bench_navigation_runs bench_navigation_runs.cpp)
target_link_libraries(bench_navigation_runs PRIVATE ompl_deform::navigation)
target_compile_definitions(bench_navigation_runs
                           PRIVATE OMPL_DEFORM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Arm kinematics and Eq. 6.3 edge costing (thesis 6.2). Not a test: run
# build/benchmarks/arm/bench_arm.
if(NOT TARGET ompl_deform_arm)
  return()
endif()
add_executable(bench_arm bench_arm.cpp)
target_link_libraries(bench_arm PRIVATE ompl_deform::arm)
target_include_directories(bench_arm PRIVATE ${PROJECT_SOURCE_DIR}/benchmarks)
target_compile_definitions(bench_arm PRIVATE OMPL_DEFORM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The online simulation of arm edges against the GP edge cost, body points against accuracy:
# build/benchmarks/arm/bench_arm_simulation [EDGES] [SAMPLE].
add_executable(bench_arm_simulation bench_arm_simulation.cpp)
target_link_libraries(bench_arm_simulation PRIVATE ompl_deform::arm)
target_include_directories(bench_arm_simulation PRIVATE ${PROJECT_SOURCE_DIR}/benchmarks)
target_compile_definitions(bench_arm_simulation PRIVATE
  OMPL_DEFORM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The thesis-sized roadmap of the foam-mat scene: build/benchmarks/arm/bench_arm_roadmap.
add_executable(bench_arm_roadmap bench_arm_roadmap.cpp)
target_link_libraries(bench_arm_roadmap PRIVATE ompl_deform::arm)
target_include_directories(bench_arm_roadmap PRIVATE ${PROJECT_SOURCE_DIR}/benchmarks)
target_compile_definitions(bench_arm_roadmap PRIVATE
  OMPL_DEFORM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Data-set generation throughput (trajectories simulated per second, thesis Table 5.1).
# Not a test: run build/benchmarks/cost/bench_generate by hand (see its --help).
if(NOT TARGET ompl_deform_cost)
  return()
endif()
add_executable(bench_generate bench_generate.cpp)
target_link_libraries(bench_generate PRIVATE ompl_deform::cost Threads::Threads)

# Roughness of an object's cost over the trajectory (noise floor of any regression, issue #4).
add_executable(cost_roughness cost_roughness.cpp)
target_link_libraries(cost_roughness PRIVATE ompl_deform::cost)

# A thin object hit edge-on: cost and slab thickness against the angle (issue #4's curtain).
add_executable(contact_edge_on contact_edge_on.cpp)
target_link_libraries(contact_edge_on PRIVATE ompl_deform::cost)

# Contact trajectories against Bullet's deformable solver (issue #3). Not a test: run
# build/benchmarks/cost/bench_contact_vs_bullet by hand (see its --help). Built only when
# Bullet is found.
find_package(Bullet QUIET)  # CMake's FindBullet: the default (single-precision) libraries
if(NOT BULLET_FOUND)
  message(STATUS "Bullet not found: bench_contact_vs_bullet is not built")
  return()
endif()
add_executable(bench_contact_vs_bullet bench_contact_vs_bullet.cpp)
# Bullet headers trip -Wmaybe-uninitialized after inlining, even as system headers.
target_compile_options(bench_contact_vs_bullet PRIVATE -Wno-maybe-uninitialized)
target_include_directories(bench_contact_vs_bullet SYSTEM PRIVATE ${BULLET_INCLUDE_DIRS})
target_link_libraries(bench_contact_vs_bullet PRIVATE ompl_deform::cost ${BULLET_LIBRARIES})

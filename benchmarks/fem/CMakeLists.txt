# FEM step-throughput benchmark against Bullet's deformable solver. Not a test (no add_test):
# run it by hand, see the README. Built only when Bullet is found.
find_package(Bullet QUIET)  # CMake's FindBullet: the default (single-precision) libraries
if(NOT BULLET_FOUND)
  message(STATUS "Bullet not found: FEM benchmark bench_fem_vs_bullet is not built")
  return()
endif()

add_executable(bench_fem_vs_bullet bench_fem_vs_bullet.cpp)
# Bullet headers trip -Wmaybe-uninitialized after inlining, even as system headers.
target_compile_options(bench_fem_vs_bullet PRIVATE -Wno-maybe-uninitialized)
target_include_directories(bench_fem_vs_bullet SYSTEM PRIVATE ${BULLET_INCLUDE_DIRS})
target_link_libraries(bench_fem_vs_bullet PRIVATE ompl_deform::fem ${BULLET_LIBRARIES})

# Debian also ships double-precision Bullet (lib*-float64, BT_USE_DOUBLE_PRECISION): the same
# benchmark against it, since our solver works in double.
set(_bullet_f64_libs)
foreach(lib BulletSoftBody BulletDynamics BulletCollision LinearMath)
  find_library(OMPL_DEFORM_${lib}_F64 NAMES ${lib}-float64)
  if(OMPL_DEFORM_${lib}_F64)
    list(APPEND _bullet_f64_libs ${OMPL_DEFORM_${lib}_F64})
  endif()
endforeach()
list(LENGTH _bullet_f64_libs _n)
if(_n EQUAL 4)
  add_executable(bench_fem_vs_bullet_f64 bench_fem_vs_bullet.cpp)
  target_compile_options(bench_fem_vs_bullet_f64 PRIVATE -Wno-maybe-uninitialized)
  target_compile_definitions(bench_fem_vs_bullet_f64 PRIVATE BT_USE_DOUBLE_PRECISION)
  target_include_directories(bench_fem_vs_bullet_f64 SYSTEM PRIVATE ${BULLET_INCLUDE_DIRS})
  target_link_libraries(bench_fem_vs_bullet_f64 PRIVATE ompl_deform::fem ${_bullet_f64_libs})
endif()

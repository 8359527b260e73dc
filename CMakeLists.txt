cmake_minimum_required(VERSION 3.16)
project(ompl_deform VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(BUILD_SHARED_LIBS "Build shared libraries (OFF: static archives)" ON)
option(OMPL_DEFORM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(OMPL_DEFORM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(OMPL_DEFORM_BUILD_BENCHMARKS "Build peer benchmarks (needs Bullet)" ON)
option(OMPL_DEFORM_FEM_ONLY "Build only the FEM library, its CLI-free tests (sanitizer runs)" OFF)
option(OMPL_DEFORM_BUILD_FUZZERS
  "Build the libFuzzer targets in fuzz/ (Clang only; implies OMPL_DEFORM_SANITIZE)" OFF)
option(OMPL_DEFORM_FUZZ_COVERAGE
  "With OMPL_DEFORM_BUILD_FUZZERS: libFuzzer coverage in every library (long fuzzing runs); \
OFF instruments only the fuzz targets' own files (a quicker build for short runs)" ON)
option(OMPL_DEFORM_TSAN "Build with ThreadSanitizer (not with OMPL_DEFORM_SANITIZE)" OFF)
option(OMPL_DEFORM_PCH "Precompile the heavy headers of each library and test folder (faster \
clean builds; off by default, as it hides missing includes)" OFF)
option(OMPL_DEFORM_BUILD_ROS
  "Build plugins/ (pluginlib plugins, planner allocator, ROS 1 node) when ROS is found" ON)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)
if(OMPL_DEFORM_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "OMPL_DEFORM_BUILD_FUZZERS needs Clang (libFuzzer), e.g. "
      "-DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  # Coverage instrumentation for libFuzzer in every library; tests link without libFuzzer.
  if(OMPL_DEFORM_FUZZ_COVERAGE)
    add_compile_options(-fsanitize=fuzzer-no-link)
  endif()
  set(OMPL_DEFORM_SANITIZE ON)
endif()
if(OMPL_DEFORM_SANITIZE AND OMPL_DEFORM_TSAN)
  message(FATAL_ERROR "OMPL_DEFORM_TSAN cannot be combined with ASan (OMPL_DEFORM_SANITIZE)")
endif()
# UBSan checks left out of OMPL_DEFORM_SANITIZE builds: instrumenting every access through a
# pointer keeps Eigen's small fixed-size kernels from being inlined (the FEM tests run 2x slower
# with these four than without them, 5x slower than ASan alone), and ASan already reports null
# and out-of-bounds accesses. Empty: every check of -fsanitize=undefined.
set(OMPL_DEFORM_UBSAN_SKIP "alignment,null,object-size,vptr" CACHE STRING
  "UndefinedBehaviorSanitizer checks not instrumented (-fno-sanitize=...)")
if(OMPL_DEFORM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  if(OMPL_DEFORM_UBSAN_SKIP)
    add_compile_options(-fno-sanitize=${OMPL_DEFORM_UBSAN_SKIP})
  endif()
  add_link_options(-fsanitize=address,undefined)
endif()
if(OMPL_DEFORM_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

include(GNUInstallDirs)
# Installed programs find the installed libraries relative to themselves (relocatable prefix).
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(OmplDeformModule)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)

# Libraries, lowest first; each module's CMakeLists defines ompl_deform_<module>.
add_subdirectory(src/ompl_deform/util)
add_subdirectory(src/ompl_deform/fem)
if(NOT OMPL_DEFORM_FEM_ONLY)
  foreach(module dataset estimation cost gp planning arm navigation cli)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/ompl_deform/${module}/CMakeLists.txt)
      add_subdirectory(src/ompl_deform/${module})
    endif()
  endforeach()
endif()

if(OMPL_DEFORM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(OMPL_DEFORM_BUILD_ROS AND NOT OMPL_DEFORM_FEM_ONLY)
  add_subdirectory(plugins)
endif()
if(OMPL_DEFORM_BUILD_BENCHMARKS AND NOT OMPL_DEFORM_FEM_ONLY)
  add_subdirectory(benchmarks)
endif()
if(OMPL_DEFORM_BUILD_FUZZERS AND NOT OMPL_DEFORM_FEM_ONLY)
  add_subdirectory(fuzz)
endif()

# Package export: find_package(ompl_deform [COMPONENTS <module>...]) gives
# ompl_deform::<module> targets (cmake/ompl_deformConfig.cmake.in).
include(CMakePackageConfigHelpers)
get_property(OMPL_DEFORM_BUILT_MODULES GLOBAL PROPERTY OMPL_DEFORM_MODULES)
if(BUILD_SHARED_LIBS)
  set(OMPL_DEFORM_STATIC FALSE)
else()
  set(OMPL_DEFORM_STATIC TRUE)
endif()
configure_package_config_file(cmake/ompl_deformConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/ompl_deformConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ompl_deform)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/ompl_deformConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ompl_deformConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/ompl_deformConfigVersion.cmake cmake/OmplTarget.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ompl_deform)

# pkg-config: ompl_deform.pc links every built module.
set(OMPL_DEFORM_PC_LIBS "")
foreach(module ${OMPL_DEFORM_BUILT_MODULES})
  string(PREPEND OMPL_DEFORM_PC_LIBS "-lompl_deform_${module} ")
endforeach()
configure_file(cmake/ompl_deform.pc.in ${CMAKE_CURRENT_BINARY_DIR}/ompl_deform.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ompl_deform.pc
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# Data a user runs the installed tool on: models, example scenes, FEM scenes and benchmark
# configs, in the layout the scene files' relative paths expect.
install(DIRECTORY demos/models demos/scenes demos/fem
  DESTINATION ${CMAKE_INSTALL_DATADIR}/ompl_deform/demos)
install(DIRECTORY benchmarks/configs DESTINATION ${CMAKE_INSTALL_DATADIR}/ompl_deform/benchmarks)
install(FILES LICENSE README.md DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/ompl_deform)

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

option(OMPL_DEFORM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(OMPL_DEFORM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(OMPL_DEFORM_BUILD_BENCHMARKS "Build peer benchmarks (needs Bullet)" ON)
option(OMPL_DEFORM_FEM_ONLY "Build only the FEM library, its CLI-free tests (sanitizer runs)" OFF)
option(OMPL_DEFORM_BUILD_FUZZERS
  "Build the libFuzzer targets in fuzz/ (Clang only; implies OMPL_DEFORM_SANITIZE)" OFF)
option(OMPL_DEFORM_TSAN "Build with ThreadSanitizer (not with OMPL_DEFORM_SANITIZE)" OFF)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)
if(OMPL_DEFORM_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "OMPL_DEFORM_BUILD_FUZZERS needs Clang (libFuzzer), e.g. "
      "-DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  # Coverage instrumentation for libFuzzer in every library; tests link without libFuzzer.
  add_compile_options(-fsanitize=fuzzer-no-link)
  set(OMPL_DEFORM_SANITIZE ON)
endif()
if(OMPL_DEFORM_SANITIZE AND OMPL_DEFORM_TSAN)
  message(FATAL_ERROR "OMPL_DEFORM_TSAN cannot be combined with ASan (OMPL_DEFORM_SANITIZE)")
endif()
if(OMPL_DEFORM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
if(OMPL_DEFORM_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(OmplDeformModule)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)

# Libraries, lowest first; each module's CMakeLists defines ompl_deform_<module>.
add_subdirectory(src/ompl_deform/io)
add_subdirectory(src/ompl_deform/fem)
if(NOT OMPL_DEFORM_FEM_ONLY)
  foreach(module cost gp planning navigation cli)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/ompl_deform/${module}/CMakeLists.txt)
      add_subdirectory(src/ompl_deform/${module})
    endif()
  endforeach()
endif()

if(OMPL_DEFORM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(OMPL_DEFORM_BUILD_BENCHMARKS AND NOT OMPL_DEFORM_FEM_ONLY)
  add_subdirectory(benchmarks)
endif()
if(OMPL_DEFORM_BUILD_FUZZERS AND NOT OMPL_DEFORM_FEM_ONLY)
  add_subdirectory(fuzz)
endif()

# Package export: find_package(ompl_deform) gives ompl_deform::<module> targets.
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/ompl_deformConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/ompl_deformConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ompl_deform)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/ompl_deformConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(EXPORT ompl_deformTargets NAMESPACE ompl_deform::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ompl_deform)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ompl_deformConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/ompl_deformConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ompl_deform)

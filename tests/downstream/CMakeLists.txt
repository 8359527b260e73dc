# A separate project that uses the installed ompl_deform package, as a library user would.
cmake_minimum_required(VERSION 3.16)
project(ompl_deform_downstream LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(ompl_deform REQUIRED)
add_executable(downstream_fem main.cpp)
target_link_libraries(downstream_fem PRIVATE ompl_deform::fem)
# Planning: plain OMPL SimpleSetup with our checker, objective and DeformationPRMstar (run with
# the path of demos/models/curtain_2d.gpm).
add_executable(downstream_plan plan_main.cpp)
target_link_libraries(downstream_plan PRIVATE ompl_deform::planning)

# Every installed header compiles on its own against the installed package (so none includes
# a header that is not installed), each in its own translation unit.
get_filename_component(prefix "${ompl_deform_DIR}/../../.." ABSOLUTE)
file(GLOB_RECURSE headers RELATIVE ${prefix}/include ${prefix}/include/ompl_deform/*.h)
set(header_sources)
foreach(h ${headers})
  string(MAKE_C_IDENTIFIER ${h} id)
  set(src ${CMAKE_CURRENT_BINARY_DIR}/headers/${id}.cpp)
  file(WRITE ${src}.in "#include <${h}>\n")
  configure_file(${src}.in ${src} COPYONLY)
  list(APPEND header_sources ${src})
endforeach()
add_library(downstream_headers OBJECT ${header_sources})
foreach(module util fem dataset cost gp estimation planning)
  if(TARGET ompl_deform::${module})
    target_link_libraries(downstream_headers PRIVATE ompl_deform::${module})
  endif()
endforeach()

# The exported targets name their dependencies as targets, not as absolute paths.
file(GLOB target_files ${ompl_deform_DIR}/ompl_deform_*Targets.cmake)
foreach(f ${target_files})
  file(STRINGS ${f} lines REGEX "INTERFACE_(LINK_LIBRARIES|INCLUDE_DIRECTORIES)")
  foreach(line ${lines})
    string(REPLACE "\${_IMPORT_PREFIX}" "" line "${line}")
    if(line MATCHES "\"[^\"]*(^|;)/")
      message(FATAL_ERROR "${f}: an absolute path in an exported target: ${line}")
    endif()
  endforeach()
endforeach()

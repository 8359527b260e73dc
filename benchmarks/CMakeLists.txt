if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/gp/CMakeLists.txt)
  add_subdirectory(gp)
endif()

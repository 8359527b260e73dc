find_package(nlohmann_json REQUIRED)
# The data-set file type is its own small library so that gp can read data sets without fem.
ompl_deform_add_module(dataset SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/DataSet.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/AtomicFile.cpp
  DEPS ompl_deform_io Eigen3::Eigen nlohmann_json::nlohmann_json)
file(GLOB cost_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM cost_sources ${CMAKE_CURRENT_SOURCE_DIR}/DataSet.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/AtomicFile.cpp)
if(cost_sources)
  ompl_deform_add_module(cost SOURCES ${cost_sources}
    DEPS ompl_deform_fem ompl_deform_dataset Threads::Threads)
endif()

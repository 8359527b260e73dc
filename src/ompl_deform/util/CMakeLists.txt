# Shared bottom pieces (path checks, atomic writing, checksums, strict number and YAML reading):
# the standard library and, privately, yaml-cpp. The checksum, number and YAML readers are
# internal (not installed): modules that use YamlReader link yaml-cpp themselves.
find_package(yaml-cpp REQUIRED)
ompl_deform_add_module(util INTERNAL Checksum.h CsvLine.h NumberParser.h YamlReader.h)
target_link_libraries(ompl_deform_util PRIVATE yaml-cpp)
# One source of the version: project(VERSION) in the top-level CMakeLists.txt.
configure_file(Version.h.in ${PROJECT_BINARY_DIR}/src/ompl_deform/util/Version.h @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/src/ompl_deform/util/Version.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ompl_deform/util)

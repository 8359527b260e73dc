# Shared bottom pieces (path checks, atomic writing, checksums, strict number and YAML reading):
# the standard library and yaml-cpp only.
find_package(yaml-cpp REQUIRED)
ompl_deform_add_module(util DEPS yaml-cpp)

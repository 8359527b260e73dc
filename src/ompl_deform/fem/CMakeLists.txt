# The FEM simulator: Eigen and the io path checks only, no OMPL, no Bullet; yaml-cpp (private)
# reads the FEM scene format (SimulationScene).
find_package(yaml-cpp REQUIRED)
ompl_deform_add_module(fem DEPS ompl_deform_io Eigen3::Eigen)
target_link_libraries(ompl_deform_fem PRIVATE yaml-cpp)

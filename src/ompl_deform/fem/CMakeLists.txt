# The FEM simulator: Eigen and the util pieces only, no OMPL, no Bullet; yaml-cpp (private)
# reads the FEM scene format (SimulationScene).
find_package(yaml-cpp REQUIRED)
ompl_deform_add_module(fem DEPS ompl_deform_util Eigen3::Eigen INTERNAL LineReader.h
  PCH <Eigen/Dense> <Eigen/Sparse> <vector> <string>)
target_link_libraries(ompl_deform_fem PRIVATE yaml-cpp)

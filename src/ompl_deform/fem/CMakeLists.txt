# The FEM simulator: Eigen and the util pieces only, no OMPL, no Bullet.
ompl_deform_add_module(fem DEPS ompl_deform_util Eigen3::Eigen INTERNAL LineReader.h
  PCH <Eigen/Dense> <Eigen/Sparse> <vector> <string>)

# The FEM simulator: Eigen and the io path checks only, no OMPL, no Bullet.
ompl_deform_add_module(fem DEPS ompl_deform_io Eigen3::Eigen)

# The FEM simulator: Eigen only, no other ompl_deform module, no OMPL, no Bullet.
ompl_deform_add_module(fem DEPS Eigen3::Eigen)

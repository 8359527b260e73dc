# Gaussian-process deformation cost functions (thesis 5.3-5.5). Depends only on Eigen,
# nanoflann (k-d tree), LBFGS++ (optimiser), nlohmann json and the data-set library.
find_package(nlohmann_json REQUIRED)
ompl_deform_add_module(gp DEPS ompl_deform_dataset Eigen3::Eigen nlohmann_json::nlohmann_json
  Threads::Threads)

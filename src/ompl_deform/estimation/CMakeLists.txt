# Elasticity estimation from probing observations (thesis 4.1.3, 4.2): Trimmed ICP, the
# surface error of Eq. 4.5, Rprop per sample and a joint Levenberg-Marquardt estimate; readers
# of real observations (point clouds, 16-bit depth PNGs via libpng, probing CSV files).
find_package(nanoflann REQUIRED)
find_package(PNG REQUIRED)
find_package(yaml-cpp REQUIRED)
ompl_deform_add_module(estimation DEPS ompl_deform_fem Eigen3::Eigen)
target_link_libraries(ompl_deform_estimation PRIVATE nanoflann::nanoflann PNG::PNG yaml-cpp)

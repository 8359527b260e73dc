# The data-set file (rows, header, reading, writing): util, Eigen and nlohmann json only, so
# that gp reads data sets without fem or cost.
find_package(nlohmann_json REQUIRED)
ompl_deform_add_module(dataset DEPS ompl_deform_util Eigen3::Eigen nlohmann_json::nlohmann_json)

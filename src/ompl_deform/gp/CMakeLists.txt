# Gaussian-process deformation cost functions (thesis 5.3-5.5). Depends only on Eigen,
# LBFGS++ (optimiser), nlohmann json and the data-set library; the k-d tree is our own
# (NeighborIndex.cpp says why).
find_package(nlohmann_json REQUIRED)
ompl_deform_add_module(gp DEPS ompl_deform_dataset Eigen3::Eigen nlohmann_json::nlohmann_json
  Threads::Threads INTERNAL FastMath.h PCH <Eigen/Dense> <vector> <string>)
# The branch-free asin and the small Cholesky vectorise only when sqrt needs no errno path and
# both sides of a select may be computed; neither flag changes a result (no reassociation).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  # Its own flags differ from the module's precompiled header: compile it without.
  set_source_files_properties(FastMath.cpp PROPERTIES COMPILE_OPTIONS
    "-fno-math-errno;-fno-trapping-math" SKIP_PRECOMPILE_HEADERS ON)
endif()

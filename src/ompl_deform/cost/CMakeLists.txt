# Robot-object contact simulation, trajectory parametrisation and data-set generation.
ompl_deform_add_module(cost DEPS ompl_deform_fem ompl_deform_dataset Threads::Threads
  INTERNAL SpatialHash.h PoseTrack.h PCH <Eigen/Dense> <vector> <string>)

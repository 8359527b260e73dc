ompl_deform_add_test(test_fem fem test_bad_input.cpp test_block_ldlt.cpp test_corotation.cpp
  test_dynamics.cpp test_elastica.cpp test_mesh_io.cpp test_output_files.cpp test_statics.cpp
  test_verlet_stability.cpp test_voxel_mesher.cpp test_simulation_scene.cpp)

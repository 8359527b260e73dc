ompl_deform_add_test(test_gp gp test_cost_model.cpp test_exact_gp.cpp
  test_fast_math.cpp test_file_format.cpp test_kernel.cpp test_neighbour_index.cpp
  test_project_data_accuracy.cpp test_target_transform.cpp test_trajectory_features.cpp)
# `ompl-deform train` / `evaluate` with the log target on the shipped curtain data set.
if(TARGET ompl-deform)
  set(gp_cli_data ${PROJECT_SOURCE_DIR}/demos/models/curtain_2d.ds)
  add_test(NAME gp_cli_train_target_log
    COMMAND $<TARGET_FILE:ompl-deform> train --data ${gp_cli_data}
      --out ${CMAKE_CURRENT_BINARY_DIR}/curtain_log.gpm --target log --max-train 200 --restarts 1
      --quiet)
  set_tests_properties(gp_cli_train_target_log PROPERTIES LABELS "gp;cli" TIMEOUT 120
    PASS_REGULAR_EXPRESSION "target     log: z = log\\(1 \\+ y / c\\), c = [0-9.e+-]+, back-transform median")
  add_test(NAME gp_cli_train_target_idw_error
    COMMAND $<TARGET_FILE:ompl-deform> train --data ${gp_cli_data}
      --out ${CMAKE_CURRENT_BINARY_DIR}/curtain_idw.gpm --target log --strategy idw)
  set_tests_properties(gp_cli_train_target_idw_error PROPERTIES LABELS "gp;cli"
    PASS_REGULAR_EXPRESSION "option 'target' = 'log' applies to the GP strategies")
  add_test(NAME gp_cli_train_help COMMAND $<TARGET_FILE:ompl-deform> train --help)
  set_tests_properties(gp_cli_train_help PROPERTIES LABELS "gp;cli"
    PASS_REGULAR_EXPRESSION "--target.*--target-scale.*--back-transform.*--features")
  # Kernel features: auto gives chord on 3D data; idw refuses chord.
  set(gp_cli_data3 ${PROJECT_SOURCE_DIR}/demos/models/foam_cube_3d.ds)
  add_test(NAME gp_cli_train_features_auto_3d
    COMMAND $<TARGET_FILE:ompl-deform> train --data ${gp_cli_data3}
      --out ${CMAKE_CURRENT_BINARY_DIR}/foam_chord.gpm --max-train 200 --restarts 1 --quiet)
  set_tests_properties(gp_cli_train_features_auto_3d PROPERTIES LABELS "gp;cli" TIMEOUT 120
    PASS_REGULAR_EXPRESSION "features   chord")
  add_test(NAME gp_cli_train_features_idw_error
    COMMAND $<TARGET_FILE:ompl-deform> train --data ${gp_cli_data3}
      --out ${CMAKE_CURRENT_BINARY_DIR}/foam_idw.gpm --strategy idw --features chord)
  set_tests_properties(gp_cli_train_features_idw_error PROPERTIES LABELS "gp;cli" TIMEOUT 60
    PASS_REGULAR_EXPRESSION "option 'features' = 'chord' does not apply to idw")
  add_test(NAME gp_cli_evaluate_target_log
    COMMAND $<TARGET_FILE:ompl-deform> evaluate --data ${gp_cli_data} --folds 2 --kernels nn
      --strategies gpd,idw --max-train 200 --max-test 50 --restarts 1 --target log
      --back-transform mean)
  set_tests_properties(gp_cli_evaluate_target_log PROPERTIES LABELS "gp;cli" TIMEOUT 120
    PASS_REGULAR_EXPRESSION "GP target log \\(mean\\).*GPD-NN")
  add_test(NAME gp_cli_evaluate_split_row
    COMMAND $<TARGET_FILE:ompl-deform> evaluate --data ${gp_cli_data} --folds 2 --kernels nn
      --strategies idw --max-test 50 --split row)
  set_tests_properties(gp_cli_evaluate_split_row PROPERTIES LABELS "gp;cli" TIMEOUT 120
    PASS_REGULAR_EXPRESSION "2-fold cross-validation by row.*IDW")
  add_test(NAME gp_cli_evaluate_predictions
    COMMAND $<TARGET_FILE:ompl-deform> evaluate --data ${gp_cli_data} --folds 2 --kernels nn
      --strategies gpd,idw --max-train 200 --max-test 50 --restarts 1
      --predictions ${CMAKE_CURRENT_BINARY_DIR}/curtain_predictions.csv)
  set_tests_properties(gp_cli_evaluate_predictions PROPERTIES LABELS "gp;cli" TIMEOUT 120
    PASS_REGULAR_EXPRESSION "error budget.*GPD-NN +top 1%.*of the error.*wrote .*curtain_predictions.csv \\(per-row predictions\\)")
  add_test(NAME gp_cli_evaluate_split_unknown
    COMMAND $<TARGET_FILE:ompl-deform> evaluate --data ${gp_cli_data} --split rows)
  set_tests_properties(gp_cli_evaluate_split_unknown PROPERTIES LABELS "gp;cli" TIMEOUT 60
    PASS_REGULAR_EXPRESSION "--split: rows not in \\{trajectory,row\\}")
endif()

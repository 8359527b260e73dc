ompl_deform_add_test(test_gp gp test_cost_model.cpp test_exact_gp.cpp
  test_fast_math.cpp test_file_format.cpp test_kernel.cpp test_neighbor_index.cpp
  test_project_data_accuracy.cpp test_target_transform.cpp test_trajectory_features.cpp
  test_cross_validation.cpp test_prediction_file.cpp)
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
  # evaluate says which rows it scores; folds outside [2, trajectories] exit 1 naming --folds.
  add_test(NAME gp_cli_evaluate_scored_rows
    COMMAND $<TARGET_FILE:ompl-deform> evaluate --data ${gp_cli_data} --folds 2 --kernels nn
      --strategies idw --max-test 20)
  set_tests_properties(gp_cli_evaluate_scored_rows PROPERTIES LABELS "gp;cli" TIMEOUT 120
    PASS_REGULAR_EXPRESSION "scored rows: the [0-9]+ of [0-9]+ rows with non-zero cost")
  foreach(case "zero|0|--folds: 0 folds: cross-validation needs at least 2"
               "negative|-3|--folds: -3 folds: cross-validation needs at least 2"
               "too_many|100000|--folds: 100000 folds but .*curtain_2d.ds has only [0-9]+ trajectories")
    string(REPLACE "|" ";" parts "${case}")
    list(GET parts 0 name)
    list(GET parts 1 folds)
    list(GET parts 2 regex)
    add_test(NAME gp_cli_evaluate_folds_${name}
      COMMAND sh -c "\"$0\" evaluate --data \"$1\" --folds $2 --strategies idw 2>&1; echo exit=$?"
        $<TARGET_FILE:ompl-deform> ${gp_cli_data} ${folds})
    set_tests_properties(gp_cli_evaluate_folds_${name} PROPERTIES LABELS "gp;cli" TIMEOUT 60
      PASS_REGULAR_EXPRESSION "${regex}.*exit=1")
  endforeach()
  # train and evaluate share their defaults, and the help shows them.
  foreach(cmd train evaluate)
    add_test(NAME gp_cli_${cmd}_help_defaults COMMAND $<TARGET_FILE:ompl-deform> ${cmd} --help)
    set_tests_properties(gp_cli_${cmd}_help_defaults PROPERTIES LABELS "gp;cli"
      PASS_REGULAR_EXPRESSION "--max-train INT=1000 .*--max-full INT=3000 .*--restarts INT=3 .*--min-noise FLOAT:[^\n]*=0.1")
  endforeach()
endif()

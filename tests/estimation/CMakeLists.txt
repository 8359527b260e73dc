ompl_deform_add_test(test_estimation estimation test_acquisition.cpp test_depth_camera.cpp test_estimate.cpp
  test_files.cpp test_icp.cpp test_leave_one_out.cpp test_model.cpp test_observation_files.cpp
  test_point_cloud_file.cpp
  test_probing.cpp)
# `ompl-deform estimate` end to end: synthetic samples -> material file and SVG; a bad
# samples file fails naming its record and writes nothing; --help.
if(TARGET ompl-deform)
  add_test(NAME cli_estimate
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:ompl-deform>
      -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_estimate -P ${CMAKE_CURRENT_SOURCE_DIR}/EstimateCli.cmake)
  set_tests_properties(cli_estimate PROPERTIES LABELS "estimation;cli" TIMEOUT 300)
endif()
# `ompl-deform acquire` end to end: simulated scans -> tet mesh within 5 % of the volume; the
# written scans read back; a broken camera file fails naming its line and writes nothing.
if(TARGET ompl-deform)
  add_test(NAME cli_acquire
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:ompl-deform>
      -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_acquire -P ${CMAKE_CURRENT_SOURCE_DIR}/AcquireCli.cmake)
  set_tests_properties(cli_acquire PROPERTIES LABELS "estimation;cli" TIMEOUT 300)
endif()

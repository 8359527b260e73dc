# Tests that run the built ompl-deform binary.
if(NOT TARGET ompl-deform)
  return()
endif()
# ProgressBar is compiled into the test directly (the CLI has no library).
ompl_deform_add_test(test_cli_progress cli test_progress_bar.cpp
  ${PROJECT_SOURCE_DIR}/src/ompl_deform/cli/ProgressBar.cpp)
# The arm outputs of plan (compiled in directly, like ProgressBar).
ompl_deform_add_test(test_cli_arm_outputs arm test_arm_outputs.cpp
  ${PROJECT_SOURCE_DIR}/src/ompl_deform/cli/ArmTrajectoryVtk.cpp
  ${PROJECT_SOURCE_DIR}/src/ompl_deform/cli/ArmPicture.cpp)
if(TARGET test_cli_arm_outputs)
  target_link_libraries(test_cli_arm_outputs PRIVATE ompl_deform::cost)
endif()
# ompl-deform predict against gp::CostModel::predict (the binary is run as a user runs it).
ompl_deform_add_test(test_cli_predict gp test_cli_predict.cpp)
if(TARGET test_cli_predict)  # not in ThreadSanitizer builds
  target_compile_definitions(test_cli_predict PRIVATE
    OMPL_DEFORM_EXE="$<TARGET_FILE:ompl-deform>")
  add_dependencies(test_cli_predict ompl-deform)
endif()
set(gen_script ${CMAKE_CURRENT_SOURCE_DIR}/GenerateIdentity.cmake)
# Serial, --threads 2, --shard 0/2 + 1/2 + --merge, and a killed-then-resumed run: identical files.
add_test(NAME cli_generate_identity
  COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:ompl-deform>
    -DWORK=${CMAKE_CURRENT_BINARY_DIR}/generate_identity -DMODE=local -P ${gen_script})
set_tests_properties(cli_generate_identity PROPERTIES LABELS cli TIMEOUT 300)
# mpirun -np 2 writes the same file (only when ompl-deform was built with MPI).
find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND AND MPIEXEC_EXECUTABLE)
  add_test(NAME cli_generate_mpi
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:ompl-deform>
      -DWORK=${CMAKE_CURRENT_BINARY_DIR}/generate_mpi -DMODE=mpi
      -DMPIEXEC=${MPIEXEC_EXECUTABLE} -P ${gen_script})
  # OpenMPI's plugins allocate at MPI_Init and are unloaded before exit, so LeakSanitizer can
  # neither free nor name them: leak checking is off for this test only (ASan stays on).
  set_tests_properties(cli_generate_mpi PROPERTIES LABELS "cli;mpi" TIMEOUT 300
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
endif()
# Errors name the offending option.
foreach(case
    "dim|--dim|--object;foam_cube;--dim;4;--count;2;--seed;1;--out;x.ds"
    "count|--count|--object;foam_cube;--dim;3;--count;0;--seed;1;--out;x.ds"
    "seed|--seed|--object;foam_cube;--dim;3;--count;2;--out;x.ds"
    "shard|--shard|--object;foam_cube;--dim;3;--count;2;--seed;1;--out;x.ds;--shard;2/2"
    "object|--object|--object;no_such_thing;--dim;3;--count;2;--seed;1;--out;x.ds"
    "robot|--robot|--object;foam_cube;--dim;3;--count;2;--seed;1;--out;x.ds;--robot;cone:1")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 name)
  list(GET parts 1 regex)
  list(SUBLIST parts 2 -1 args)
  add_test(NAME cli_generate_error_${name} COMMAND $<TARGET_FILE:ompl-deform> generate ${args}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(cli_generate_error_${name} PROPERTIES LABELS cli
    PASS_REGULAR_EXPRESSION "error: ${regex}")
endforeach()
add_test(NAME cli_generate_help COMMAND $<TARGET_FILE:ompl-deform> generate --help)
set_tests_properties(cli_generate_help PROPERTIES LABELS cli
  PASS_REGULAR_EXPRESSION "--shard.*--merge")
# ompl-deform simulate: the cantilever demo against beam theory P L^3 / (3 E I) = 0.040 m (the
# 40x4x4 linear-tet mesh is ~12 % stiff, so 0.035-0.041 m), and scene errors naming the field.
add_test(NAME cli_simulate_cantilever
  COMMAND $<TARGET_FILE:ompl-deform> simulate ${PROJECT_SOURCE_DIR}/demos/fem/cantilever_static.yaml
    --out ${CMAKE_CURRENT_BINARY_DIR}/cantilever.vtu)
set_tests_properties(cli_simulate_cantilever PROPERTIES LABELS cli
  PASS_REGULAR_EXPRESSION "max displacement: 0\\.0(3[5-9]|40|41)")
# bad_cells: crashed fuzz/fuzz_fem_scene (1e10 cells were cast to int: undefined behaviour).
foreach(case "bad_key|bad_key.yaml:4: unknown key 'material.young'"
             "bad_poisson|poisson_ratio = 0.5 is invalid"
             "unconstrained|unconstrained.yaml:1: static solve: the problem is unconstrained"
             "bad_cells|bad_cells.yaml:3: .*mesh.box.cells")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 name)
  list(GET parts 1 regex)
  add_test(NAME cli_simulate_error_${name}
    COMMAND $<TARGET_FILE:ompl-deform> simulate ${PROJECT_SOURCE_DIR}/tests/data/cli/${name}.yaml
      --out ${CMAKE_CURRENT_BINARY_DIR}/${name}.vtu)
  set_tests_properties(cli_simulate_error_${name} PROPERTIES LABELS cli
    PASS_REGULAR_EXPRESSION "${regex}")
endforeach()
# Scene errors that used to be accepted (or exit 105): exit status 1, file:line and the field.
set(sim_error_script ${CMAKE_CURRENT_SOURCE_DIR}/SimulateError.cmake)
foreach(case
    "cells_fraction|sim_cells_fraction.yaml:2: 'mesh.box.cells' must be an integer in \\[1, 10000\\]"
    "box_and_file|sim_box_and_file.yaml:2: mesh takes only one of 'box', 'file' or 'object'"
    "duplicate_key|sim_duplicate_key.yaml:5: key 'material.youngs_modulus' is given twice"
    "negative_frames|sim_negative_frames.yaml:9: 'solve.frames' must be an integer in \\[0, 1000000000\\]"
    "fixed_none|sim_fixed_none.yaml:5: fixed\\[\\] selects no node"
    "too_many_steps|sim_too_many_steps.yaml:9: solve.duration / solve.time_step = 2.2e\\+09 steps is more than the limit"
    "verlet_unstable|sim_verlet_unstable.yaml:13: dynamic settings: time_step = 0.01 s exceeds the Verlet stability limit"
    "too_many_cells|sim_too_many_cells.yaml:2: 'mesh.box.cells' gives more than 1e7 cells"
    "missing_file|no_such_scene.yaml: cannot open scene file \\(no such file\\)")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 name)
  list(GET parts 1 regex)
  string(REGEX REPLACE ":.*" "" scene_file "${regex}")
  add_test(NAME cli_simulate_error_${name}
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:ompl-deform>
      -DSCENE=${PROJECT_SOURCE_DIR}/tests/data/cli/${scene_file}
      -DOUT=${CMAKE_CURRENT_BINARY_DIR}/sim_${name}.vtu "-DREGEX=${regex}" -P ${sim_error_script})
  set_tests_properties(cli_simulate_error_${name} PROPERTIES LABELS cli)
endforeach()
# solve.solver_tolerance reaches the static solve: 1e-2 stops Newton after two iterations
# (the default 1e-9 needs four on this mesh).
add_test(NAME cli_simulate_static_tolerance
  COMMAND $<TARGET_FILE:ompl-deform> simulate ${PROJECT_SOURCE_DIR}/tests/data/cli/sim_static_tolerance.yaml
    --out ${CMAKE_CURRENT_BINARY_DIR}/sim_static_tolerance.vtu)
set_tests_properties(cli_simulate_static_tolerance PROPERTIES LABELS cli
  PASS_REGULAR_EXPRESSION "static solve: 2 iteration\\(s\\), relative residual 0\\.00[0-9]+ \\(tolerance 0\\.01\\)")
# Binary VTK output: raw appended data.
add_test(NAME cli_simulate_binary_vtk
  COMMAND $<TARGET_FILE:ompl-deform> simulate ${PROJECT_SOURCE_DIR}/demos/fem/cantilever_static.yaml
    --vtk-format binary --out ${CMAKE_CURRENT_BINARY_DIR}/cantilever_binary.vtu)
set_tests_properties(cli_simulate_binary_vtk PROPERTIES LABELS cli
  PASS_REGULAR_EXPRESSION "max displacement: 0\\.0(3[5-9]|40|41).*wrote .*cantilever_binary\\.vtu")
# ompl-deform plan / bench: output files checked by PlanBench.cmake.
set(plan_bench_script ${CMAKE_CURRENT_SOURCE_DIR}/PlanBench.cmake)
foreach(mode plan bench)
  add_test(NAME cli_${mode}_outputs
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:ompl-deform>
      -DWORK=${CMAKE_CURRENT_BINARY_DIR}/${mode}_outputs -DSRC=${PROJECT_SOURCE_DIR}
      -DMODE=${mode} -P ${plan_bench_script})
  set_tests_properties(cli_${mode}_outputs PROPERTIES LABELS cli TIMEOUT 300)
endforeach()
# The arm scene (robot type urdf): table, SVG projections, VTK time series, CSV.
add_test(NAME cli_plan_arm
  COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:ompl-deform>
    -DWORK=${CMAKE_CURRENT_BINARY_DIR}/plan_arm -DSRC=${PROJECT_SOURCE_DIR} -DMODE=arm
    -P ${plan_bench_script})
set_tests_properties(cli_plan_arm PROPERTIES LABELS cli TIMEOUT 1200)
# Bench config errors: an unknown key is named, an unknown planner lists the known ones.
foreach(case "bad_key|unknown key \\[problem\\] colour"
             "bad_planner|unknown planner 'no_such_planner' \\(known: deformation_prmstar, .*prmstar")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 name)
  list(GET parts 1 regex)
  add_test(NAME cli_bench_error_${name}
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:ompl-deform>
      -DWORK=${CMAKE_CURRENT_BINARY_DIR}/bench_error_${name} -DSRC=${PROJECT_SOURCE_DIR}
      -DMODE=error -DCONFIG=bench_${name}.cfg "-DREGEX=${regex}" -P ${plan_bench_script})
  set_tests_properties(cli_bench_error_${name} PROPERTIES LABELS cli TIMEOUT 120)
endforeach()
# Inputs and outputs of every command (io_hardening.sh): non-regular outputs, outputs that are
# inputs, output folders checked first, huge sparse inputs, run_count limit, unknown subcommands.
foreach(case non_regular_outputs output_is_input output_folder huge_inputs bench_run_count
             unknown_subcommand)
  add_test(NAME cli_io_${case}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/io_hardening.sh $<TARGET_FILE:ompl-deform>
      ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/io_${case} ${case})
  set_tests_properties(cli_io_${case} PROPERTIES LABELS cli TIMEOUT 300
    PASS_REGULAR_EXPRESSION "all checks passed" FAIL_REGULAR_EXPRESSION "FAIL:")
endforeach()
# Every error exits 1, CLI11's own included (a missing input file, an unknown option).
foreach(case "plan|plan;no_such_scene.yaml" "train|train;--data;no_such.ds;--out;x.gpm"
             "bench|bench;no_such.cfg" "option|plan;--no-such-option")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 name)
  list(SUBLIST parts 1 -1 args)
  add_test(NAME cli_exit_status_${name}
    COMMAND sh -c "\"$0\" \"$@\"; test $? -eq 1" $<TARGET_FILE:ompl-deform> ${args})
  set_tests_properties(cli_exit_status_${name} PROPERTIES LABELS cli)
endforeach()
# ompl-deform learn-sensor: deterministic model files for a seed, errors (LearnSensor.cmake).
add_test(NAME cli_learn_sensor
  COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:ompl-deform> -DSRC=${PROJECT_SOURCE_DIR}
    -DWORK=${CMAKE_CURRENT_BINARY_DIR}/learn_sensor -P ${CMAKE_CURRENT_SOURCE_DIR}/LearnSensor.cmake)
set_tests_properties(cli_learn_sensor PROPERTIES LABELS cli TIMEOUT 300
  PASS_REGULAR_EXPRESSION "all checks passed")
add_test(NAME cli_learn_sensor_help COMMAND $<TARGET_FILE:ompl-deform> learn-sensor --help)
set_tests_properties(cli_learn_sensor_help PROPERTIES LABELS cli
  PASS_REGULAR_EXPRESSION "--traversals.*--seed.*--out.*--trajectory")
# ompl-deform navigate: help, a bad scenario, and one learnt-model curtain run (reaches the goal,
# no collision) writing the picture and the CSV.
add_test(NAME cli_navigate_help COMMAND $<TARGET_FILE:ompl-deform> navigate --help)
set_tests_properties(cli_navigate_help PROPERTIES LABELS cli
  PASS_REGULAR_EXPRESSION "--scenario.*--runs.*--seed.*--svg.*--csv")
add_test(NAME cli_navigate_error_scenario
  COMMAND $<TARGET_FILE:ompl-deform> navigate
    ${PROJECT_SOURCE_DIR}/demos/scenes/curtain_corridor_map.yaml --scenario crowd)
set_tests_properties(cli_navigate_error_scenario PROPERTIES LABELS cli
  PASS_REGULAR_EXPRESSION "--scenario: crowd not in")
add_test(NAME cli_navigate_curtain
  COMMAND $<TARGET_FILE:ompl-deform> navigate
    ${PROJECT_SOURCE_DIR}/demos/scenes/curtain_corridor_map.yaml --scenario curtain --runs 1
    --traversals 6 --particles 50 --svg ${CMAKE_CURRENT_BINARY_DIR}/navigate.svg
    --csv ${CMAKE_CURRENT_BINARY_DIR}/navigate.csv)
set_tests_properties(cli_navigate_curtain PROPERTIES LABELS cli TIMEOUT 300
  PASS_REGULAR_EXPRESSION "curtain +1 +1 +0 .*wrote .*navigate.svg.*wrote .*navigate.csv")

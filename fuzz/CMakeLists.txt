# libFuzzer targets, one per file reader (built with OMPL_DEFORM_BUILD_FUZZERS=ON, Clang).
# Seed corpora: the shipped files (demos/, tests/data/, benchmarks/configs/) are copied into
# <build>/fuzz/seeds/<target> at configure time, next to the small hand-made seeds of
# fuzz/seeds/<target>. Each target is also a CTest test (label "fuzz") that runs
# OMPL_DEFORM_FUZZ_RUNS inputs from the seeds, or OMPL_DEFORM_FUZZ_SECONDS if that comes first
# (the slow targets, under a CI budget); what it finds is kept in <build>/fuzz/corpus.
set(OMPL_DEFORM_FUZZ_RUNS 20000 CACHE STRING "Inputs per fuzz target in the CTest run")
set(OMPL_DEFORM_FUZZ_SECONDS 20 CACHE STRING "Longest CTest run of one fuzz target, in s")
set(src ${PROJECT_SOURCE_DIR})

# ompl_deform_add_fuzzer(<name> LIBS <targets...> SEEDS <shipped files...> [SOURCES <extra>])
function(ompl_deform_add_fuzzer name)
  cmake_parse_arguments(ARG "" "MAX_LEN" "LIBS;SEEDS;SOURCES" ${ARGN})
  set(target fuzz_${name})
  add_executable(${target} ${CMAKE_CURRENT_SOURCE_DIR}/${target}.cpp ${ARG_SOURCES})
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/src
    ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${target} PRIVATE OMPL_DEFORM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(${target} PRIVATE ${ARG_LIBS})
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  set(seeds ${CMAKE_CURRENT_BINARY_DIR}/seeds/${name})
  file(MAKE_DIRECTORY ${seeds} ${CMAKE_CURRENT_BINARY_DIR}/corpus/${name})
  foreach(f ${ARG_SEEDS})
    configure_file(${f} ${seeds}/ COPYONLY)
  endforeach()
  set(dirs ${CMAKE_CURRENT_BINARY_DIR}/corpus/${name} ${seeds})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${name})
    list(APPEND dirs ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${name})
  endif()
  if(NOT ARG_MAX_LEN)
    set(ARG_MAX_LEN 4096)
  endif()
  add_test(NAME ${target} COMMAND ${target} -runs=${OMPL_DEFORM_FUZZ_RUNS}
    -max_total_time=${OMPL_DEFORM_FUZZ_SECONDS} -seed=1 -max_len=${ARG_MAX_LEN} -timeout=30
    -rss_limit_mb=2048 -print_final_stats=1
    -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/${name}- ${dirs})
  set_tests_properties(${target} PROPERTIES LABELS fuzz TIMEOUT 600
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1;UBSAN_OPTIONS=print_stacktrace=1")
endfunction()

file(GLOB scene_seeds ${src}/demos/scenes/*.yaml)
ompl_deform_add_fuzzer(scene LIBS ompl_deform_planning SEEDS ${scene_seeds})

# The FEM scene reader (fem::SimulationScene) with the object library of cost.
file(GLOB fem_scene_seeds ${src}/demos/fem/*.yaml ${src}/tests/data/cli/*.yaml)
ompl_deform_add_fuzzer(fem_scene LIBS ompl_deform_cost SEEDS ${fem_scene_seeds})

file(GLOB dataset_seeds ${src}/demos/models/*.ds)
ompl_deform_add_fuzzer(dataset LIBS ompl_deform_dataset SEEDS ${dataset_seeds})

file(GLOB model_seeds ${src}/demos/models/*.gpm ${src}/tests/gp/data/*.gpm)
ompl_deform_add_fuzzer(model LIBS ompl_deform_gp SEEDS ${model_seeds} MAX_LEN 8192)

ompl_deform_add_fuzzer(roadmap LIBS ompl_deform_planning)

ompl_deform_add_fuzzer(obj LIBS ompl_deform_fem SEEDS ${src}/demos/scenes/pyramid.obj)
ompl_deform_add_fuzzer(stl LIBS ompl_deform_fem)

file(GLOB msh_seeds ${src}/tests/data/fem/*.msh)
ompl_deform_add_fuzzer(gmsh LIBS ompl_deform_fem SEEDS ${msh_seeds})

# TetGen seeds: each shipped x.node with its x.ele, joined by the target's "@ele" line.
ompl_deform_add_fuzzer(tetgen LIBS ompl_deform_fem)
file(GLOB node_files ${src}/tests/data/fem/*.node)
foreach(node ${node_files})
  get_filename_component(stem ${node} NAME_WE)
  get_filename_component(dir ${node} DIRECTORY)
  file(READ ${node} node_text)
  set(ele_text "")
  if(EXISTS ${dir}/${stem}.ele)
    file(READ ${dir}/${stem}.ele ele_text)
  endif()
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/seeds/tetgen/${stem} "${node_text}\n@ele\n${ele_text}")
endforeach()

file(GLOB cfg_seeds ${src}/tests/data/cli/*.cfg ${src}/benchmarks/configs/*.cfg)
ompl_deform_add_fuzzer(bench_config LIBS ompl_deform_planning SEEDS ${cfg_seeds})

# Readers of the estimation module (point clouds, materials, probing samples).
ompl_deform_add_fuzzer(point_cloud LIBS ompl_deform_estimation)
ompl_deform_add_fuzzer(material LIBS ompl_deform_estimation)
ompl_deform_add_fuzzer(samples LIBS ompl_deform_estimation)

# Readers of the navigation module (maps: the small hand-made seeds; the shipped corridor map is
# larger than the inputs the short runs mutate).
ompl_deform_add_fuzzer(occupancy_grid LIBS ompl_deform_navigation)
ompl_deform_add_fuzzer(sensor_model LIBS ompl_deform_navigation)

# The rows files of `ompl-deform predict`.
ompl_deform_add_fuzzer(prediction_rows LIBS ompl_deform_gp)

# Observations of the estimation module: depth PNGs with their companion YAML, probing CSVs.
ompl_deform_add_fuzzer(depth_image LIBS ompl_deform_estimation)
ompl_deform_add_fuzzer(probe_csv LIBS ompl_deform_estimation)

file(GLOB urdf_seeds ${src}/demos/robots/*.urdf)
ompl_deform_add_fuzzer(urdf LIBS ompl_deform_arm SEEDS ${urdf_seeds} MAX_LEN 8192)

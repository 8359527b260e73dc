# Runs `ompl-deform estimate` on noise-free synthetic samples of a small cube and on a bad
# samples file (EXE: the binary, WORK: a scratch folder).
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(common estimate --box 0.2 0.2 0.2 --cells 3 --lattice 3 --quiet)
execute_process(COMMAND ${EXE} ${common} --synthesize ${WORK}/samples.txt --noise none
    --material-out ${WORK}/material.yaml --surface-plot ${WORK}/error.svg --plot-grid 5
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "exit status ${rc}\nstdout: ${out}\nstderr: ${err}")
endif()
file(READ ${WORK}/material.yaml material)
if(NOT material MATCHES "youngs_modulus: (99[0-9][0-9]|100[0-9][0-9])[.0-9e+-]*  # Pa")
  message(FATAL_ERROR "E of the noise-free estimate is not within 1 % of 10000 Pa:\n${material}")
endif()
if(NOT out MATCHES "joint +E 100\\.[0-9]+ \\+- [0-9.]+ +N/dm\\^2  nu 0\\.(29|30)[0-9]")
  message(FATAL_ERROR "no joint estimate near E = 100 N/dm^2, nu = 0.3 in:\n${out}")
endif()
# Noise-free samples predict each other's forces: mean leave-one-out error below 1 %.
if(NOT out MATCHES "leave-one-out force error: mean \\|e\\| 0\\.[0-9]+ %")
  message(FATAL_ERROR "no leave-one-out force error below 1 % in:\n${out}")
endif()
# The estimated material feeds the data-set generator: its header records the file's E and nu.
execute_process(COMMAND ${EXE} generate --object foam_cube --dim 3 --count 2 --seed 7 --rows 2
    --robot sphere:0.04 --step-length 0.02 -q --threads 1 --material ${WORK}/material.yaml
    --out ${WORK}/estimated.ds
  RESULT_VARIABLE rc OUTPUT_VARIABLE gout ERROR_VARIABLE gerr)
file(STRINGS ${WORK}/estimated.ds header LIMIT_COUNT 2)
# The first 12 characters of each value (the JSON writer prints the shortest round-trip form).
string(REGEX MATCH "youngs_modulus: ([0-9.e+-]+)" _ "${material}")
string(SUBSTRING ${CMAKE_MATCH_1} 0 12 fileE)
string(REGEX MATCH "poisson_ratio: ([0-9.e+-]+)" _ "${material}")
string(SUBSTRING ${CMAKE_MATCH_1} 0 12 fileNu)
if(NOT rc EQUAL 0 OR NOT header MATCHES "\"youngs_modulus\":${fileE}"
    OR NOT header MATCHES "\"poisson_ratio\":${fileNu}")
  message(FATAL_ERROR "generate --material (${rc}) did not take E ${fileE}, nu ${fileNu}:\n"
    "${header}\n${gerr}")
endif()
file(WRITE ${WORK}/broken.material.yaml "format: ompl_deform-material\nversion: 1\npoisson_ratio: 0.7\n")
execute_process(COMMAND ${EXE} generate --object foam_cube --dim 3 --count 2 --seed 7 --rows 2 -q
    --material ${WORK}/broken.material.yaml --out ${WORK}/broken.ds
  RESULT_VARIABLE rc OUTPUT_VARIABLE gout ERROR_VARIABLE gerr)
if(NOT rc EQUAL 1 OR NOT gerr MATCHES "broken.material.yaml:3: poisson_ratio" OR EXISTS ${WORK}/broken.ds)
  message(FATAL_ERROR "a broken material file: exit ${rc}, stderr: ${gerr}")
endif()
file(READ ${WORK}/error.svg svg)
if(NOT svg MATCHES "^<svg" OR NOT svg MATCHES "</svg>\n$")
  message(FATAL_ERROR "error.svg is not a complete SVG")
endif()
# Re-read the written samples: same estimate.
execute_process(COMMAND ${EXE} ${common} --samples ${WORK}/samples.txt --method joint
  RESULT_VARIABLE rc OUTPUT_VARIABLE out2 ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out2 MATCHES "joint +E 100\\.")
  message(FATAL_ERROR "re-reading the samples failed (${rc}):\n${out2}\n${err}")
endif()
# A zero force: exit 1, the error names the file, line and sample, nothing is written.
file(WRITE ${WORK}/bad.txt
  "ompl_deform-samples 1\nsamples 1\nsample\nforce 0 0 0\ncontact 0 0 0.2\npoints 1\n0 0 0.2\n")
execute_process(COMMAND ${EXE} ${common} --samples ${WORK}/bad.txt
    --material-out ${WORK}/bad.yaml
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 1 OR NOT err MATCHES "bad.txt:3 \\(sample 1\\): force is zero")
  message(FATAL_ERROR "bad samples: exit ${rc}, stderr: ${err}")
endif()
if(EXISTS ${WORK}/bad.yaml)
  message(FATAL_ERROR "a failed run wrote bad.yaml")
endif()
# A probing CSV with a zero force: exit 1 naming the file and line, nothing written.
file(WRITE ${WORK}/probes.csv "contact_x,contact_y,contact_z,force_x,force_y,force_z\n0,0,0.2,0,0,0\n")
execute_process(COMMAND ${EXE} ${common} --probes ${WORK}/probes.csv --clouds ${WORK}/probes.csv
    --material-out ${WORK}/bad.yaml
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 1 OR NOT err MATCHES "probes.csv:2: the force has zero magnitude")
  message(FATAL_ERROR "bad probes: exit ${rc}, stderr: ${err}")
endif()
if(EXISTS ${WORK}/bad.yaml)
  message(FATAL_ERROR "a failed run wrote bad.yaml")
endif()
execute_process(COMMAND ${EXE} estimate --help RESULT_VARIABLE rc OUTPUT_VARIABLE out)
if(NOT rc EQUAL 0 OR NOT out MATCHES "--surface-plot")
  message(FATAL_ERROR "estimate --help: exit ${rc}\n${out}")
endif()

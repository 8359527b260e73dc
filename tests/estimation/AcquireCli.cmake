# Runs `ompl-deform acquire` on simulated scans of a box (EXE: the binary, WORK: a scratch
# folder): the volume is within 5 % of the truth; the written scans read back; a broken camera
# file fails naming its line and writes nothing.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
execute_process(COMMAND ${EXE} acquire --simulate box 0.2 0.3 0.15 --views 6 --cell 0.01
    --out ${WORK}/box --write-scans ${WORK} --quiet
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "exit status ${rc}\nstdout: ${out}\nstderr: ${err}")
endif()
if(NOT out MATCHES "error -?[0-4]\\.[0-9]+ %\\)" OR NOT EXISTS ${WORK}/box.ele)
  message(FATAL_ERROR "volume not within 5 % or no mesh written:\n${out}")
endif()
execute_process(COMMAND ${EXE} acquire --scans ${WORK}/scan1.png ${WORK}/scan2.png
    ${WORK}/scan3.png ${WORK}/scan4.png ${WORK}/scan5.png ${WORK}/scan6.png ${WORK}/scan7.png
    --cell 0.01 --out ${WORK}/read --quiet
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "scans      7 read" OR NOT EXISTS ${WORK}/read.node)
  message(FATAL_ERROR "reading the written scans failed (${rc}):\n${out}\n${err}")
endif()
file(WRITE ${WORK}/scan1.yaml "format: ompl_deform-depth-camera\nfx: .nan\n")
execute_process(COMMAND ${EXE} acquire --scans ${WORK}/scan1.png --out ${WORK}/bad --quiet
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 1 OR NOT err MATCHES "scan1.yaml:2: ")
  message(FATAL_ERROR "bad camera file: exit ${rc}, stderr: ${err}")
endif()
if(EXISTS ${WORK}/bad.node OR EXISTS ${WORK}/bad.ele)
  message(FATAL_ERROR "a failed run wrote the mesh")
endif()
execute_process(COMMAND ${EXE} acquire --help RESULT_VARIABLE rc OUTPUT_VARIABLE out)
if(NOT rc EQUAL 0 OR NOT out MATCHES "--simulate")
  message(FATAL_ERROR "acquire --help: exit ${rc}\n${out}")
endif()

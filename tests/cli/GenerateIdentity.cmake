# cmake -DEXE=ompl-deform -DWORK=dir -DMODE=local|mpi [-DMPIEXEC=mpirun] -P GenerateIdentity.cmake
# Generates one small data set in several ways and requires byte-identical files.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(common generate --object foam_cube --dim 3 --count 6 --seed 7 --rows 4 --robot sphere:0.04
  --step-length 0.02 -q)

function(run)
  execute_process(COMMAND ${ARGN} WORKING_DIRECTORY ${WORK} RESULT_VARIABLE rc
    OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "command failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  message(STATUS "${ARGN}\n${out}")
endfunction()

function(same a b)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK}/${a} ${WORK}/${b}
    RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    file(READ ${WORK}/${a} ta)
    file(READ ${WORK}/${b} tb)
    message(FATAL_ERROR "${a} and ${b} differ\n--- ${a}\n${ta}\n--- ${b}\n${tb}")
  endif()
  message(STATUS "${a} == ${b}")
endfunction()

run(${EXE} ${common} --threads 1 --out serial.ds)
if(MODE STREQUAL "mpi")
  run(${MPIEXEC} --allow-run-as-root --oversubscribe -np 2 ${EXE} ${common} --out mpi.ds)
  same(serial.ds mpi.ds)
  file(GLOB left ${WORK}/*.partial)
  if(left)
    message(FATAL_ERROR "checkpoints left behind: ${left}")
  endif()
  return()
endif()

run(${EXE} ${common} --threads 2 --out threads.ds)
same(serial.ds threads.ds)

run(${EXE} ${common} --threads 1 --shard 0/2 --out shard0.ds)
run(${EXE} ${common} --threads 1 --shard 1/2 --out shard1.ds)
run(${EXE} generate --merge merged.ds shard1.ds shard0.ds)
same(serial.ds merged.ds)

# A merge of an incomplete set of shards must fail and name the missing shard.
execute_process(COMMAND ${EXE} generate --merge bad.ds shard0.ds WORKING_DIRECTORY ${WORK}
  RESULT_VARIABLE rc ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT err MATCHES "shard 1/2 is missing")
  message(FATAL_ERROR "merge of one of two shards: rc ${rc}, '${err}'")
endif()

# Kill a run part way (the timeout kills the process), then resume it with the same command.
execute_process(COMMAND ${EXE} ${common} --threads 1 --out resumed.ds WORKING_DIRECTORY ${WORK}
  TIMEOUT 1 RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
message(STATUS "interrupted run: ${rc}")
if(EXISTS ${WORK}/resumed.ds.partial)
  file(STRINGS ${WORK}/resumed.ds.partial lines)
  list(LENGTH lines n)
  message(STATUS "checkpoint holds ${n} lines (2 header lines)")
endif()
run(${EXE} ${common} --threads 2 --out resumed.ds)
same(serial.ds resumed.ds)
if(EXISTS ${WORK}/resumed.ds.partial)
  message(FATAL_ERROR "checkpoint not removed after a complete run")
endif()

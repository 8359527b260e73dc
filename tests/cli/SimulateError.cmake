# Runs `ompl-deform simulate SCENE` and requires exit status 1 and an error matching REGEX.
execute_process(COMMAND ${EXE} simulate ${SCENE} --out ${OUT}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 1)
  message(FATAL_ERROR "exit status ${rc} (expected 1)\nstdout: ${out}\nstderr: ${err}")
endif()
if(NOT err MATCHES "${REGEX}")
  message(FATAL_ERROR "stderr does not match '${REGEX}':\n${err}")
endif()
if(EXISTS ${OUT})
  message(FATAL_ERROR "a failed run wrote ${OUT}")
endif()

# `ompl-deform learn-sensor`: the same seed writes the same model file, another seed another
# one; the file is a version-1 sensor model of the map's resolution and the laser's 180 beams;
# errors exit 1, name the option or field and write nothing.
set(scene ${SRC}/demos/scenes/curtain_corridor_map.yaml)
set(common --traversals 2 --half-size 1)
set(through --trajectory 3,1.8,5,1.8)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
function(learn name)
  execute_process(COMMAND ${EXE} learn-sensor ${scene} ${common} ${through} --out ${WORK}/${name}
    ${ARGN}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR NOT out MATCHES "beams on the object: [1-9][0-9]*.*wrote ")
    message(FATAL_ERROR "learn-sensor ${ARGN}: exit ${rc}\nstdout: ${out}\nstderr: ${err}")
  endif()
endfunction()
learn(a.model --seed 3)
learn(b.model --seed 3)
learn(c.model --seed 4)
file(SHA256 ${WORK}/a.model ha)
file(SHA256 ${WORK}/b.model hb)
file(SHA256 ${WORK}/c.model hc)
if(NOT ha STREQUAL hb)
  message(FATAL_ERROR "the same seed wrote different models")
endif()
if(ha STREQUAL hc)
  message(FATAL_ERROR "seeds 3 and 4 wrote the same model")
endif()
file(READ ${WORK}/a.model text LIMIT 200)
if(NOT text MATCHES "^ompl_deform_sensor_model 1\n0\\.05[0-9]* 1 180 -1\\.57")
  message(FATAL_ERROR "unexpected header:\n${text}")
endif()
foreach(case
    "--trajectory;1,2,3|--trajectory: expected x,y pairs"
    "--trajectory;1,1,1.5,1|no scan of the trajectory lies within"
    "--traversals;0;--trajectory;3,1.8,5,1.8|--traversals"
    "--people;101;--trajectory;3,1.8,5,1.8|--people")
  string(REPLACE "|" ";" parts "${case}")
  list(POP_BACK parts regex)
  execute_process(COMMAND ${EXE} learn-sensor ${scene} ${common} ${parts} --out ${WORK}/bad.model
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 1 OR NOT err MATCHES "${regex}")
    message(FATAL_ERROR "${parts}: exit ${rc} (expected 1), stderr does not match '${regex}':\n${err}")
  endif()
  if(EXISTS ${WORK}/bad.model)
    message(FATAL_ERROR "${parts}: a failed run wrote a model")
  endif()
endforeach()
execute_process(COMMAND ${EXE} learn-sensor ${SRC}/demos/scenes/curtain_corridor_2d.yaml
    --out ${WORK}/bad.model RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 1 OR NOT err MATCHES "curtain_corridor_2d.yaml: missing field 'map'")
  message(FATAL_ERROR "scene without a map: exit ${rc}\n${err}")
endif()
foreach(case "${WORK}|is a directory" "${SRC}/demos/maps/corridor.yaml|is the input map")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 target)
  list(GET parts 1 regex)
  execute_process(COMMAND ${EXE} learn-sensor ${scene} --out ${target}
    RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 1 OR NOT err MATCHES "--out: .*${regex}")
    message(FATAL_ERROR "--out ${target}: exit ${rc}\n${err}")
  endif()
endforeach()
message(STATUS "all checks passed")

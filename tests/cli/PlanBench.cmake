# Checks of `ompl-deform plan` and `ompl-deform bench` (cmake -P; EXE, WORK, SRC, MODE=plan|bench,
# or MODE=error with CONFIG and REGEX: a bad bench config).
cmake_minimum_required(VERSION 3.16)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})

# check(<message> <condition...>): fail with message unless the if() condition holds.
function(check msg)
  if(NOT (${ARGN}))
    message(FATAL_ERROR "${msg}")
  endif()
endfunction()

if(MODE STREQUAL "plan")
  set(scene ${SRC}/demos/scenes/curtain_corridor_2d.yaml)
  execute_process(COMMAND ${EXE} plan ${scene} --views ignore,rigid,aware@0.2 --milestones 800
                    --time 1 --svg ${WORK}/plan.svg --csv ${WORK}/plan.csv
                  WORKING_DIRECTORY ${WORK} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  message("${out}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "plan exited with ${rc}: ${err}")
  endif()
  # The table: rigid unsolved, the other two solved.
  string(REGEX MATCH "\nrigid +no " rigid_no "${out}")
  check("rigid view not reported as 'no'" rigid_no)
  string(REGEX MATCHALL "\n(ignore|aware \\(alpha 0\\.2\\)) +yes " solved "${out}")
  list(LENGTH solved n_solved)
  check("expected ignore and aware solved, got ${n_solved}" n_solved EQUAL 2)

  # SVG: one document, one polyline per solved view.
  check("no SVG written" EXISTS ${WORK}/plan.svg)
  file(READ ${WORK}/plan.svg svg)
  string(STRIP "${svg}" svg)
  string(REGEX MATCH "^<svg [^>]*>" head "${svg}")
  check("SVG does not start with <svg" head)
  string(REGEX MATCH "</svg>$" tail "${svg}")
  check("SVG does not end with </svg>" tail)
  string(REGEX MATCHALL "<svg" opens "${svg}")
  list(LENGTH opens n_open)
  check("SVG has ${n_open} <svg> elements" n_open EQUAL 1)
  string(REGEX MATCHALL "<polyline [^>]*/>" polylines "${svg}")
  list(LENGTH polylines n_poly)
  check("SVG has ${n_poly} polylines for ${n_solved} solved views" n_poly EQUAL n_solved)

  # CSV: every path starts at the scene's start and ends at its goal (the planner's start and
  # goal milestones are those states).
  file(READ ${scene} yaml)
  string(REGEX MATCH "\nstart: \\[([^,]+), ([^,]+)," m "${yaml}")
  set(start "${CMAKE_MATCH_1},${CMAKE_MATCH_2}")
  string(REGEX MATCH "\ngoal: \\[([^,]+), ([^,]+)," m "${yaml}")
  set(goal "${CMAKE_MATCH_1},${CMAKE_MATCH_2}")
  file(STRINGS ${WORK}/plan.csv rows)
  list(GET rows 0 header)
  check("CSV header '${header}'" header STREQUAL view,index,x,y,z)
  list(REMOVE_AT rows 0)
  list(LENGTH rows n_rows)
  check("CSV has ${n_rows} rows" n_rows GREATER 3)
  set(views)
  foreach(row ${rows})
    if(NOT row MATCHES "^\"([^\"]+)\",([0-9]+),([^,]+),([^,]+),([^,]+)$")
      message(FATAL_ERROR "bad CSV row '${row}'")
    endif()
    set(v "${CMAKE_MATCH_1}")
    string(MAKE_C_IDENTIFIER "${v}" id)
    if(NOT v IN_LIST views)
      list(APPEND views "${v}")
      check("view ${v} starts at index ${CMAKE_MATCH_2}" CMAKE_MATCH_2 EQUAL 0)
      set(first_${id} "${CMAKE_MATCH_3},${CMAKE_MATCH_4}")
    endif()
    set(last_${id} "${CMAKE_MATCH_3},${CMAKE_MATCH_4}")
  endforeach()
  list(LENGTH views n_views)
  check("CSV has ${n_views} paths for ${n_solved} solved views" n_views EQUAL n_solved)
  foreach(v ${views})
    string(MAKE_C_IDENTIFIER "${v}" id)
    check("${v}: first row ${first_${id}}, start ${start}" first_${id} STREQUAL start)
    check("${v}: last row ${last_${id}}, goal ${goal}" last_${id} STREQUAL goal)
  endforeach()
  list(GET rows 0 first_row)
  list(GET rows -1 last_row)
  message("plan: ok; first row ${first_row}, last row ${last_row}")

elseif(MODE STREQUAL "bench")
  execute_process(COMMAND ${EXE} bench ${SRC}/tests/data/cli/bench_tiny.cfg --output ${WORK}/tiny
                  WORKING_DIRECTORY ${WORK} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  message("${out}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "bench exited with ${rc}: ${err}")
  endif()
  foreach(view aware rigid)
    set(log ${WORK}/tiny.${view}.log)
    check("no ${log}" EXISTS ${log})
    file(READ ${log} text)
    # OMPL's log header (ompl::tools::Benchmark::saveResultsToFile) ...
    foreach(line "^OMPL version" "\nExperiment tiny_corridor\\.${view}\n" "\nRunning on "
                 "\nStarting at " "\n2 planners\n" "\ngeometric_DeformationPRMstar\n"
                 "\ngeometric_PRMstar\n" "\n2 runs\n")
      string(REGEX MATCH "${line}" found "${text}")
      check("${log}: no line matching '${line}'" found)
    endforeach()
    # ... and our per-run properties, for each of the two planners (set for solved runs only:
    # the rigid view solves nothing).
    if(view STREQUAL "rigid")
      continue()
    endif()
    foreach(prop "deformation cost REAL" "travel cost REAL")
      string(REGEX MATCHALL "\n${prop}\n" found "${text}")
      list(LENGTH found n)
      check("${log}: '${prop}' declared ${n} times, expected 2" n EQUAL 2)
    endforeach()
  endforeach()
  message("bench: ok")
elseif(MODE STREQUAL "error")
  # A bad config: non-zero exit and an error matching REGEX.
  execute_process(COMMAND ${EXE} bench ${SRC}/tests/data/cli/${CONFIG} --output ${WORK}/out
                  WORKING_DIRECTORY ${WORK} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  message("${out}${err}")
  check("bench exited with 0 for ${CONFIG}" NOT rc EQUAL 0)
  string(REGEX MATCH "error: [^\n]*${REGEX}" found "${err}")
  check("error does not match '${REGEX}'" found)
else()
  message(FATAL_ERROR "MODE must be plan, bench or error")
endif()

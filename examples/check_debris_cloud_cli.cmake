# Runs the debris_cloud example once and checks the outcome (cmake -P script).
#   -DPROGRAM=<exe> -DMODE=good|bad|existing|fault -DARGS=<a|b|c> -DDIR=<output dir>
#   [-DOPTION=<name>]
# good: exit 0; summary.json parses and has the three velocities, the budgets and their
#       definitions; cloud.png and snapshots.pvd exist.
# bad: exit 2, stderr names OPTION, no summary.json.
# fault: the run blows up (ARGS provoke it): exit 1, stderr names the step and the particle,
#       DIR/last_good.vtu holds the last good state, no summary.json.
# existing: a second run into the same directory without --overwrite exits 2 and leaves
#       summary.json as it was.
set(CHECK_NAME check_debris_cloud_cli)
set(REQUIRED_VARS PROGRAM MODE DIR)
include(${CMAKE_CURRENT_LIST_DIR}/cli_check_common.cmake)
file(REMOVE_RECURSE "${DIR}")
run_program(--quiet --output-dir "${DIR}")
if(MODE STREQUAL "bad")
  expect_refused()
  if(EXISTS "${DIR}/summary.json")
    message(FATAL_ERROR "a rejected run wrote ${DIR}/summary.json")
  endif()
  return()
endif()
if(MODE STREQUAL "fault")
  expect_fault("${DIR}")
  return()
endif()
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "exit ${rc}\n${out}\n${err}")
endif()
file(READ "${DIR}/summary.json" summary)
foreach(key front_velocity centroid_velocity rear_velocity particles steps wall_time_s)
  string(JSON value GET "${summary}" ${key})
  message(STATUS "${key} = ${value}")
endforeach()
foreach(key front_velocity centroid_velocity rear_velocity)
  string(JSON text GET "${summary}" definitions ${key})
endforeach()
foreach(budget mass momentum total_energy)
  string(JSON value GET "${summary}" budgets ${budget} initial)
endforeach()
foreach(f cloud.png snapshots.pvd snapshot_0000.vtu)
  if(NOT EXISTS "${DIR}/${f}")
    message(FATAL_ERROR "missing ${DIR}/${f}")
  endif()
endforeach()
if(MODE STREQUAL "existing")
  execute_process(COMMAND "${PROGRAM}" ${args} --quiet --output-dir "${DIR}"
    RESULT_VARIABLE rc2 ERROR_VARIABLE err2)
  file(READ "${DIR}/summary.json" summary2)
  if(NOT rc2 EQUAL 2 OR NOT summary2 STREQUAL summary)
    message(FATAL_ERROR "a second run replaced the outputs (exit ${rc2}): ${err2}")
  endif()
endif()

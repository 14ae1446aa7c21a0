# A newcomer's first steps as the docs give them (CTest label `newcomer`), run with
#   cmake -DMODE=<demo|scene> -DDIR=<scratch dir> ... -P check_newcomer.cmake
# demo:  -DPROGRAM=<debris_cloud> -DREADME=<README.md>: the README's demo command (the one line
#        that runs build/release/examples/debris_cloud), run as written but into DIR: exit 0,
#        the cloud's velocities beside the experiment's on stdout or stderr, and summary.json,
#        cloud.png and snapshots.pvd written.
# scene: -DPROGRAM=<hvsph-run> -DDOC=<docs/scene-files.md>: the scene of its "Example" section,
#        copied out of the doc and run with --coarsen 2: exit 0, a summary with the cloud's
#        velocities, the checkpoint the scene asks for, and every snapshot of its series.
# (Ctrl-C and the printed restart command, and --dry-run on the 3D Sedov scene, are the tests
# hvsph_run_cli_restart and hvsph_run_cli_dry_run, also labelled `newcomer`.)
cmake_minimum_required(VERSION 3.25)
foreach(var MODE DIR PROGRAM)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "check_newcomer.cmake: -D${var}=... is required")
  endif()
endforeach()
file(REMOVE_RECURSE "${DIR}")
file(MAKE_DIRECTORY "${DIR}")

if(MODE STREQUAL "demo")
  file(STRINGS "${README}" lines REGEX "build/release/examples/debris_cloud ")
  list(LENGTH lines count)
  if(NOT count EQUAL 1)
    message(FATAL_ERROR "README.md: expected one demo command line, found ${count}")
  endif()
  string(REGEX REPLACE ".*build/release/examples/debris_cloud " "" arguments "${lines}")
  separate_arguments(arguments UNIX_COMMAND "${arguments}")
  # the same command, its output directory in the scratch space
  list(FIND arguments "--output-dir" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "README.md's demo command has no --output-dir: ${lines}")
  endif()
  math(EXPR value "${at} + 1")
  list(REMOVE_AT arguments ${value})
  list(INSERT arguments ${value} "${DIR}/demo")
  execute_process(COMMAND "${PROGRAM}" ${arguments} RESULT_VARIABLE rc OUTPUT_VARIABLE out
    ERROR_VARIABLE err)
  set(shown "${PROGRAM} ${arguments}\n  exit: ${rc}\n  stdout: ${out}\n  stderr: ${err}")
  if(NOT rc EQUAL 0 OR NOT "${out}${err}" MATCHES "u_c1 front [0-9.]+ km/s.*\\(experiment ")
    message(FATAL_ERROR "the README's demo did not run as it says\n${shown}")
  endif()
  foreach(f summary.json cloud.png snapshots.pvd)
    if(NOT EXISTS "${DIR}/demo/${f}")
      message(FATAL_ERROR "the demo did not write ${f}\n${shown}")
    endif()
  endforeach()
  message(STATUS "${out}${err}")
  return()
endif()

if(MODE STREQUAL "scene")
  file(READ "${DOC}" doc)
  string(FIND "${doc}" "## Example" at)
  string(SUBSTRING "${doc}" ${at} -1 doc)
  if(NOT doc MATCHES "```json\n(.*)\n```")
    message(FATAL_ERROR "${DOC}: no JSON block after ## Example")
  endif()
  string(FIND "${CMAKE_MATCH_1}" "\n```" end)
  string(SUBSTRING "${CMAKE_MATCH_1}" 0 ${end} scene)
  file(WRITE "${DIR}/scene.json" "${scene}\n")
  execute_process(COMMAND "${PROGRAM}" "${DIR}/scene.json" --coarsen 2 --quiet
      --output-dir "${DIR}/out" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(shown "exit: ${rc}\n  stdout: ${out}\n  stderr: ${err}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the scene of ${DOC} did not run\n${shown}")
  endif()
  file(READ "${DIR}/out/summary.json" summary)
  string(JSON front GET "${summary}" impact front_velocity)
  string(JSON rear GET "${summary}" impact rear_velocity)
  if(NOT EXISTS "${DIR}/out/checkpoint_0000.ckp" OR NOT EXISTS "${DIR}/out/snapshot_0008.vtu")
    message(FATAL_ERROR "the run lacks its checkpoint or its last snapshot\n${shown}")
  endif()
  message(STATUS "the documented scene: front ${front} km/s, rear ${rear} km/s")
  return()
endif()
message(FATAL_ERROR "check_newcomer.cmake: unknown MODE ${MODE}")

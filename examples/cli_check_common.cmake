# Shared by the check_*_cli.cmake scripts: requires -D<var> for each of REQUIRED_VARS, splits
# -DARGS=a|b|c into `args`, and defines run_program(...), which runs PROGRAM with args and its
# own arguments into rc / out / err, with `shown` a readable account of the run for messages,
# and expect_refused([text...]), the check of a bad command line: exit 2 and OPTION (or the
# texts given) named on stderr.
foreach(var ${REQUIRED_VARS})
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "${CHECK_NAME}: -D${var}=... is required")
  endif()
endforeach()
set(args "")
if(DEFINED ARGS AND NOT ARGS STREQUAL "")
  string(REPLACE "|" ";" args "${ARGS}")
endif()

macro(run_program)
  execute_process(COMMAND "${PROGRAM}" ${args} ${ARGN}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(shown "${CHECK_NAME} ${args} ${ARGN}\n  exit: ${rc}\n  stdout: ${out}\n  stderr: ${err}")
endmacro()

# After run_program(): the run was refused as bad input, exit 2 with each of the texts given
# named on stderr (by default OPTION: the option, or the parameter and value). What it must not
# have written, each caller checks.
macro(expect_refused)
  set(_refused_texts ${ARGN})
  list(LENGTH _refused_texts _refused_count)
  if(_refused_count EQUAL 0)
    if(NOT DEFINED OPTION)
      message(FATAL_ERROR "${CHECK_NAME}: MODE bad needs -DOPTION=<text the message names>")
    endif()
    set(_refused_texts "${OPTION}")
  endif()
  if(NOT rc EQUAL 2)
    message(FATAL_ERROR "expected exit 2:\n${shown}")
  endif()
  foreach(_text IN LISTS _refused_texts)
    string(FIND "${err}" "${_text}" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "stderr does not name ${_text}:\n${shown}")
    endif()
  endforeach()
endmacro()

# Shared by the check_*_cli.cmake scripts: requires -D<var> for each of REQUIRED_VARS, splits
# -DARGS=a|b|c into `args`, and defines run_program(...), which runs PROGRAM with args and its
# own arguments into rc / out / err, with `shown` a readable account of the run for messages,
# expect_refused([text...]), the check of a bad command line: exit 2 and OPTION (or the
# texts given) named on stderr, expect_fault(dir [text...]), the check of a run that blew up, and
# expect_profile_png(file), the check of a profile picture's PNG header.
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

# After run_program(): the run blew up, exit 1 with the step, the particle, the time-step limits,
# the last good state's file and each of the texts given on stderr; dir/last_good.vtu is a
# complete VTK file, and no summary.json was written (with FAULT_SUMMARY set: one whose `failed`
# names the step).
macro(expect_fault _fault_dir)
  if(NOT rc EQUAL 1)
    message(FATAL_ERROR "expected exit 1 for a run that blows up, got ${rc}\n${shown}")
  endif()
  foreach(_text "step " "particle id " "limit" "last_good.vtu" ${ARGN})
    string(FIND "${err}" "${_text}" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "stderr lacks '${_text}':\n${shown}")
    endif()
  endforeach()
  if(FAULT_SUMMARY)  # hvsph-run: a summary that says the run failed
    if(NOT EXISTS "${_fault_dir}/summary.json")
      message(FATAL_ERROR "expected ${_fault_dir}/summary.json of the failed run:\n${shown}")
    endif()
    file(READ "${_fault_dir}/summary.json" _summary)
    string(JSON _step ERROR_VARIABLE _no_failed GET "${_summary}" failed step)
    if(_no_failed)
      message(FATAL_ERROR "${_fault_dir}/summary.json does not say the run failed:\n${_summary}")
    endif()
  elseif(EXISTS "${_fault_dir}/summary.json")
    message(FATAL_ERROR "expected no summary.json:\n${shown}")
  endif()
  if(NOT EXISTS "${_fault_dir}/last_good.vtu")
    message(FATAL_ERROR "expected ${_fault_dir}/last_good.vtu:\n${shown}")
  endif()
  file(SIZE "${_fault_dir}/last_good.vtu" _size)  # its text tail (binary data may come before)
  math(EXPR _tail "${_size} - 11")
  file(READ "${_fault_dir}/last_good.vtu" _vtu OFFSET ${_tail})
  string(FIND "${_vtu}" "</VTKFile>" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${_fault_dir}/last_good.vtu is not a complete VTK file")
  endif()
endmacro()

# The profile pictures (examples/profile_picture.hpp) are 1200 x 900 PNGs: the signature, then
# IHDR's length, type, width and height.
function(expect_profile_png _png)
  if(NOT EXISTS "${_png}")
    message(FATAL_ERROR "no profile picture ${_png}")
  endif()
  file(READ "${_png}" _head HEX LIMIT 24)
  if(NOT _head STREQUAL "89504e470d0a1a0a0000000d49484452000004b000000384")
    message(FATAL_ERROR "${_png} does not start as a 1200 x 900 PNG: ${_head}")
  endif()
endfunction()

# Run with `cmake -DSOURCE_DIR=<repository> -DCLANG_FORMAT=<clang-format> -P check_format.cmake`:
# fails, listing the files and the first places, where a C++ source of include/, examples/,
# tests/ or bench/ differs from what clang-format makes of it with the repository's
# .clang-format. Fix with `clang-format -i <file>`.
cmake_minimum_required(VERSION 3.25)
foreach(var IN ITEMS SOURCE_DIR CLANG_FORMAT)
  if(NOT ${var})
    message(FATAL_ERROR "check_format.cmake: ${var} must be set")
  endif()
endforeach()
file(GLOB_RECURSE sources
  "${SOURCE_DIR}/include/*.hpp" "${SOURCE_DIR}/examples/*.cpp" "${SOURCE_DIR}/examples/*.hpp"
  "${SOURCE_DIR}/tests/*.cpp" "${SOURCE_DIR}/tests/*.hpp" "${SOURCE_DIR}/bench/*.cpp"
  "${SOURCE_DIR}/bench/*.hpp")
list(FILTER sources EXCLUDE REGEX "/build/")
list(SORT sources)
set(unformatted "")
list(LENGTH sources count)
foreach(source IN LISTS sources)
  execute_process(COMMAND "${CLANG_FORMAT}" --style=file --dry-run --Werror "${source}"
    WORKING_DIRECTORY "${SOURCE_DIR}" RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
  if(NOT rc EQUAL 0)
    string(REGEX MATCH "[^\n]*\n[^\n]*\n[^\n]*" first "${err}")
    file(RELATIVE_PATH relative "${SOURCE_DIR}" "${source}")
    list(APPEND unformatted "${relative}")
    message(STATUS "${first}")
  endif()
endforeach()
if(unformatted)
  list(JOIN unformatted "\n  " shown)
  message(FATAL_ERROR "not formatted as .clang-format says (clang-format -i <file>):\n  ${shown}")
endif()
message(STATUS "${count} files formatted as .clang-format says")

# Run with `cmake -DSOURCE_DIR=<repository root> -P check_citations.cmake` (the CTest test
# `docs_citations`). The repository stands alone: its physics notes are docs/physics.md, and a
# citation of them must resolve there. Fails, naming the file and line, where a text file of
# include/, examples/, docs/, tests/, bench/, cmake/, README.md or CMakeLists.txt
#   - cites the physics notes by their old name (the words "physics" and "reference" in a row,
#     across a comment's line break too),
#   - points outside the repository (the parent folder's shared/ notes, its design notes),
#   - cites docs/physics.md §N (or §N-M, §N and §M) for an N with no heading "## N." there,
#   - or, outside docs/, cites physics.md §N without the docs/ that makes the path resolve.
cmake_minimum_required(VERSION 3.25)

if(NOT DEFINED SOURCE_DIR OR "${SOURCE_DIR}" STREQUAL "")
  message(FATAL_ERROR "check_citations.cmake: SOURCE_DIR must be set")
endif()

set(notes_file "${SOURCE_DIR}/docs/physics.md")
if(NOT EXISTS "${notes_file}")
  message(FATAL_ERROR "check_citations.cmake: ${notes_file} is missing")
endif()
file(READ "${notes_file}" notes)
string(REGEX MATCHALL "\n## [0-9]+\\." headings "\n${notes}")
set(sections "")
foreach(heading IN LISTS headings)
  string(REGEX MATCH "[0-9]+" number "${heading}")
  list(APPEND sections "${number}")
endforeach()
if(NOT sections)
  message(FATAL_ERROR "check_citations.cmake: docs/physics.md has no numbered section (## N.)")
endif()

# What a comment puts between the words of a wrapped line: spaces, line breaks, // //! # *.
set(gap "[ \t\r\n/!#*]*")
set(old_name "[Pp]hysics${gap}[Rr]eference")
set(outside "\\.\\./shared|shared/design\\.md|shared/reference")
set(section_list "§[0-9]+(( ?- ?| ?– ?| and | or |, )(§)?[0-9]+)*")
set(citation "(docs/)?physics\\.md\\)?${gap}${section_list}")

file(GLOB_RECURSE candidates LIST_DIRECTORIES false RELATIVE "${SOURCE_DIR}"
     "${SOURCE_DIR}/include/*" "${SOURCE_DIR}/examples/*" "${SOURCE_DIR}/docs/*"
     "${SOURCE_DIR}/tests/*" "${SOURCE_DIR}/bench/*" "${SOURCE_DIR}/cmake/*")
list(APPEND candidates README.md CMakeLists.txt)
list(SORT candidates)

# The line of the first occurrence of `text` at or after byte `from` of `content`, and the byte
# after it, from which to look for the next hit.
function(locate content text from out_line out_next)
  string(SUBSTRING "${content}" ${from} -1 tail)
  string(FIND "${tail}" "${text}" at)
  math(EXPR start "${from} + ${at}")
  string(SUBSTRING "${content}" 0 ${start} head)
  string(REGEX MATCHALL "\n" breaks "${head}")
  list(LENGTH breaks n)
  math(EXPR line "${n} + 1")
  string(LENGTH "${text}" length)
  math(EXPR next "${start} + ${length}")
  set(${out_line} ${line} PARENT_SCOPE)
  set(${out_next} ${next} PARENT_SCOPE)
endfunction()

set(problems "")
set(checked 0)
foreach(file IN LISTS candidates)
  if(NOT file MATCHES "\\.(hpp|h|cpp|cmake|txt|md|py|sh|gp|json|in)$")
    continue()
  endif()
  if(file STREQUAL "tests/check_citations.cmake")
    continue()
  endif()
  math(EXPR checked "${checked} + 1")
  file(READ "${SOURCE_DIR}/${file}" content)
  # A semicolon is a list separator to CMake; it cites nothing, so none can split a result.
  string(REPLACE ";" "," content "${content}")

  foreach(rule IN ITEMS old_name outside)
    set(pattern "${${rule}}")
    string(REGEX MATCHALL "${pattern}" hits "${content}")
    set(from 0)
    foreach(hit IN LISTS hits)
      locate("${content}" "${hit}" ${from} line from)
      string(REGEX REPLACE "[\r\n]+[ \t/!#*]*" " " shown "${hit}")
      if(rule STREQUAL "old_name")
        list(APPEND problems "${file}:${line}: \"${shown}\": cite docs/physics.md §N instead")
      else()
        list(APPEND problems "${file}:${line}: \"${shown}\" is outside the repository")
      endif()
    endforeach()
  endforeach()

  string(REGEX MATCHALL "${citation}" hits "${content}")
  set(from 0)
  foreach(hit IN LISTS hits)
    locate("${content}" "${hit}" ${from} line from)
    string(REGEX REPLACE "[\r\n]+[ \t/!#*]*" " " shown "${hit}")
    if(NOT hit MATCHES "^docs/" AND NOT file MATCHES "^docs/")
      list(APPEND problems "${file}:${line}: \"${shown}\": write docs/physics.md")
    endif()
    string(REGEX REPLACE "^(docs/)?physics\\.md" "" numbers_text "${hit}")
    string(REGEX MATCHALL "[0-9]+" numbers "${numbers_text}")
    foreach(number IN LISTS numbers)
      if(NOT number IN_LIST sections)
        list(APPEND problems
             "${file}:${line}: \"${shown}\": docs/physics.md has no section ${number}")
      endif()
    endforeach()
  endforeach()
endforeach()

if(problems)
  list(LENGTH problems count)
  list(JOIN problems "\n  " text)
  message(FATAL_ERROR "${count} citation(s) that do not resolve inside the repository:\n  ${text}")
endif()
list(JOIN sections ", " section_text)
message(STATUS "${checked} files: every citation resolves (docs/physics.md §${section_text})")

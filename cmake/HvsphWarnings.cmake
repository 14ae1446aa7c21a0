# hvsph_target_warnings(<target>)
#
# Adds the project's warning flags to one of hvsph's own targets (tests,
# examples, benchmarks). Never applied to the hvsph library target itself, so
# consumers do not inherit any flags. Honours HVSPH_WARNINGS_AS_ERRORS.
include_guard(GLOBAL)

function(hvsph_target_warnings target)
  if(MSVC)
    target_compile_options(${target} PRIVATE /W4)
    if(HVSPH_WARNINGS_AS_ERRORS)
      target_compile_options(${target} PRIVATE /WX)
    endif()
  else()
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
    if(HVSPH_WARNINGS_AS_ERRORS)
      target_compile_options(${target} PRIVATE -Werror)
    endif()
  endif()
endfunction()

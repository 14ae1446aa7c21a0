# hvsph_target_warnings(<target>)
#
# Adds the project's warning flags to one of hvsph's own targets (tests,
# examples, benchmarks). Never applied to the hvsph library target itself, so
# consumers do not inherit any flags. Honours HVSPH_WARNINGS_AS_ERRORS.
#
# With clang it also turns off LLVM's OpenMPOpt pass, where the compiler
# accepts the option: at -O3 that pass took 44 % of a test unit's compile time
# (clang 14, -ftime-trace), and the unit compiles in 55 s instead of 75 s
# without it, while the steps it compiles ran no slower (docs/performance.md,
# "Build times"). The pass optimises calls into the OpenMP runtime, of which
# hvsph makes a few per loop.
include_guard(GLOBAL)
include(CheckCXXCompilerFlag)

if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  check_cxx_compiler_flag("-mllvm -openmp-opt-disable" HVSPH_HAS_OPENMP_OPT_DISABLE)
endif()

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
  if(HVSPH_HAS_OPENMP_OPT_DISABLE)
    target_compile_options(${target} PRIVATE "SHELL:-mllvm -openmp-opt-disable")
  endif()
endfunction()

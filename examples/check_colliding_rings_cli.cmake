# Checks the colliding_rings example (run by CTest, label `cli`):
#
#   cmake -DPROGRAM=<colliding_rings> -DMODE=<cured|clumped> [-DARGS=a|b|c]
#         -P check_colliding_rings_cli.cmake
#
# ARGS separates the program's arguments with '|'. MODE
#   cured    with the artificial stress (--json): the rings rebound (their separation speed over
#            the approach speed, -1 at the start, above 0.5), they stay two bodies (2 fragments,
#            no single particle), no particle is within half a spacing of another, and the
#            energy is kept to 1e-4;
#   clumped  without it, the asserted negative result: the tensile instability clumps them (more
#            than 3 % of the particles within half a spacing of another, the closest pair within
#            0.2 spacings) and breaks them into more than 2 fragments.
# Its bad options are check_bad_cli.cmake's.
cmake_minimum_required(VERSION 3.25)

set(CHECK_NAME colliding_rings)
set(REQUIRED_VARS PROGRAM MODE)
include(${CMAKE_CURRENT_LIST_DIR}/cli_check_common.cmake)

run_program(--json)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "expected exit 0:\n${shown}")
endif()
message(STATUS "${out}")
foreach(key separation_speed_ratio fragments single_particles clumped_share min_gap energy_drift)
  string(JSON ${key} GET "${out}" ${key})
endforeach()
if(energy_drift GREATER 1e-4)
  message(FATAL_ERROR "the energy changed by ${energy_drift}:\n${shown}")
endif()
if(MODE STREQUAL "cured")
  if(NOT separation_speed_ratio GREATER 0.5 OR NOT fragments EQUAL 2
      OR NOT single_particles EQUAL 0 OR NOT clumped_share EQUAL 0 OR NOT min_gap GREATER 0.5)
    message(FATAL_ERROR "with the artificial stress the rings should rebound whole:\n${shown}")
  endif()
elseif(MODE STREQUAL "clumped")
  if(NOT clumped_share GREATER 0.03 OR NOT min_gap LESS 0.2 OR NOT fragments GREATER 2)
    message(FATAL_ERROR "without the artificial stress the rings should clump:\n${shown}")
  endif()
else()
  message(FATAL_ERROR "unknown MODE ${MODE}")
endif()

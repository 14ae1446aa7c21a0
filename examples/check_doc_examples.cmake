# Run with `cmake -DPROGRAM=<example> -DMODE=<readme|custom_eos|custom_interaction|custom_effect>
# -P check_doc_examples.cmake`:
# runs one of the examples that the docs show and checks the numbers it prints.
#
# readme (examples/readme_example.cpp, the README's C++ example: seed case 4-1289, RZ, 0.8 mm,
#   riemann-nc): docs/validation.md's table of every run gives at 0.8 mm 74 particles, the
#   projectile material's centre of mass at 6.04 km/s, all debris at 5.47 km/s, axial momentum
#   kept to 2.1e-16 and energy to 7.8e-6. The mean velocities printed here are those of the
#   last instant, not fitted slopes, so they get a margin of about 3 %. With -DSOURCE=<the .cpp>
#   -DREADME=<README.md>, also that the README shows the source exactly.
# custom_eos (examples/custom_eos.cpp, docs/architecture.md: a stiffened-gas water shock tube):
#   the star-region pressure and velocity against the exact solution (to 1 %), the L1 errors,
#   and the budgets: the held ends at rest change the momentum by (p_L - p_R) t = 0.09999 and
#   do no work. With -DSOURCE and -DDOC, also that the source holds the doc's listing.
# custom_interaction (examples/custom_interaction.cpp, docs/architecture.md: a user-defined
#   pair interaction on the seed's shock tube): the L1 errors and the energy; with
#   -DSOURCE=<the .cpp> -DDOC=<architecture.md>, also that the source holds the doc's listing.
# custom_effect (examples/custom_effect.cpp, docs/architecture.md: a user-written effect, drag
#   with frictional heating, on a moving slab): the mean velocity against exp(-t/τ) (the pair
#   forces cancel in the sum; the time step's error only), the energy kept, every step but the
#   last limited by the effect's vote; with -DSOURCE and -DDOC, also that the source holds the doc's listing.
cmake_minimum_required(VERSION 3.25)
foreach(var IN ITEMS PROGRAM MODE)
  if(NOT ${var})
    message(FATAL_ERROR "check_doc_examples.cmake: ${var} must be set")
  endif()
endforeach()
execute_process(COMMAND "${PROGRAM}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "${PROGRAM} printed:\n${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${PROGRAM} exited with ${rc}")
endif()

# value_of(<out var> <name> <regex with one number group>)
function(value_of var name regex)
  if(NOT out MATCHES "${regex}")
    message(FATAL_ERROR "${MODE}: no ${name} in the output (expected /${regex}/)")
  endif()
  set(${var} "${CMAKE_MATCH_1}" PARENT_SCOPE)
endfunction()

# check_range(<name> <value> <low> <high>); CMake compares numbers as doubles (1e-12 included).
function(check_range name value low high)
  if(value LESS low OR value GREATER high)
    message(FATAL_ERROR "${MODE}: ${name} = ${value}, expected in [${low}, ${high}]")
  endif()
  message(STATUS "${name} = ${value} in [${low}, ${high}]")
endfunction()

# check_listing(<regex of the listing's body> <name>): the ```cpp listing of DOC matching the
# regex is in SOURCE verbatim (given SOURCE and DOC).
function(check_listing regex name)
  if(NOT (SOURCE AND DOC))
    return()
  endif()
  file(READ "${SOURCE}" source_text)
  file(READ "${DOC}" doc_text)
  if(NOT doc_text MATCHES "```cpp\n(${regex})```")
    message(FATAL_ERROR "${DOC}: no ```cpp listing of ${name}")
  endif()
  string(FIND "${source_text}" "${CMAKE_MATCH_1}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${SOURCE} does not hold the listing of ${DOC} verbatim")
  endif()
  message(STATUS "${SOURCE} holds the listing of ${DOC} verbatim")
endfunction()

set(number "([-+0-9.eE]+)")
if(MODE STREQUAL "readme")
  # The README shows the example's source exactly (given SOURCE and README).
  if(SOURCE AND README)
    file(READ "${SOURCE}" source_text)
    file(READ "${README}" readme_text)
    string(FIND "${readme_text}" "```cpp\n${source_text}```" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "${README} does not show ${SOURCE} exactly in a ```cpp block")
    endif()
    message(STATUS "README.md shows ${SOURCE} exactly")
  endif()
  value_of(n "particle count" "([0-9]+) particles")
  check_range("particle count" ${n} 74 74)
  value_of(v "projectile material velocity" "projectile material: ${number} km/s")
  check_range("projectile material velocity" ${v} 5.85 6.25)
  value_of(v "debris velocity" "debris: ${number} km/s")
  check_range("debris velocity" ${v} 5.30 5.65)
  value_of(v "axial momentum change" "axial momentum change ${number},")
  check_range("axial momentum change" ${v} 0 1e-12)
  value_of(v "energy change" "energy change ${number}")
  check_range("energy change" ${v} 0 1e-4)
elseif(MODE STREQUAL "custom_eos")
  # The listing of docs/architecture.md, "Adding an equation of state", is in the source
  # verbatim (given SOURCE and DOC).
  check_listing("//! Stiffened gas[^`]*struct StiffenedGas[^`]*" StiffenedGas)
  value_of(p "star pressure" "p = ${number} GPa \\(exact")
  value_of(p_exact "exact star pressure" "GPa \\(exact ${number}\\)")
  value_of(u "star velocity" "u = ${number} km/s \\(exact")
  value_of(u_exact "exact star velocity" "km/s \\(exact ${number}\\)")
  # The exact star state of this tube (ExactRiemann on p + p∞): p* = 0.45576 GPa, u* = 0.23160 km/s.
  check_range("exact p*" ${p_exact} 0.4557 0.4558)
  check_range("exact u*" ${u_exact} 0.2315 0.2317)
  check_range("star pressure (p* +- 1 %)" ${p} 0.4512 0.4603)
  check_range("star velocity (u* +- 1 %)" ${u} 0.2293 0.2339)
  # Measured (400 particles, riemann2): L1 ρ 1.53e-3, L1 u 2.77e-3, L1 p 6.16e-3 (800 particles:
  # 8.7e-4, 1.5e-3, 3.5e-3); the bounds leave about 50 % of room.
  value_of(v "L1 rho" "L1 rho ${number},")
  check_range("L1 rho" ${v} 0 2.5e-3)
  value_of(v "L1 u" "L1 u ${number},")
  check_range("L1 u" ${v} 0 4e-3)
  value_of(v "L1 p" "L1 p ${number}")
  check_range("L1 p" ${v} 0 9e-3)
  value_of(v "momentum change" "momentum change ${number} \\(")
  check_range("momentum change ((p_L - p_R) t = 0.09999 +- 0.1 %)" ${v} 0.09989 0.10009)
  value_of(v "energy change" "energy change ${number}")
  check_range("energy change" ${v} 0 1e-5)
elseif(MODE STREQUAL "custom_interaction")
  # The listing of docs/architecture.md, "Adding an interaction", is in the source verbatim
  # (given SOURCE and DOC).
  check_listing("//! dv_i/dt[^`]*struct PressureOverRhoSquared[^`]*" PressureOverRhoSquared)
  # Inviscid SPH on the seed's tube (seed-kbar, 200 particles, η = 1.45): measured L1 ρ 1.20e-2,
  # L1 u 4.79e-3, L1 p 3.73e-3, energy drift 5.4e-6 (standard SPH with viscosity, for
  # comparison: L1 ρ 9.6e-3, docs/accuracy-cost.md).
  value_of(v "L1 rho" "L1 rho ${number},")
  check_range("L1 rho" ${v} 0 1.6e-2)
  value_of(v "L1 u" "L1 u ${number},")
  check_range("L1 u" ${v} 0 7e-3)
  value_of(v "L1 p" "L1 p ${number},")
  check_range("L1 p" ${v} 0 5.5e-3)
  value_of(v "energy drift" "energy drift ${number}")
  check_range("energy drift" ${v} 0 1e-4)
elseif(MODE STREQUAL "custom_effect")
  # The listing of docs/architecture.md, "Adding an effect", is in the source verbatim.
  check_listing("//! Linear drag[^`]*struct FrictionHeating[^`]*" FrictionHeating)
  value_of(v "mean velocity" "mean velocity ${number} ")
  # SSP-RK2 at the effect's dt = τ/10 on dv/dt = -v/τ: the centre of mass's error is the
  # integrator's, about 1.8e-4 a step (20 steps)
  check_range("mean velocity" ${v} 0.1350 0.1365)
  # against the exact exp(-2): SSP-RK2's excess at dt = τ/10, (1 - h + h²/2)^20 / exp(-2) - 1
  # with h = 1/10, is 3.60e-3
  value_of(excess "excess over exp(-t/tau)" "excess ${number}\\)")
  check_range("excess over exp(-t/tau) (SSP-RK2: 3.60e-3)" ${excess} 3.5e-3 3.7e-3)
  value_of(v "energy change" "energy change ${number}")
  check_range("energy change" ${v} 0 1e-3)
  value_of(steps "steps" "steps ${number},")
  value_of(limited "steps limited by the effect" ", ${number} limited by friction_heating")
  math(EXPR others "${steps} - ${limited}")
  check_range("steps not limited by the effect (the last, shortened to land on t)" ${others} 0 1)
else()
  message(FATAL_ERROR "check_doc_examples.cmake: unknown MODE '${MODE}'")
endif()

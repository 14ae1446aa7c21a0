# hvsph_run_solvers: hvsph-run's Solver specialisations (run_solvers_*.cpp, one a geometry),
# compiled once for hvsph-run and for every target that links hvsph_scheme_runs; hvsph-run links
# this library alone, so that building it on its own compiles its own solvers and no others.
#
# hvsph_scheme_runs: compiled once for the tests, benchmarks and examples (but the two that the
# README builds on their own: examples/CMakeLists.txt), which link it and see explicit
# instantiation declarations instead (HVSPH_COMPILED_SCHEME_RUNS): the
# shock tubes' and plate impacts' runs of every named interaction (hvsph::simulate_shock_tube,
# hvsph::simulate_plate_impact over ShockTubeInteractions and PlateImpactInteractions), and the
# Solver specialisations that two or more of those translation units use, one part a
# solvers_*.cpp (include/hvsph/detail/compiled_solvers.hpp lists them). The library stays
# header-only: a user's code instantiates what it uses.
file(GLOB HVSPH_RUN_SOLVER_PARTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/run_solvers_*.cpp)
add_library(hvsph_run_solvers STATIC ${HVSPH_RUN_SOLVER_PARTS})
target_link_libraries(hvsph_run_solvers PUBLIC hvsph::hvsph)
target_compile_definitions(hvsph_run_solvers PUBLIC HVSPH_COMPILED_RUN_SOLVERS)
hvsph_target_warnings(hvsph_run_solvers)

file(GLOB HVSPH_SOLVER_PARTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/solvers_*.cpp)
add_library(hvsph_scheme_runs STATIC shock_tube_runs.cpp plate_impact_runs.cpp
                                     ${HVSPH_SOLVER_PARTS})
target_link_libraries(hvsph_scheme_runs PUBLIC hvsph::hvsph hvsph_run_solvers)
target_compile_definitions(hvsph_scheme_runs PUBLIC HVSPH_COMPILED_SCHEME_RUNS)
hvsph_target_warnings(hvsph_scheme_runs)

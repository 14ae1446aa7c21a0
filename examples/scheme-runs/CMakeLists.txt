# hvsph_scheme_runs: the shock tubes' and plate impacts' runs of every named interaction
# (hvsph::simulate_shock_tube, hvsph::simulate_plate_impact over ShockTubeInteractions and
# PlateImpactInteractions), compiled once. The examples and tests that link it see explicit
# instantiation declarations instead (HVSPH_COMPILED_SCHEME_RUNS), so the 19 solvers are not
# compiled again in each of the 8 translation units that use them. The library stays
# header-only: a user's code instantiates what it uses.
add_library(hvsph_scheme_runs STATIC shock_tube_runs.cpp plate_impact_runs.cpp)
target_link_libraries(hvsph_scheme_runs PUBLIC hvsph::hvsph)
target_compile_definitions(hvsph_scheme_runs PUBLIC HVSPH_COMPILED_SCHEME_RUNS)
hvsph_target_warnings(hvsph_scheme_runs)

// One part of the Solver specialisations compiled once for the project's programs and tests
// (hvsph/detail/compiled_solvers.hpp, HVSPH_COMPILED_SOLVERS_RUN_2D).
#include <hvsph/solver.hpp>

#define HVSPH_INSTANTIATE_SOLVER(...) template class __VA_ARGS__;

namespace hvsph {
HVSPH_COMPILED_SOLVERS_RUN_2D(HVSPH_INSTANTIATE_SOLVER)
}  // namespace hvsph

// The shock tubes' runs of every interaction in hvsph::ShockTubeInteractions, compiled once for
// the project's programs and tests (the explicit instantiation declarations they see:
// scene/shock_tube_run.hpp under HVSPH_COMPILED_SCHEME_RUNS).
#include <hvsph/scene/shock_tube_run.hpp>

namespace hvsph {

template ShockTubeResult simulate_shock_tube(const ShockTube&, Standard<>, SolverSettings);
template ShockTubeResult simulate_shock_tube(const ShockTube&, Riemann, SolverSettings);
template ShockTubeResult simulate_shock_tube(const ShockTube&, RiemannKinematic, SolverSettings);
template ShockTubeResult simulate_shock_tube(const ShockTube&, Riemann2, SolverSettings);
template ShockTubeResult simulate_shock_tube(const ShockTube&, Riemann2Kinematic, SolverSettings);
template ShockTubeResult simulate_shock_tube(const ShockTube&, RiemannSum, SolverSettings);
template ShockTubeResult simulate_shock_tube(const ShockTube&, Riemann2Sum, SolverSettings);
template ShockTubeResult simulate_shock_tube(const ShockTube&, Riemann2SwitchedSum, SolverSettings);
template ShockTubeResult simulate_shock_tube(const ShockTube&, RiemannConductingSum,
                                             SolverSettings);
template ShockTubeResult simulate_shock_tube(const ShockTube&, Riemann2ConductingSum,
                                             SolverSettings);
template ShockTubeResult simulate_shock_tube(const ShockTube&, RiemannHllcSum, SolverSettings);
template ShockTubeResult simulate_shock_tube(const ShockTube&, RiemannExactSum, SolverSettings);

// One run a name: an interaction added to the list needs its line here and in the header.
static_assert([]<class... I>(InteractionList<I...>) {
  return sizeof...(I);
}(ShockTubeInteractions{}) == 12);

}  // namespace hvsph

// The plate impacts' runs of every interaction in hvsph::PlateImpactInteractions, compiled once
// for the project's programs and tests (the explicit instantiation declarations they see:
// scene/plate_impact.hpp under HVSPH_COMPILED_SCHEME_RUNS).
#include <hvsph/scene/plate_impact.hpp>

namespace hvsph {

template PlateImpactResult simulate_plate_impact(const PlateImpact&, Standard<>, SolverSettings,
                                                 PlateImpactMeasurement);
template PlateImpactResult simulate_plate_impact(const PlateImpact&, Riemann, SolverSettings,
                                                 PlateImpactMeasurement);
template PlateImpactResult simulate_plate_impact(const PlateImpact&, RiemannKinematic,
                                                 SolverSettings, PlateImpactMeasurement);
template PlateImpactResult simulate_plate_impact(const PlateImpact&, Riemann2, SolverSettings,
                                                 PlateImpactMeasurement);
template PlateImpactResult simulate_plate_impact(const PlateImpact&, RiemannSum, SolverSettings,
                                                 PlateImpactMeasurement);
template PlateImpactResult simulate_plate_impact(const PlateImpact&, RiemannHybridNoCohesion,
                                                 SolverSettings, PlateImpactMeasurement);
template PlateImpactResult simulate_plate_impact(const PlateImpact&, RiemannHybridCompression,
                                                 SolverSettings, PlateImpactMeasurement);

// One run a name: an interaction added to the list needs its line here and in the header.
static_assert([]<class... I>(InteractionList<I...>) {
  return sizeof...(I);
}(PlateImpactInteractions{}) == 7);

}  // namespace hvsph

// Tests for the policy concepts (concepts.hpp, interaction/pair.hpp), at compile time: every
// policy of the library satisfies its concept in every geometry; an unrelated type (int) does
// not; and for each concept a near miss, a type one step from a valid minimal policy (which is
// checked too, so that the near miss fails for that one step and nothing else), is rejected:
// the concepts say what a policy must have, and a mistake in writing one stops at the concept.
#include <doctest/doctest.h>

#include <hvsph/concepts.hpp>
#include <hvsph/dimension/axisymmetric.hpp>
#include <hvsph/dimension/cartesian.hpp>
#include <hvsph/eos/ideal_gas.hpp>
#include <hvsph/eos/mie_gruneisen.hpp>
#include <hvsph/interaction/pair.hpp>
#include <hvsph/interaction/riemann_contact.hpp>
#include <hvsph/interaction/standard.hpp>
#include <hvsph/kernel/cubic_bspline.hpp>
#include <hvsph/neighbour/cell_list.hpp>

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "unity_namespace.hpp"

namespace HVSPH_UNITY_ID {

using hvsph::Axisymmetric;
using hvsph::Line;
using hvsph::Plane;
using hvsph::Space;

namespace {

// ---------------------------------------------------------------------------------------------
// The library's policies.

template <class D>
constexpr bool library_policies_fit = hvsph::Dimension<D>&& hvsph::Kernel<hvsph::CubicBSpline, D>&&
    hvsph::NeighbourSearch<hvsph::CellList<D>, D>&& hvsph::NeighbourSearch<
        hvsph::BruteForceSearch<D>, D>&& hvsph::PairInteraction<hvsph::Standard<>, D>&&
        hvsph::PairInteraction<hvsph::Standard<hvsph::MonaghanViscosity, hvsph::NoHeatFlux>, D>&&
            hvsph::PairInteraction<
                hvsph::Standard<hvsph::NoViscosity, hvsph::ArtificialConductivity>, D>&&
                hvsph::PairInteraction<hvsph::Standard<hvsph::NoViscosity, hvsph::NoHeatFlux>, D>&&
                    hvsph::PairInteraction<hvsph::Riemann, D>&& hvsph::PairInteraction<
                        hvsph::Riemann2, D>&& hvsph::PairInteraction<hvsph::RiemannKinematic, D>&&
                        hvsph::PairInteraction<hvsph::Riemann2Kinematic, D>&&
                            hvsph::PairInteraction<hvsph::RiemannNoCohesion, D>&&
                                hvsph::PairInteraction<hvsph::RiemannKinematicNoCohesion, D>&&
                                    hvsph::PairInteraction<hvsph::Riemann2NoCohesion, D>;

static_assert(library_policies_fit<Line>);
static_assert(library_policies_fit<Plane>);
static_assert(library_policies_fit<Space>);
static_assert(library_policies_fit<Axisymmetric>);
static_assert(hvsph::EquationOfState<hvsph::IdealGas>);
static_assert(hvsph::EquationOfState<hvsph::MieGruneisen>);

// ---------------------------------------------------------------------------------------------
// Unrelated types, and policies given where another family is asked for.

static_assert(!hvsph::Dimension<int>);
static_assert(!hvsph::Kernel<int, Line>);
static_assert(!hvsph::EquationOfState<int>);
static_assert(!hvsph::NeighbourSearch<int, Line>);
static_assert(!hvsph::PairInteraction<int, Line>);

static_assert(!hvsph::Dimension<hvsph::CubicBSpline>);
static_assert(!hvsph::Kernel<hvsph::CubicBSpline, int>);  // a kernel, but int is no geometry
static_assert(!hvsph::Kernel<hvsph::IdealGas, Line>);
static_assert(!hvsph::EquationOfState<hvsph::CubicBSpline>);
static_assert(!hvsph::NeighbourSearch<hvsph::CellList<Line>, int>);
static_assert(!hvsph::PairInteraction<hvsph::Riemann, int>);
static_assert(!hvsph::PairInteraction<hvsph::MonaghanViscosity, Line>);  // a part, not a whole

// ---------------------------------------------------------------------------------------------
// Near misses. Each valid minimal policy below derives from its near miss and adds the one
// member that the near miss lacks, or the two differ in one signature. The members are only
// declared: a concept looks at them in unevaluated contexts and never calls them.

//! A geometry that forgot `has_axis`.
struct GeometryWithoutAxisTrait {
  using Vector = Eigen::Matrix<double, 1, 1>;
  static constexpr int dims = 1;
  static constexpr bool has_geometric_sources = false;
  static double kernel_mass(double m, const Vector& x);
  static double volume(double m, double rho, const Vector& x);
};
struct MinimalGeometry : GeometryWithoutAxisTrait {
  static constexpr bool has_axis = false;
};
static_assert(hvsph::Dimension<MinimalGeometry>);
static_assert(!hvsph::Dimension<GeometryWithoutAxisTrait>);

//! A geometry whose volume(m, ρ, x) lost its density argument.
struct GeometryWithVolumeOfMass : GeometryWithoutAxisTrait {
  static constexpr bool has_axis = false;
  static double volume(double m, const Vector& x);
};
static_assert(!hvsph::Dimension<GeometryWithVolumeOfMass>);

//! A kernel without the factorised slope shape_slope(q) (one written for value and gradient
//! alone).
struct KernelWithoutShapeSlope {
  static constexpr double support = 2.0;
  template <int Dims>
  static double value(double q, double h);
  template <int Dims>
  static double gradient(double q, double h);
  template <int Dims>
  static double gradient_scale(double h);
};
struct MinimalKernel : KernelWithoutShapeSlope {
  static double shape_slope(double q);
};
static_assert(hvsph::Kernel<MinimalKernel, Line>);
static_assert(hvsph::Kernel<MinimalKernel, Axisymmetric>);
static_assert(!hvsph::Kernel<KernelWithoutShapeSlope, Line>);

//! A kernel of one dimension only: value, gradient and gradient_scale are not templates on the
//! number of dimensions.
struct KernelOfOneDimension {
  static constexpr double support = 2.0;
  static double value(double q, double h);
  static double gradient(double q, double h);
  static double gradient_scale(double h);
  static double shape_slope(double q);
};
static_assert(!hvsph::Kernel<KernelOfOneDimension, Line>);

//! The minimal equation of state, and two near misses: state() returns the pressure alone, and
//! state() is not const (the solver holds its materials as const).
struct MinimalEos {
  hvsph::EosState state(double rho, double e) const;
};
struct EosReturningPressure {
  double state(double rho, double e) const;
};
struct EosWithMutableState {
  hvsph::EosState state(double rho, double e);
};
static_assert(hvsph::EquationOfState<MinimalEos>);
static_assert(!hvsph::EquationOfState<EosReturningPressure>);
static_assert(!hvsph::EquationOfState<EosWithMutableState>);

//! A neighbour search without neighbours(i), the base of the minimal one and of a near miss whose
//! neighbours(i) returns a count instead of the indices.
struct SearchWithoutNeighbours {
  void build(const std::vector<Line::Vector>& x, const std::vector<double>& h, double support);
  std::span<const std::uint32_t> cell_order() const;
  std::size_t pair_count() const;
};
struct MinimalSearch : SearchWithoutNeighbours {
  std::span<const std::uint32_t> neighbours(std::size_t i) const;
};
struct SearchCountingNeighbours : SearchWithoutNeighbours {
  std::size_t neighbours(std::size_t i) const;
};
static_assert(hvsph::NeighbourSearch<MinimalSearch, Line>);
static_assert(!hvsph::NeighbourSearch<SearchWithoutNeighbours, Line>);
static_assert(!hvsph::NeighbourSearch<SearchCountingNeighbours, Line>);
static_assert(!hvsph::NeighbourSearch<MinimalSearch, Plane>);  // build() takes 1D positions

//! A pair interaction without rate(i, j, g), the base of the minimal one and of a near miss whose
//! rate() returns both particles' rates (PairRates, what the optional pair_rates() returns)
//! instead of i's (PairRate).
struct InteractionWithoutRate {
  static constexpr bool needs_gradients = false;
  template <hvsph::Dimension D>
  using State = hvsph::PairState<D>;
  template <hvsph::Dimension D>
  double signal_velocity(const State<D>& i, const State<D>& j,
                         const hvsph::PairGeometry<D>& g) const;
};
struct MinimalInteraction : InteractionWithoutRate {
  template <hvsph::Dimension D>
  hvsph::PairRate<D> rate(const State<D>& i, const State<D>& j,
                          const hvsph::PairGeometry<D>& g) const;
};
struct InteractionRatingBoth : InteractionWithoutRate {
  template <hvsph::Dimension D>
  hvsph::PairRates<D> rate(const State<D>& i, const State<D>& j,
                           const hvsph::PairGeometry<D>& g) const;
};
static_assert(hvsph::PairInteraction<MinimalInteraction, Line>);
static_assert(hvsph::PairInteraction<MinimalInteraction, Axisymmetric>);
static_assert(!hvsph::PairInteraction<InteractionWithoutRate, Line>);
static_assert(!hvsph::PairInteraction<InteractionRatingBoth, Line>);

}  // namespace

TEST_CASE("concepts: the checks of this file are static_asserts; it compiled, so they hold") {
  CHECK(library_policies_fit<Line>);
  CHECK_FALSE(hvsph::EquationOfState<EosReturningPressure>);
}

}  // namespace HVSPH_UNITY_ID

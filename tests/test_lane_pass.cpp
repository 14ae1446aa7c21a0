// The pair pass across lanes (evaluation/lane_pass.hpp): its rates and signal velocities are
// those of the pass that takes one pair at a time, bit for bit, for each first-order family
// (Standard and its run-time switches, the seed's contact solver, the two-shock solver with the
// hybrid density, the exact gas solver), in 1D, 2D and 3D, with a pair of coincident particles
// (no force) and with lists whose last chunk is partly padding. A term switched off at run time
// gives the rates of the interaction with that term compiled out, bit for bit.
#include <doctest/doctest.h>

#include <hvsph/hvsph.hpp>

#include "bit_identity.hpp"
#include "jittered_lattice.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "unity_namespace.hpp"

namespace HVSPH_UNITY_ID {

namespace {

template <class D, class I>
using SolverOf = hvsph::Solver<D, hvsph::CubicBSpline, I, hvsph::IdealGas>;

//! A jittered lattice (unequal h, so each pair is listed with either particle) with one particle
//! placed on its neighbour: a coincident pair.
template <class D>
hvsph::Particles<D> lattice_with_coincident_pair(int cells) {
  hvsph::Particles<D> p = test_support::lattice<D>(cells, 0.25, 0.5, 11);
  p.x[1] = p.x[0];
  return p;
}

//! How two evaluations differ: whether they are the same bits (rates and signal velocities), and
//! the largest difference of a rate relative to the largest of its kind.
struct Difference {
  bool same_bits = true;
  double relative = 0.0;
};
template <class D, class EvA, class EvB>
Difference difference(const EvA& a, const EvB& b) {
  const auto& ra = a.rates();
  const auto& rb = b.rates();
  const std::size_t n = ra.drho.size();
  REQUIRE(rb.drho.size() == n);
  double scale_rho = 0.0, scale_v = 0.0, scale_e = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    scale_rho = std::max(scale_rho, std::abs(ra.drho[i]));
    scale_v = std::max(scale_v, ra.dv[i].norm());
    scale_e = std::max(scale_e, std::abs(ra.de[i]));
  }
  Difference out;
  for (std::size_t i = 0; i < n; ++i) {
    out.same_bits = out.same_bits && same_bits(ra.drho[i], rb.drho[i]) &&
                    same_bits(ra.de[i], rb.de[i]) && same_bits(a.signal()[i], b.signal()[i]);
    for (int d = 0; d < D::dims; ++d) {
      out.same_bits = out.same_bits && same_bits(ra.dv[i][d], rb.dv[i][d]);
    }
    out.relative =
        std::max({out.relative, std::abs(ra.drho[i] - rb.drho[i]) / scale_rho,
                  (ra.dv[i] - rb.dv[i]).norm() / scale_v, std::abs(ra.de[i] - rb.de[i]) / scale_e,
                  std::abs(a.signal()[i] - b.signal()[i]) / b.signal()[i]});
  }
  return out;
}

//! The two passes agree: bit for bit where the compiler contracts no a·b + c into an FMA (the
//! portable flags, -ffp-contract=off), else within round-off, as it contracts the two loops'
//! arithmetic differently (the native preset: -march=native on a CPU with FMA).
void check_same(const Difference& d) {
  CAPTURE(d.relative);
  if constexpr (contracts_fma)
    CHECK(d.relative <= 1e-13);
  else
    CHECK(d.same_bits);
}

//! The lane pass against one pair at a time, both with interaction `interaction`.
template <class D, class I>
void check_lanes_match(int cells, const I& interaction = {}) {
  CAPTURE(D::dims);
  using Lanes = hvsph::PairPassOf<I, true>;
  using OneByOne = hvsph::PairPassOf<I, false>;
  static_assert(SolverOf<D, Lanes>::Evaluator::across_lanes);
  static_assert(!SolverOf<D, OneByOne>::Evaluator::across_lanes);
  SolverOf<D, Lanes> lanes(lattice_with_coincident_pair<D>(cells), {hvsph::IdealGas(1.4)},
                           Lanes{interaction});
  SolverOf<D, OneByOne> one_by_one(lattice_with_coincident_pair<D>(cells), {hvsph::IdealGas(1.4)},
                                   OneByOne{interaction});
  lanes.evaluate_rates();
  one_by_one.evaluate_rates();
  CHECK(lanes.particles().id == one_by_one.particles().id);
  check_same(difference<D>(lanes.evaluator(), one_by_one.evaluator()));
  bool finite = true;
  for (const double de : lanes.evaluator().rates().de) finite = finite && std::isfinite(de);
  CHECK(finite);                   // the coincident pair's lane (NaN) is left out
  if constexpr (!contracts_fma) {  // a step of each: the same state
    lanes.step();
    one_by_one.step();
    CHECK(first_difference(lanes.particles(), one_by_one.particles()) == lanes.particles().size());
  }
}

}  // namespace

TEST_CASE("the pair pass across lanes gives the bits of one pair at a time") {
  check_lanes_match<hvsph::Space>(9, hvsph::Standard<>{});
  check_lanes_match<hvsph::Line>(40, hvsph::Standard<>{});
  check_lanes_match<hvsph::Plane>(14, hvsph::Riemann{});
  check_lanes_match<hvsph::Space>(8, hvsph::RiemannHybridNoCohesion{});
  check_lanes_match<hvsph::Space>(8, hvsph::RiemannExactSum{});
}

TEST_CASE("Standard: a term switched off at run time gives the bits of it compiled out") {
  using D = hvsph::Space;
  using Lanes = hvsph::PairPassOf<hvsph::Standard<>, true>;
  using NoneLanes = hvsph::PairPassOf<hvsph::StandardNoDissipation, true>;
  const hvsph::Standard<> off{hvsph::MonaghanViscosity(0.0, 0.0),
                              hvsph::ArtificialConductivity(0.0)};
  check_lanes_match<D>(8, off);
  SolverOf<D, Lanes> switched(lattice_with_coincident_pair<D>(8), {hvsph::IdealGas(1.4)},
                              Lanes{off});
  SolverOf<D, NoneLanes> compiled(lattice_with_coincident_pair<D>(8), {hvsph::IdealGas(1.4)});
  switched.evaluate_rates();
  compiled.evaluate_rates();
  CHECK(difference<D>(switched.evaluator(), compiled.evaluator()).same_bits);
}

}  // namespace HVSPH_UNITY_ID

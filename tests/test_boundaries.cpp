// Boundaries (boundary/): a reflecting wall is a mirror: gas at rest beside it stays at rest
// (its ghosts fill the kernel: no pressure deficit), and a slab that strikes it gives, to
// round-off, the half of the symmetric collision of two slabs, with either pair pass; the RZ
// axis mirror is a solver's own boundary.
#include <doctest/doctest.h>

#include "support.hpp"

#include <hvsph/boundary/reflecting_wall.hpp>
#include <hvsph/effects/constant_acceleration.hpp>
#include <hvsph/dimension/axisymmetric.hpp>
#include <hvsph/dimension/cartesian.hpp>
#include <hvsph/eos/ideal_gas.hpp>
#include <hvsph/interaction/riemann_contact.hpp>
#include <hvsph/interaction/standard.hpp>
#include <hvsph/kernel/cubic_bspline.hpp>
#include <hvsph/solver.hpp>

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <vector>

#include "unity_namespace.hpp"

namespace HVSPH_UNITY_ID {

namespace {
using hvsph::Line;
using V = Line::Vector;
using Wall = hvsph::ReflectingWall<Line>;
template <class I, class... Options>
using SolverOf = hvsph::Solver<Line, hvsph::CubicBSpline, I, hvsph::IdealGas, Options...>;

//! n particles at x = (k + ½) dx moving at v (the right half), and with `mirror` their images.
hvsph::Particles<Line> gas(int n, double v, bool mirror) {
  hvsph::Particles<Line> p;
  const double dx = 1.0 / n;
  for (int k = 0; k < n; ++k) {
    p.add(V((k + 0.5) * dx), V(v), dx, 1.0, 1.0);
    if (mirror) p.add(V(-(k + 0.5) * dx), V(-v), dx, 1.0, 1.0);
  }
  return p;
}
}  // namespace

TEST_CASE("gas at rest beside a reflecting wall stays at rest") {
  SolverOf<hvsph::Riemann, hvsph::Boundaries<Wall>> solver(
      gas(100, 0.0, false), {hvsph::IdealGas(1.4)}, {}, {}, {}, hvsph::Boundaries<Wall>{{Wall{}}});
  const hvsph::Rates<Line>& r = solver.evaluate_rates();
  // the ten particles next to the wall (ids 0-9; the far ones feel the free surface at x = 1);
  // the rates are in memory order
  int checked = 0;
  for (std::size_t i = 0; i < solver.particles().size(); ++i) {
    if (solver.particles().id[i] >= 10) continue;
    CHECK(std::abs(r.dv[i][0]) < 1e-12);
    ++checked;
  }
  CHECK(checked == 10);
}

//! Density of the shocked gas next to the plane: the mean over the particles in x ∈ (0, 0.15).
template <class P>
double shocked_density(const P& p) {
  double sum = 0.0;
  int count = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.x[i][0] > 0.0 && p.x[i][0] < 0.15) {
      sum += p.rho[i];
      ++count;
    }
  }
  return sum / count;
}

// The two runs are the same problem, and bit for bit the same discretisation as long as no
// particle of the collision reaches the plane x = 0. The Riemann schemes let the first particle
// reach it at the stagnation point (the two slabs' first particles then pass each other, where
// the wall reflects its particle within the stage): from there on the two runs are two
// discretisations, compared by the shocked density.
TEST_CASE_TEMPLATE("a slab striking a reflecting wall is half of the symmetric collision", I,
                   hvsph::Riemann, hvsph::Standard<>, hvsph::Riemann2) {
  const double t_end = 0.15;
  SolverOf<I, hvsph::Boundaries<Wall>> wall(gas(100, -1.0, false), {hvsph::IdealGas(1.4)}, {}, {},
                                            {}, hvsph::Boundaries<Wall>{{Wall{}}});
  SolverOf<I> both(gas(100, -1.0, true), {hvsph::IdealGas(1.4)});
  bool crossed = false;
  int steps_same = 0;
  double worst_x = 0.0, worst_rho = 0.0, densest_same = 0.0;
  std::vector<double> x_wall(100), rho_wall(100), x_both(200), rho_both(200);
  while (wall.time() < t_end) {
    const hvsph::TimeStepInfo info = wall.step(t_end - wall.time());
    both.step(info.dt);  // the same steps: the collision's is the wall run's
    for (std::size_t i = 0; i < 100; ++i) {
      x_wall[wall.particles().id[i]] = wall.particles().x[i][0];
      rho_wall[wall.particles().id[i]] = wall.particles().rho[i];
    }
    for (std::size_t i = 0; i < 200; ++i) {
      x_both[both.particles().id[i]] = both.particles().x[i][0];
      rho_both[both.particles().id[i]] = both.particles().rho[i];
    }
    for (std::size_t k = 0; k < 100; ++k) crossed = crossed || x_both[2 * k] <= 0.0;
    if (crossed) break;
    ++steps_same;
    for (std::size_t k = 0; k < 100; ++k) {  // particle 2k of the collision is k of the wall run
      worst_x = std::max(worst_x, std::abs(x_wall[k] - x_both[2 * k]));
      worst_rho = std::max(worst_rho, std::abs(rho_wall[k] - rho_both[2 * k]));
      densest_same = std::max(densest_same, rho_wall[k]);
      CHECK(x_wall[k] > 0.0);
    }
  }
  CAPTURE(steps_same);
  CAPTURE(densest_same);
  CAPTURE(worst_x);
  CAPTURE(worst_rho);
  MESSAGE("steps the same: " << steps_same << ", densest then " << densest_same);
  CHECK(densest_same > 1.5);  // compressed against the plane while the runs were the same
  CHECK(worst_x < 1e-10);
  CHECK(worst_rho < 1e-9);
  if constexpr (std::is_same_v<I, hvsph::Standard<>>)
    CHECK(!crossed);  // viscosity keeps them apart
  wall.run_until(t_end);
  both.run_until(t_end);
  const double rho_w = shocked_density(wall.particles()), rho_b = shocked_density(both.particles());
  CAPTURE(rho_w);
  CAPTURE(rho_b);
  CHECK(rho_w > 2.0);  // the reflected shock compressed the gas
  CHECK(std::abs(rho_w - rho_b) < 0.02 * rho_b);
  for (const V& x : wall.particles().x) CHECK(x[0] > 0.0);
}

TEST_CASE("the RZ axis mirror and the held layers are a solver's own boundaries") {
  using RZ =
      hvsph::Solver<hvsph::Axisymmetric, hvsph::CubicBSpline, hvsph::Riemann, hvsph::IdealGas>;
  static_assert(
      std::is_same_v<RZ::BoundaryList,
                     hvsph::Boundaries<hvsph::AxisMirror<hvsph::Axisymmetric>, hvsph::HeldLayers>>);
  using Planar = SolverOf<hvsph::Riemann, hvsph::Boundaries<Wall>>;
  static_assert(std::is_same_v<Planar::BoundaryList, hvsph::Boundaries<hvsph::HeldLayers, Wall>>);
  static_assert(!SolverOf<hvsph::Riemann>::Evaluator::has_ghosts);
  static_assert(Planar::Evaluator::has_ghosts && !Planar::Evaluator::symmetric_pass);
  // the README's example: options in any order, each kind once
  using Column = hvsph::Solver<Line, hvsph::CubicBSpline, hvsph::Riemann, hvsph::IdealGas,
                               hvsph::Effects<hvsph::ConstantAcceleration<Line>>,
                               hvsph::Boundaries<Wall>, hvsph::SspRk3>;
  static_assert(std::is_same_v<Column::TimeIntegration, hvsph::SspRk3>);
  static_assert(std::is_same_v<Column::Search, hvsph::CellList<Line>>);
  static_assert(std::is_same_v<Column::BoundaryList, hvsph::Boundaries<hvsph::HeldLayers, Wall>>);
}

}  // namespace HVSPH_UNITY_ID

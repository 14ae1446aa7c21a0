// Boundaries (boundary/): a reflecting wall is a mirror: gas at rest beside it stays at rest
// (its ghosts fill the kernel: no pressure deficit), and a slab that strikes it gives, to
// round-off, the half of the symmetric collision of two slabs, with either pair pass; the RZ
// axis mirror is a solver's own boundary.
#include <doctest/doctest.h>

#include "support.hpp"

#include <hvsph/boundary/reflecting_wall.hpp>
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
  SolverOf<hvsph::Riemann, hvsph::Boundaries<Wall>> solver(gas(100, 0.0, false), {hvsph::IdealGas(1.4)},
                                                          {}, {}, {}, hvsph::Boundaries<Wall>{{Wall{}}});
  const hvsph::Rates<Line>& r = solver.evaluate_rates();
  // the first ten particles (the rest reach the free surface at x = 1 within the run)
  for (std::size_t i = 0; i < 10; ++i) CHECK(std::abs(r.dv[solver.particles().id[i]][0]) < 1e-12);
}

TEST_CASE_TEMPLATE("a slab striking a reflecting wall is half of the symmetric collision", I,
                   hvsph::Riemann, hvsph::Standard<>, hvsph::Riemann2) {
  const double t_end = 0.15;
  SolverOf<I, hvsph::Boundaries<Wall>> wall(gas(100, -1.0, false), {hvsph::IdealGas(1.4)}, {}, {}, {},
                                            hvsph::Boundaries<Wall>{{Wall{}}});
  SolverOf<I> both(gas(100, -1.0, true), {hvsph::IdealGas(1.4)});
  // the same steps: the collision's time step is that of the wall run
  while (wall.time() < t_end) {
    const hvsph::TimeStepInfo info = wall.step(t_end - wall.time());
    both.step(info.dt);
  }
  std::vector<double> x_wall(100), x_both(200), rho_wall(100), rho_both(200);
  for (std::size_t i = 0; i < 100; ++i) {
    x_wall[wall.particles().id[i]] = wall.particles().x[i][0];
    rho_wall[wall.particles().id[i]] = wall.particles().rho[i];
  }
  for (std::size_t i = 0; i < 200; ++i) {
    x_both[both.particles().id[i]] = both.particles().x[i][0];
    rho_both[both.particles().id[i]] = both.particles().rho[i];
  }
  double worst_x = 0.0, worst_rho = 0.0, densest = 0.0;
  for (std::size_t k = 0; k < 100; ++k) {  // particle 2k of the collision is k of the wall run
    worst_x = std::max(worst_x, std::abs(x_wall[k] - x_both[2 * k]));
    worst_rho = std::max(worst_rho, std::abs(rho_wall[k] - rho_both[2 * k]));
    densest = std::max(densest, rho_wall[k]);
    CHECK(x_wall[k] > 0.0);
  }
  CAPTURE(worst_x);
  CAPTURE(worst_rho);
  CHECK(densest > 2.0);  // the reflected shock compressed the gas
  CHECK(worst_x < 1e-10);
  CHECK(worst_rho < 1e-9);
}

TEST_CASE("the RZ axis mirror and the held layers are a solver's own boundaries") {
  using RZ = hvsph::Solver<hvsph::Axisymmetric, hvsph::CubicBSpline, hvsph::Riemann, hvsph::IdealGas>;
  static_assert(std::is_same_v<RZ::BoundaryList,
                               hvsph::Boundaries<hvsph::AxisMirror<hvsph::Axisymmetric>, hvsph::HeldLayers>>);
  using Planar = SolverOf<hvsph::Riemann, hvsph::Boundaries<Wall>>;
  static_assert(std::is_same_v<Planar::BoundaryList, hvsph::Boundaries<hvsph::HeldLayers, Wall>>);
  static_assert(!SolverOf<hvsph::Riemann>::Evaluator::has_ghosts);
  static_assert(Planar::Evaluator::has_ghosts && !Planar::Evaluator::symmetric_pass);
}

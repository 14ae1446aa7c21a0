// Effects (effects/): a uniform acceleration (ConstantAcceleration) moves the centre of mass of a
// free gas slab on the exact free-fall parabola, keeps kinetic + internal + potential energy, and
// holds an isothermal column at rest on a reflecting wall; held particles keep their velocity
// under it; an effect's time-step vote limits the step and is named; an effect's after-stage
// action runs after every stage; a bad parameter is refused before any work.
#include <doctest/doctest.h>

#include "support.hpp"

#include <hvsph/boundary/reflecting_wall.hpp>
#include <hvsph/dimension/cartesian.hpp>
#include <hvsph/effects/constant_acceleration.hpp>
#include <hvsph/eos/ideal_gas.hpp>
#include <hvsph/interaction/riemann_contact.hpp>
#include <hvsph/interaction/standard.hpp>
#include <hvsph/kernel/cubic_bspline.hpp>
#include <hvsph/solver.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "unity_namespace.hpp"

namespace HVSPH_UNITY_ID {

namespace {

using hvsph::Line;
using V = Line::Vector;
using Gravity = hvsph::ConstantAcceleration<Line>;

template <class I, class... Options>
using SolverOf = hvsph::Solver<Line, hvsph::CubicBSpline, I, hvsph::IdealGas, Options...>;

//! A gas slab of n particles on [0, 1] at ρ = 1, e = 1 (p = 0.4), moving at v0.
hvsph::Particles<Line> slab(int n, double v0) {
  hvsph::Particles<Line> p;
  const double dx = 1.0 / n;
  for (int i = 0; i < n; ++i) p.add(V((i + 0.5) * dx), V(v0), dx, 1.0, 1.0);
  return p;
}

double centre_of_mass(const hvsph::Particles<Line>& p) {
  double mx = 0.0, m = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    mx += p.m[i] * p.x[i][0];
    m += p.m[i];
  }
  return mx / m;
}

}  // namespace

TEST_CASE_TEMPLATE("a free slab falls on the exact parabola under ConstantAcceleration", I,
                   hvsph::Riemann, hvsph::Standard<>) {
  for (const hvsph::Integrator integrator :
       {hvsph::Integrator::ssp_rk2, hvsph::Integrator::leapfrog, hvsph::Integrator::ssp_rk3}) {
    CAPTURE(std::string(hvsph::to_string(integrator)));
    hvsph::SolverSettings settings;
    settings.integrator = integrator;
    const double g = -9.0, v0 = 2.0, t_end = 0.3;
    using Falling = SolverOf<I, hvsph::Effects<Gravity>>;
    Falling solver(slab(100, v0), {hvsph::IdealGas(1.4)}, {}, settings,
                   hvsph::Effects<Gravity>{{Gravity{V(g)}}});
    const double x0 = centre_of_mass(solver.particles());
    const hvsph::Budget<Line> before = solver.budget();
    solver.run_until(t_end);
    const hvsph::Budget<Line> after = solver.budget();
    // Σ m a = M g: the pair forces cancel, and each integrator is exact for a constant force
    const double expected_x = x0 + v0 * t_end + 0.5 * g * t_end * t_end;
    CHECK(std::abs(centre_of_mass(solver.particles()) - expected_x) < 1e-12);
    CHECK(std::abs(after.momentum[0] - before.mass * (v0 + g * t_end)) < 1e-12);
    // the potential energy -Σ m g x is in the budget: kinetic + internal + potential is kept
    CHECK(before.effects == doctest::Approx(-g * before.mass * x0));
    CHECK(hvsph::relative_change(before.total_energy(), after.total_energy()) < 1e-5);
    CHECK(std::abs(after.kinetic - before.kinetic) > 1.0);  // it did fall
  }
}

TEST_CASE("held particles keep their velocity under ConstantAcceleration") {
  // a cold slab (p ≈ 0): the free particles fall freely, the four held ones stay
  hvsph::Particles<Line> p;
  for (int i = 0; i < 60; ++i) p.add(V((i + 0.5) / 60.0), V(0.0), 1.0 / 60.0, 1.0, 1e-10, 0, i < 4);
  SolverOf<hvsph::Riemann, hvsph::Effects<Gravity>> solver(
      p, {hvsph::IdealGas(1.4)}, {}, {}, hvsph::Effects<Gravity>{{Gravity{V(-1.0)}}});
  solver.run_until(0.2);
  const hvsph::Particles<Line>& q = solver.particles();
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (q.held[i])
      CHECK(q.v[i][0] == 0.0);
    else
      CHECK(q.v[i][0] == doctest::Approx(-0.2).epsilon(1e-4));
  }
}

TEST_CASE("an isothermal column on a reflecting wall stays at rest under gravity") {
  // ρ = exp(-z/H) with H = c²/g = 1 (p = ρ, e = 2.5, γ = 1.4, g = 1): equal masses, so the
  // spacing grows with height; a reflecting wall at z = 0 below, 6 held layers on top
  // continuing the profile.
  const double g = 1.0, H = 1.0, top_mass = 1.0 - std::exp(-3.0);  // mass of the column [0, 3H]
  const int n = 300, held = 6;
  const double m = top_mass / n;
  hvsph::Particles<Line> p;
  for (int k = 0; k < n + held; ++k) {
    const double z = -H * std::log(1.0 - (k + 0.5) * m);  // M(z) = 1 - exp(-z/H)
    p.add(V(z), V(0.0), m, std::exp(-z / H), 2.5, 0, k >= n);
  }
  using Wall = hvsph::ReflectingWall<Line>;
  using Column = SolverOf<hvsph::Riemann, hvsph::Effects<Gravity>, hvsph::Boundaries<Wall>>;
  Column solver(p, {hvsph::IdealGas(1.4)}, {}, {}, hvsph::Effects<Gravity>{{Gravity{V(-g)}}},
                hvsph::Boundaries<Wall>{{Wall{0, 0.0, 1.0}}});
  const double t_end = 6.0;                        // two sound crossings of the column (c = 1)
  double fastest_early = 0.0, fastest_late = 0.0;  // in the first and the last third
  while (solver.time() < t_end) {
    solver.step(t_end - solver.time());
    double fastest = 0.0;
    for (const V& v : solver.particles().v) fastest = std::max(fastest, std::abs(v[0]));
    if (solver.time() < t_end / 3) fastest_early = std::max(fastest_early, fastest);
    if (solver.time() > 2 * t_end / 3) fastest_late = std::max(fastest_late, fastest);
  }
  CAPTURE(fastest_early);
  CAPTURE(fastest_late);
  MESSAGE("fastest |v| / c: " << fastest_early << " in the first third, " << fastest_late
                              << " in the last");
  // at rest to Mach 0.05 (the particles settle into the discrete balance of the SPH sums), where
  // a free fall would reach g t = 6, and not growing
  CHECK(fastest_early < 0.05);
  CHECK(fastest_late < 0.05);
  CHECK(fastest_late <= 1.5 * fastest_early);
  for (const V& x : solver.particles().x) CHECK(x[0] > 0.0);
}

namespace {
//! A test effect: votes dt ≤ 1e-3 and counts its after-stage calls.
struct SlowClock {
  std::size_t* calls = nullptr;
  static const char* name() { return "slow_clock"; }
  hvsph::TimeStepVote time_step(const hvsph::Particles<Line>&, const hvsph::Rates<Line>&) const {
    return {1e-3, 7};
  }
  void after_stage(hvsph::Particles<Line>&, std::size_t i) const {
    if (i == 0) ++*calls;
  }
};
static_assert(hvsph::Effect<SlowClock, Line>);
}  // namespace

TEST_CASE("an effect's time-step vote limits the step and is named; its after-stage action runs") {
  std::size_t calls = 0;
  SolverOf<hvsph::Riemann, hvsph::Effects<SlowClock>> solver(
      slab(50, 0.0), {hvsph::IdealGas(1.4)}, {}, {},
      hvsph::Effects<SlowClock>{{SlowClock{&calls}}});
  const hvsph::TimeStepInfo info = solver.step();
  CHECK(info.dt == 1e-3);
  CHECK(info.limit == hvsph::TimeStepLimit::effect);
  CHECK(std::string(info.limited_by()) == "slow_clock");
  CHECK(info.particle == solver.particles().id[7]);
  CHECK(calls == 2);  // SSP-RK2: two stages
}

TEST_CASE("a bad ConstantAcceleration or ReflectingWall is refused, naming it") {
  const std::string bad_g = what_of([] {
    SolverOf<hvsph::Riemann, hvsph::Effects<Gravity>> solver(
        slab(20, 0.0), {hvsph::IdealGas(1.4)}, {}, {}, hvsph::Effects<Gravity>{{Gravity{V(NAN)}}});
  });
  CHECK(contains(bad_g, "ConstantAcceleration"));
  CHECK(contains(bad_g, "g[0]"));
  using Wall = hvsph::ReflectingWall<Line>;
  const std::string bad_wall = what_of([] {
    SolverOf<hvsph::Riemann, hvsph::Boundaries<Wall>> solver(
        slab(20, 0.0), {hvsph::IdealGas(1.4)}, {}, {}, {},
        hvsph::Boundaries<Wall>{{Wall{0, 0.0, 2.0}}});
  });
  CHECK(contains(bad_wall, "ReflectingWall"));
  CHECK(contains(bad_wall, "side"));
}

}  // namespace HVSPH_UNITY_ID

// Tests of the assembled solver (solver.hpp) in 1D: the semi-discrete rates conserve momentum
// and total energy to round-off for every interaction; over 50 SSP-RK2 steps mass is exact,
// momentum conserved to round-off and total energy to the time-integration error; run_until
// lands on its end time; and bad input is rejected with messages that name the field.
#include <doctest/doctest.h>

#include "support.hpp"

#include <hvsph/analysis/conservation.hpp>
#include <hvsph/dimension/cartesian.hpp>
#include <hvsph/eos/ideal_gas.hpp>
#include <hvsph/interaction/riemann_contact.hpp>
#include <hvsph/interaction/standard.hpp>
#include <hvsph/kernel/cubic_bspline.hpp>
#include <hvsph/particles.hpp>
#include <hvsph/solver.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstdint>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "unity_namespace.hpp"

namespace HVSPH_UNITY_ID {

using hvsph::ArtificialConductivity;
using hvsph::CubicBSpline;
using hvsph::IdealGas;
using hvsph::Line;
using hvsph::MonaghanViscosity;
using hvsph::NoHeatFlux;
using hvsph::NoViscosity;
using hvsph::Particles;
using hvsph::Riemann;
using hvsph::Riemann2;
using hvsph::Standard;
using hvsph::StandardNoDissipation;
using hvsph::StandardNoHeatFlux;

namespace {

using V = Line::Vector;

//! ~60 particles on a jittered lattice with random masses, densities, velocities and energies
//! (none held): a state far from any symmetry, so conservation is not an accident of it.
Particles<Line> random_particles(std::uint32_t seed, int n = 60) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double dx = 1.0 / n;
  Particles<Line> p;
  for (int i = 0; i < n; ++i) {
    const double x = (i + 0.5) * dx + 0.2 * dx * (unit(rng) - 0.5);
    const double rho = 1.0 + 0.3 * (unit(rng) - 0.5);
    const double m = rho * dx * (1.0 + 0.1 * (unit(rng) - 0.5));
    const double v = 0.2 * (unit(rng) - 0.5);
    const double e = 1.0 + unit(rng);
    p.add(V(x), V(v), m, rho, e);
  }
  return p;
}

template <class I>
using SolverOf = hvsph::Solver<Line, CubicBSpline, I, IdealGas>;

//! Σ m over particles in creation (id) order, so the sum does not depend on the solver's
//! memory order.
double mass_in_id_order(const Particles<Line>& p) {
  std::vector<double> m(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) m[p.id[i]] = p.m[i];
  double sum = 0.0;
  for (const double mi : m) sum += mi;
  return sum;
}

}  // namespace

TEST_CASE_TEMPLATE("evaluate_rates conserves momentum and total energy to round-off", I, Standard<>,
                   StandardNoDissipation, StandardNoHeatFlux, Riemann, Riemann2) {
  for (const std::uint32_t seed : {3u, 17u, 99u}) {
    CAPTURE(seed);
    SolverOf<I> solver(random_particles(seed), {IdealGas(1.4)}, I{});
    const hvsph::Rates<Line>& r = solver.evaluate_rates();
    const Particles<Line>& p = solver.particles();
    double momentum = 0.0, momentum_scale = 0.0, energy = 0.0, energy_scale = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      momentum += p.m[i] * r.dv[i][0];
      momentum_scale += p.m[i] * std::abs(r.dv[i][0]);
      const double work = p.v[i][0] * r.dv[i][0];
      energy += p.m[i] * (work + r.de[i]);
      energy_scale += p.m[i] * (std::abs(work) + std::abs(r.de[i]));
    }
    // Pairwise cancellation; round-off of ~60 × ~5 pair terms of ~1e-16 each: ≲ 1e-14 relative.
    CHECK(momentum_scale > 0.0);
    CHECK(energy_scale > 0.0);
    CHECK(std::abs(momentum) <= 1e-12 * momentum_scale);
    CHECK(std::abs(energy) <= 1e-12 * energy_scale);
    MESSAGE("seed " << seed << ": |Σ m dv|/Σ m|dv| = " << std::abs(momentum) / momentum_scale
                    << ", |Σ m (v·dv + de)|/scale = " << std::abs(energy) / energy_scale);
  }
}

TEST_CASE_TEMPLATE("50 steps: mass exact, momentum and total energy conserved", I, Standard<>,
                   StandardNoDissipation, StandardNoHeatFlux, Riemann, Riemann2) {
  const Particles<Line> initial = random_particles(5u);
  SolverOf<I> solver(initial, {IdealGas(1.4)}, I{});
  const hvsph::Budget<Line> before = solver.budget();
  const double mass_before = mass_in_id_order(solver.particles());
  double momentum_scale = 0.0;  // Σ m (|v| + c): the size of momentum fluxes in the system
  for (std::size_t i = 0; i < solver.particles().size(); ++i) {
    momentum_scale +=
        solver.particles().m[i] * (std::abs(solver.particles().v[i][0]) + solver.sound_speed(i));
  }
  for (int k = 0; k < 50; ++k) solver.step();
  REQUIRE(solver.steps() == 50);
  const Particles<Line>& p = solver.particles();
  const hvsph::Budget<Line> after = solver.budget();

  // Masses never change: each particle keeps its mass bitwise, and so does the total summed
  // in creation order (the solver reorders memory every 16 steps).
  bool masses_kept = true;
  for (std::size_t i = 0; i < p.size(); ++i)
    masses_kept = masses_kept && p.m[i] == initial.m[p.id[i]];
  CHECK(masses_kept);
  CHECK(mass_in_id_order(p) == mass_before);
  CHECK(std::abs(after.mass - before.mass) <= 1e-15 * before.mass);  // summation order only

  const double dp = std::abs(after.momentum[0] - before.momentum[0]) / momentum_scale;
  const double de = hvsph::relative_change(before.total_energy(), after.total_energy());
  MESSAGE("after 50 steps to t = " << solver.time() << ": momentum change / Σ m(|v|+c) = " << dp
                                   << ", total energy change relative = " << de);
  CHECK(dp < 1e-3);
  CHECK(de < 1e-3);
  // Momentum: each RK stage adds Σ m dv = 0 (pairwise), so only round-off remains; 1e-12 bar.
  CHECK(dp < 1e-12);
}

TEST_CASE("run_until lands exactly on the end time and calls on_step once per step") {
  SolverOf<Standard<>> solver(random_particles(8u), {IdealGas(1.4)});
  std::size_t calls = 0;
  double last_time = 0.0;
  bool increasing = true;
  const double t1 = 0.0123456789;
  solver.run_until(t1, [&](const SolverOf<Standard<>>& s, const hvsph::TimeStepInfo& info) {
    ++calls;
    increasing = increasing && s.time() > last_time && info.dt > 0.0;
    last_time = s.time();
  });
  CHECK(solver.time() == t1);
  CHECK(calls == solver.steps());
  CHECK(calls > 1);
  CHECK(increasing);
  CHECK(solver.last_step().limit == hvsph::TimeStepLimit::end_time);
  // a second interval, from a time that is not a multiple of anything
  const double t2 = 0.1 / 3.0;
  solver.run_until(t2);
  CHECK(solver.time() == t2);
  // zero-length run: nothing happens
  const std::size_t steps = solver.steps();
  solver.run_until(t2);
  CHECK(solver.time() == t2);
  CHECK(solver.steps() == steps);
  // going back in time is refused, naming t_end
  const std::string what = what_of([&] { solver.run_until(0.01); });
  CHECK(contains(what, "t_end"));
  CHECK_THROWS_AS(solver.run_until(std::numeric_limits<double>::quiet_NaN()),
                  std::invalid_argument);
}

TEST_CASE("step(dt_max) never exceeds dt_max; time steps are positive and bounded by CFL") {
  SolverOf<Riemann> solver(random_particles(9u), {IdealGas(1.4)});
  const hvsph::TimeStepInfo free = solver.step();
  CHECK(free.dt > 0.0);
  CHECK(free.dt == std::min(free.courant_dt, free.acceleration_dt));
  const double before = solver.time();
  const hvsph::TimeStepInfo capped = solver.step(0.25 * free.dt);
  CHECK(capped.dt == 0.25 * free.dt);
  CHECK(capped.limit == hvsph::TimeStepLimit::end_time);
  CHECK(solver.time() == before + capped.dt);
}

TEST_CASE("Solver constructor rejects bad input, naming the field") {
  using S = SolverOf<Standard<>>;
  {  // material index out of range
    Particles<Line> p = random_particles(1u, 10);
    p.material[7] = 1;
    const std::string what = what_of([&] {
      S s(p, {IdealGas(1.4)});
      (void)s;
    });
    CAPTURE(what);
    CHECK(contains(what, "particles.material[7]"));
    CHECK(contains(what, "< 1"));
  }
  {  // empty particle set
    const std::string what = what_of([] {
      S s(Particles<Line>{}, {IdealGas(1.4)});
      (void)s;
    });
    CAPTURE(what);
    CHECK(contains(what, "particles"));
    CHECK(contains(what, "empty"));
  }
  {  // no materials
    const std::string what = what_of([] {
      S s(random_particles(1u, 10), {});
      (void)s;
    });
    CAPTURE(what);
    CHECK(contains(what, "materials"));
  }
  {  // bad settings
    hvsph::SolverSettings settings;
    settings.courant = 0.0;
    const std::string what = what_of([&] {
      S s(random_particles(1u, 10), {IdealGas(1.4)}, {}, settings);
      (void)s;
    });
    CAPTURE(what);
    CHECK(contains(what, "courant"));
    settings = {};
    settings.eta = -1.0;
    CHECK(contains(what_of([&] {
                     S s(random_particles(1u, 10), {IdealGas(1.4)}, {}, settings);
                     (void)s;
                   }),
                   "eta"));
    settings = {};
    settings.reorder_every = 0;
    CHECK(contains(what_of([&] {
                     S s(random_particles(1u, 10), {IdealGas(1.4)}, {}, settings);
                     (void)s;
                   }),
                   "reorder_every"));
  }
}

TEST_CASE("Particles::add rejects non-finite or non-positive input, naming it") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  Particles<Line> p;
  p.add(V(0.0), V(0.0), 1.0, 1.0, 1.0);
  struct Case {
    V x, v;
    double m, rho, e;
    std::string names;
  };
  const std::vector<Case> cases{
      {V(nan), V(0.0), 1.0, 1.0, 1.0, "position"}, {V(inf), V(0.0), 1.0, 1.0, 1.0, "position"},
      {V(0.0), V(nan), 1.0, 1.0, 1.0, "velocity"}, {V(0.0), V(0.0), 0.0, 1.0, 1.0, "mass"},
      {V(0.0), V(0.0), -1.0, 1.0, 1.0, "mass"},    {V(0.0), V(0.0), nan, 1.0, 1.0, "mass"},
      {V(0.0), V(0.0), 1.0, 0.0, 1.0, "density"},  {V(0.0), V(0.0), 1.0, -3.0, 1.0, "density"},
      {V(0.0), V(0.0), 1.0, 1.0, nan, "energy"},
  };
  for (const Case& c : cases) {
    const std::string what = what_of([&] { p.add(c.x, c.v, c.m, c.rho, c.e); });
    CAPTURE(what);
    CHECK(contains(what, "Particles::add"));
    CHECK(contains(what, c.names));
    CHECK(contains(what, "particle 1"));  // the index the particle would have had
  }
  // a rejected particle leaves every array as it was
  CHECK(p.size() == 1);
  CHECK(p.v.size() == 1);
  CHECK(p.m.size() == 1);
  CHECK(p.rho.size() == 1);
  CHECK(p.e.size() == 1);
  CHECK(p.h.size() == 1);
  CHECK(p.material.size() == 1);
  CHECK(p.held.size() == 1);
  CHECK(p.id.size() == 1);
  // negative internal energy is allowed (finite), zero velocity too
  CHECK_NOTHROW(p.add(V(1.0), V(0.0), 1.0, 1.0, -0.5));
  CHECK(p.id.back() == 1);
}

TEST_CASE("Particles::permute reorders every field consistently") {
  Particles<Line> p = random_particles(4u, 6);
  const Particles<Line> copy = p;
  const std::vector<std::uint32_t> order{3, 0, 5, 1, 4, 2};
  p.permute(order);
  for (std::size_t k = 0; k < order.size(); ++k) {
    CHECK(p.x[k] == copy.x[order[k]]);
    CHECK(p.v[k] == copy.v[order[k]]);
    CHECK(p.m[k] == copy.m[order[k]]);
    CHECK(p.rho[k] == copy.rho[order[k]]);
    CHECK(p.e[k] == copy.e[order[k]]);
    CHECK(p.id[k] == order[k]);
  }
}

TEST_CASE("permute_field: in place, any permutation (cycles of every length, fixed points)") {
  for (const std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{2}, std::size_t{1000}}) {
    CAPTURE(n);
    std::vector<std::uint32_t> order(n);
    std::iota(order.begin(), order.end(), 0u);
    std::mt19937 random(static_cast<std::uint32_t>(n));
    const std::size_t fixed = n == 1000 ? 10 : 0;  // fixed points first, then a shuffle
    std::shuffle(order.begin() + static_cast<std::ptrdiff_t>(fixed), order.end(), random);
    std::vector<double> field(n);
    for (std::size_t k = 0; k < n; ++k) field[k] = 0.5 * static_cast<double>(k) + 3.0;
    const std::vector<double> old = field;
    hvsph::permute_field(field, order);
    bool same = true;
    for (std::size_t k = 0; k < n; ++k) same = same && field[k] == old[order[k]];
    CHECK(same);
  }
}

}  // namespace HVSPH_UNITY_ID

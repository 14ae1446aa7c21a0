// Tests of the time integrators (integrator/: SspRk2, Leapfrog, SspRk3, chosen by
// SolverSettings::integrator or given as a type): SSP-RK2 and the leapfrog are second order in
// time on a smooth acoustic pulse (the error against a run of 1/16 the step falls by about 4
// when the step halves), SSP-RK3 third order (by about 8); the leapfrog evaluates the rates once
// a step (counted as neighbour builds), and afresh after a change through modify_particles()
// (which resets it); its saved evaluation moves with the particles when they are re-sorted; an
// integrator given as a type gives the bits of the same one chosen by name; a bad integrator is
// refused, naming it.
#include <doctest/doctest.h>

#include "support.hpp"

#include <hvsph/dimension/cartesian.hpp>
#include <hvsph/eos/ideal_gas.hpp>
#include <hvsph/interaction/riemann_contact.hpp>
#include <hvsph/interaction/standard.hpp>
#include <hvsph/kernel/cubic_bspline.hpp>
#include <hvsph/neighbour/cell_list.hpp>
#include <hvsph/solver.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "unity_namespace.hpp"

namespace HVSPH_UNITY_ID {

namespace {

using hvsph::Integrator;
using hvsph::Line;
using V = Line::Vector;

//! A CellList that counts its builds: one per rate evaluation.
struct CountingSearch : hvsph::CellList<Line> {
  std::size_t builds = 0;
  void build(const std::vector<V>& x, const std::vector<double>& h, double support) {
    ++builds;
    hvsph::CellList<Line>::build(x, h, support);
  }
  void build_pairs_once(const std::vector<V>& x, const std::vector<double>& h, double support) {
    ++builds;
    hvsph::CellList<Line>::build_pairs_once(x, h, support);
  }
};

//! Gas at rest (ρ = 1, p = 1, γ = 1.4) on [-1, 1] with a velocity pulse
//! v = 0.01 exp(-(x / 0.1)²) at the centre; the ends are far from it for t ≤ 0.2.
hvsph::Particles<Line> pulse(int n = 400) {
  hvsph::Particles<Line> p;
  const double dx = 2.0 / n;
  for (int i = 0; i < n; ++i) {
    const double x = -1.0 + (i + 0.5) * dx;
    p.add(V(x), V(0.01 * std::exp(-(x / 0.1) * (x / 0.1))), dx, 1.0, 1.0 / (0.4 * 1.0));
  }
  return p;
}

//! A solver of the pulse, with the default search unless a search S is given.
template <class I, class... S>
using SolverOf = hvsph::Solver<Line, hvsph::CubicBSpline, I, hvsph::IdealGas, S...>;

//! Velocities by particle id at t_end, run with Courant number `courant`.
template <class I>
std::vector<double> velocities_at(double t_end, double courant, Integrator integrator) {
  hvsph::SolverSettings settings;
  settings.courant = courant;
  settings.integrator = integrator;
  SolverOf<I> solver(pulse(), {hvsph::IdealGas(1.4)}, I{}, settings);
  solver.run_until(t_end);
  const auto& p = solver.particles();
  std::vector<double> v(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) v[p.id[i]] = p.v[i][0];
  return v;
}

double largest_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a[i] - b[i]));
  return worst;
}

//! Errors of runs at Courant numbers 0.4, 0.2, 0.1 against one at 0.025.
template <class I>
std::array<double, 3> step_errors(Integrator integrator) {
  const double t_end = 0.2, courant = 0.4;
  const std::vector<double> reference = velocities_at<I>(t_end, courant / 16, integrator);
  // the pulse moved: the errors are of its motion, not of a state at rest
  CHECK(largest_difference(reference, velocities_at<I>(0.0, courant, integrator)) > 1e-3);
  return {largest_difference(velocities_at<I>(t_end, courant, integrator), reference),
          largest_difference(velocities_at<I>(t_end, courant / 2, integrator), reference),
          largest_difference(velocities_at<I>(t_end, courant / 4, integrator), reference)};
}

template <class I>
void check_second_order(Integrator integrator) {
  CAPTURE(std::string(hvsph::to_string(integrator)));
  const double t_end = 0.2, courant = 0.4;
  const std::vector<double> reference = velocities_at<I>(t_end, courant / 16, integrator);
  const double e1 = largest_difference(velocities_at<I>(t_end, courant, integrator), reference);
  const double e2 = largest_difference(velocities_at<I>(t_end, courant / 2, integrator), reference);
  const double e4 = largest_difference(velocities_at<I>(t_end, courant / 4, integrator), reference);
  CAPTURE(e1);
  CAPTURE(e2);
  CAPTURE(e4);
  // the pulse moved: the errors are of its motion, not of a state at rest
  CHECK(largest_difference(reference, velocities_at<I>(0.0, courant, integrator)) > 1e-3);
  // second order: ratios of 4 less the reference's own error (of 1/16 the step)
  CHECK(e1 / e2 > 3.0);
  CHECK(e2 / e4 > 3.0);
  CHECK(e1 / e2 < 5.0);
}

}  // namespace

TEST_CASE("both integrators are second order in time on a smooth acoustic pulse") {
  check_second_order<hvsph::Riemann>(Integrator::ssp_rk2);
  check_second_order<hvsph::Riemann>(Integrator::leapfrog);
  check_second_order<hvsph::StandardNoDissipation>(Integrator::ssp_rk2);
  check_second_order<hvsph::StandardNoDissipation>(Integrator::leapfrog);
}

TEST_CASE("the leapfrog evaluates the rates once a step, SSP-RK2 twice") {
  for (const Integrator integrator : {Integrator::ssp_rk2, Integrator::leapfrog}) {
    CAPTURE(std::string(hvsph::to_string(integrator)));
    hvsph::SolverSettings settings;
    settings.integrator = integrator;
    SolverOf<hvsph::Riemann, CountingSearch> solver(pulse(100), {hvsph::IdealGas(1.4)}, {},
                                                    settings);
    const std::size_t at_start = solver.search().builds;  // the constructor's
    for (int k = 0; k < 40; ++k) solver.step();           // across two re-sortings (16, 32)
    const std::size_t per_40 = solver.search().builds - at_start;
    if (integrator == Integrator::ssp_rk2) {
      CHECK(per_40 == 80);
    } else {
      CHECK(per_40 == 41);  // the first step evaluates its start as well
    }
    // reading the particles changes nothing
    double sum = 0.0;
    for (const V& v : solver.particles().v) sum += v[0];
    CHECK(sum > 0.0);
    const std::size_t read = solver.search().builds;
    solver.step();
    CHECK(solver.search().builds - read == (integrator == Integrator::ssp_rk2 ? 2u : 1u));
    // a change through modify_particles() (here of one bit of one velocity) resets the
    // integrator: the saved evaluation is discarded
    solver.modify_particles().v[50][0] = std::nextafter(solver.particles().v[50][0], 1.0);
    const std::size_t before = solver.search().builds;
    solver.step();
    CHECK(solver.search().builds - before == 2);
    solver.step();
    CHECK(solver.search().builds - before == (integrator == Integrator::ssp_rk2 ? 4u : 3u));
  }
}

TEST_CASE("the leapfrog's saved evaluation moves with the particles when they are re-sorted") {
  // Re-sorting every step and never: the pair sums run in other orders, so the two runs differ
  // in round-off only. Had the saved rates stayed behind, each step would push the particles
  // with their neighbours' rates.
  const auto run = [](int reorder_every) {
    hvsph::SolverSettings settings;
    settings.integrator = Integrator::leapfrog;
    settings.reorder_every = reorder_every;
    hvsph::Particles<Line> p = pulse(200);
    // a shuffled start, so that re-sorting moves every particle
    std::reverse(p.x.begin(), p.x.end());
    std::reverse(p.v.begin(), p.v.end());
    SolverOf<hvsph::Riemann> solver(p, {hvsph::IdealGas(1.4)}, {}, settings);
    for (int k = 0; k < 30; ++k) solver.step();
    std::vector<double> v(200);
    for (std::size_t i = 0; i < 200; ++i) v[solver.particles().id[i]] = solver.particles().v[i][0];
    return v;
  };
  const std::vector<double> every_step = run(1), never = run(1000);
  CHECK(largest_difference(every_step, never) < 1e-12);
  CHECK(*std::max_element(never.begin(), never.end()) > 1e-3);  // the pulse is there
}

TEST_CASE("SSP-RK3 is third order in time on the smooth acoustic pulse") {
  const std::array<double, 3> e = step_errors<hvsph::Riemann>(Integrator::ssp_rk3);
  const double e1 = e[0], e2 = e[1], e4 = e[2];  // (not a structured binding: CAPTURE's lambda)
  CAPTURE(e1);
  CAPTURE(e2);
  CAPTURE(e4);
  // third order: ratios of 8 less the reference's own error (of 1/16 the step)
  CHECK(e1 / e2 > 6.0);
  CHECK(e2 / e4 > 6.0);
  CHECK(e1 / e2 < 10.0);
}

TEST_CASE("SSP-RK3 evaluates the rates three times a step") {
  hvsph::SolverSettings settings;
  settings.integrator = Integrator::ssp_rk3;
  SolverOf<hvsph::Riemann, CountingSearch> solver(pulse(100), {hvsph::IdealGas(1.4)}, {}, settings);
  const std::size_t at_start = solver.search().builds;
  for (int k = 0; k < 5; ++k) solver.step();
  CHECK(solver.search().builds - at_start == 15);
}

TEST_CASE("an integrator given as a type gives the bits of the same one chosen by name") {
  hvsph::SolverSettings settings;
  settings.integrator = Integrator::leapfrog;
  SolverOf<hvsph::Riemann> named(pulse(100), {hvsph::IdealGas(1.4)}, {}, settings);
  settings.integrator = Integrator::ssp_rk2;  // ignored by a solver given its integrator
  hvsph::Solver<Line, hvsph::CubicBSpline, hvsph::Riemann, hvsph::IdealGas, hvsph::Leapfrog> typed(
      pulse(100), {hvsph::IdealGas(1.4)}, {}, settings);
  for (int k = 0; k < 20; ++k) {
    named.step();
    typed.step();
  }
  CHECK(typed.integrator().name() == std::string("leapfrog"));
  bool same = true;
  for (std::size_t i = 0; i < 100; ++i) {
    same = same && named.particles().v[i][0] == typed.particles().v[i][0] &&
           named.particles().x[i][0] == typed.particles().x[i][0];
  }
  CHECK(same);
}

#ifndef NDEBUG
TEST_CASE("debug builds: a change that went past the leapfrog without reset() is refused") {
  hvsph::SolverSettings settings;
  settings.integrator = Integrator::leapfrog;
  SolverOf<hvsph::Riemann> solver(pulse(100), {hvsph::IdealGas(1.4)}, {}, settings);
  hvsph::Particles<Line>& p = solver.modify_particles();  // held on to past the next step
  solver.step();
  p.e[10] *= 1.01;
  std::string what = "<no exception>";
  try {
    solver.step();
  } catch (const std::logic_error& e) {
    what = e.what();
  }
  CHECK(contains(what, "reset()"));
  CHECK(contains(what, "modify_particles"));
}
#endif

TEST_CASE("an unknown integrator is refused, naming it") {
  CHECK(hvsph::integrator_named("leapfrog") == Integrator::leapfrog);
  CHECK(hvsph::integrator_named("ssp_rk2") == Integrator::ssp_rk2);
  CHECK(hvsph::integrator_named("ssp_rk3") == Integrator::ssp_rk3);
  const std::string what = what_of([] { hvsph::integrator_named("rk4", "--integrator"); });
  CHECK(contains(what, "--integrator"));
  CHECK(contains(what, "rk4"));
  hvsph::SolverSettings settings;
  settings.integrator = static_cast<Integrator>(7);
  const std::string what_settings = what_of([&] { settings.validate(); });
  CHECK(contains(what_settings, "integrator"));
  CHECK(contains(what_settings, "7"));
}

}  // namespace HVSPH_UNITY_ID

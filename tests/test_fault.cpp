// Tests of the solver's per-step checks (SimulationFault, hvsph/fault.hpp): a shock tube run at
// a Courant number of 50 blows up and stops with a SimulationFault that names the step, time,
// particle, field, value and time-step limit, carries the last good state (finite, ρ > 0, the
// state at the start of the failing step) while particles() keeps the faulty one; a NaN energy
// stops the time-step choice at that particle; a collapsing time step stops the run below
// min_dt_fraction of the first; the fault is a std::runtime_error; and min_dt_fraction is
// validated.
#include <doctest/doctest.h>

#include "support.hpp"

#include <hvsph/dimension/cartesian.hpp>
#include <hvsph/eos/ideal_gas.hpp>
#include <hvsph/fault.hpp>
#include <hvsph/interaction/riemann_contact.hpp>
#include <hvsph/kernel/cubic_bspline.hpp>
#include <hvsph/solver.hpp>

#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "unity_namespace.hpp"

namespace HVSPH_UNITY_ID {

namespace {

using V = hvsph::Line::Vector;
using Tube = hvsph::Solver<hvsph::Line, hvsph::CubicBSpline, hvsph::Riemann, hvsph::IdealGas>;

//! A strong tube (pressure ratio 1e4, density ratio 8) with held ends.
hvsph::Particles<hvsph::Line> strong_tube(int n_left = 200) {
  const double dx = 0.5 / n_left;
  hvsph::Particles<hvsph::Line> p;
  for (int i = -8; i < n_left; ++i)
    p.add(V((i + 0.5) * dx - 0.5), V(0.0), dx, 1.0, 2500.0, 0, i < 0);
  for (int i = 0; i < n_left / 8 + 8; ++i) {
    p.add(V((i + 0.5) * 8.0 * dx), V(0.0), dx, 0.125, 2.0, 0, i >= n_left / 8);
  }
  return p;
}

bool state_ok(const hvsph::Particles<hvsph::Line>& p) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!(p.x[i].allFinite() && p.v[i].allFinite() && std::isfinite(p.e[i]) &&
          std::isfinite(p.rho[i]) && p.rho[i] > 0.0)) {
      return false;
    }
  }
  return true;
}

//! Runs `solver` for at most `steps` steps; the fault it stopped with, if any.
std::optional<hvsph::SimulationFault> run_to_fault(Tube& solver, int steps) {
  try {
    for (int k = 0; k < steps; ++k) solver.step();
  } catch (const hvsph::SimulationFault& fault) {
    return fault;
  }
  return std::nullopt;
}

}  // namespace

TEST_CASE("a run at CFL 50 stops with a SimulationFault naming step, particle and field") {
  hvsph::SolverSettings settings;
  settings.courant = 50.0;
  Tube solver(strong_tube(), {hvsph::IdealGas(1.4)}, {}, settings);
  const std::optional<hvsph::SimulationFault> fault = run_to_fault(solver, 200);
  REQUIRE(fault.has_value());
  const std::string what = fault->what();
  const hvsph::FaultDetails& d = fault->details();
  CAPTURE(what);
  MESSAGE(what);
  CHECK(contains(what, "step " + std::to_string(d.step)));
  CHECK(contains(what, "particle id " + std::to_string(d.particle)));
  CHECK(contains(what, d.field));
  CHECK(contains(what, "limit"));
  CHECK(d.step >= 1);
  CHECK(d.position.size() == 1);
  CHECK(!d.reason.empty());
  const hvsph::LastGoodState<hvsph::Line>* good = fault->last_good<hvsph::Line>();
  REQUIRE(good != nullptr);
  CHECK(fault->last_good<hvsph::Plane>() == nullptr);  // another geometry: not that
  CHECK(state_ok(good->particles));
  CHECK(good->pressure.size() == good->particles.size());
  CHECK(good->steps + 1 == d.step);
  // the solver's own copy is the same state
  const hvsph::Particles<hvsph::Line> mine = solver.last_good_particles();
  REQUIRE(mine.size() == good->particles.size());
  bool same = true;
  for (std::size_t i = 0; i < mine.size(); ++i) {
    same = same && mine.x[i] == good->particles.x[i] && mine.rho[i] == good->particles.rho[i] &&
           mine.e[i] == good->particles.e[i] && mine.id[i] == good->particles.id[i];
  }
  CHECK(same);
  if (d.field == "x" || d.field == "v" || d.field == "rho" || d.field == "e") {
    CHECK(!state_ok(solver.particles()));  // particles() is the faulty state
    CHECK(solver.steps() == d.step);
    CHECK(good->time < solver.time());
  } else {
    CHECK(state_ok(solver.particles()));  // a time-step fault changes nothing
    CHECK(solver.steps() + 1 == d.step);
  }
}

TEST_CASE("a NaN energy stops the time-step choice at that particle") {
  Tube solver(strong_tube(40), {hvsph::IdealGas(1.4)});
  solver.step();
  const std::size_t k = 17;
  solver.modify_particles().e[k] = std::numeric_limits<double>::quiet_NaN();
  const std::uint32_t id = solver.particles().id[k];
  const std::optional<hvsph::SimulationFault> fault = run_to_fault(solver, 1);
  REQUIRE(fault.has_value());
  const std::string what = fault->what();
  CAPTURE(what);
  CHECK(fault->details().particle == id);
  CHECK(fault->details().step == 2);
  CHECK(contains(what, "particle id " + std::to_string(id)));
  CHECK(contains(what, "step 2"));
  CHECK(solver.steps() == 1);
  // a std::runtime_error, as before
  CHECK_THROWS_AS(solver.step(), std::runtime_error);
}

TEST_CASE("a collapsing time step stops the run below min_dt_fraction of the first step") {
  hvsph::SolverSettings settings;
  settings.min_dt_fraction = 1e-3;
  Tube solver(strong_tube(40), {hvsph::IdealGas(1.4)}, {}, settings);
  const double first = solver.step().dt;
  solver.step();  // an ordinary step passes
  const std::size_t k = 20;
  solver.modify_particles().e[k] *= 1e10;  // c grows 1e5-fold: dt falls 1e5-fold
  const std::optional<hvsph::SimulationFault> fault = run_to_fault(solver, 1);
  REQUIRE(fault.has_value());
  const std::string what = fault->what();
  CAPTURE(what);
  CHECK(contains(what, "min_dt_fraction"));
  CHECK(fault->details().field == "dt");
  CHECK(fault->details().value < 1e-3 * first);
  // the limiting particle: k or a neighbour (their pairs' signal velocity carries k's c)
  const double x_fault = fault->details().position.at(0), x_k = solver.particles().x[k][0];
  CHECK(std::abs(x_fault - x_k) <= 2.0 * solver.particles().h[k]);
  CHECK(solver.steps() == 2);
}

TEST_CASE("SolverSettings::min_dt_fraction must be in (0, 1)") {
  for (const double bad : {0.0, -1e-6, 1.0, 2.0, std::numeric_limits<double>::quiet_NaN()}) {
    CAPTURE(bad);
    hvsph::SolverSettings settings;
    settings.min_dt_fraction = bad;
    const std::string what = what_of([&] { settings.validate(); });
    CHECK(contains(what, "min_dt_fraction"));
  }
  hvsph::SolverSettings fine;
  fine.min_dt_fraction = 0.5;
  CHECK_NOTHROW(fine.validate());
}

}  // namespace HVSPH_UNITY_ID

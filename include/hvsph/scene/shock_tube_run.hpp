#pragma once
#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <string>
#include <vector>

#include "hvsph/analysis/conservation.hpp"
#include "hvsph/analysis/l1_error.hpp"
#include "hvsph/detail/named.hpp"
#include "hvsph/interaction/named.hpp"
#include "hvsph/kernel/cubic_bspline.hpp"
#include "hvsph/scene/shock_tube.hpp"
#include "hvsph/solver.hpp"

namespace hvsph {

//! Outcome of a shock-tube run: the particles inside [A, B] ordered by x, beside the exact
//! solution there, the L1 errors, and the cost.
struct ShockTubeResult {
  std::vector<double> x, rho, u, p, e;
  std::vector<double> rho_exact, u_exact, p_exact;
  double l1_rho = 0.0, l1_u = 0.0, l1_p = 0.0;
  //! L1(ρ) split by where the error lies: [A, m1) holds the left wave, [m1, m2) the contact,
  //! [m2, B] the right wave, with m1, m2 the midpoints between the exact contact and the inner
  //! edges of the left and right waves (so l1_rho = sum of the three).
  double l1_rho_left_wave = 0.0, l1_rho_contact = 0.0, l1_rho_right_wave = 0.0;
  double wall_seconds = 0.0;
  std::size_t steps = 0;
  std::size_t particles_total = 0;
  //! |E(t_end) - E(0)| / E(0) of the whole tube. (Its momentum is not a budget: the held end
  //! layers push with p_left - p_right, as the rest of an infinite tube would.)
  double energy_drift = 0.0;
};

//! The comparison of a shock-tube run at its end with the exact solution: the particles inside
//! [A, B] ordered by x, the L1 errors (as defined in hvsph::l1_error), the energy drift against
//! `before` (the budget at t = 0) and the cost. `solver` is a Solver<Line, ...> of `tube` at
//! tube.t_end.
template <class SolverT>
ShockTubeResult shock_tube_result(const ShockTube& tube, const SolverT& solver,
                                  const Budget<Line>& before, double wall_seconds) {
  ShockTubeResult r;
  r.wall_seconds = wall_seconds;
  r.steps = solver.steps();
  const Particles<Line>& p = solver.particles();
  r.particles_total = p.size();
  const Budget<Line> after = solver.budget();
  r.energy_drift = relative_change(before.total_energy(), after.total_energy());

  std::vector<std::size_t> inside;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.x[i][0] >= tube.domain_lo && p.x[i][0] <= tube.domain_hi) inside.push_back(i);
  }
  std::sort(inside.begin(), inside.end(), [&](auto a, auto b) { return p.x[a][0] < p.x[b][0]; });
  const ExactRiemann exact = tube.exact();
  for (const std::size_t i : inside) {
    const double xi = (p.x[i][0] - tube.x0) / tube.t_end;
    const GasState s = exact.sample(xi);
    r.x.push_back(p.x[i][0]);
    r.rho.push_back(p.rho[i]);
    r.u.push_back(p.v[i][0]);
    r.p.push_back(solver.pressure(i));
    r.e.push_back(p.e[i]);
    r.rho_exact.push_back(s.rho);
    r.u_exact.push_back(s.u);
    r.p_exact.push_back(s.p);
  }
  // L1 over [A, B] from every particle (those just outside still bound the edge cells).
  std::vector<double> x_all(p.size()), rho_all(p.size()), u_all(p.size()), p_all(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    x_all[i] = p.x[i][0];
    rho_all[i] = p.rho[i];
    u_all[i] = p.v[i][0];
    p_all[i] = solver.pressure(i);
  }
  const auto at = [&](double x) { return exact.sample((x - tube.x0) / tube.t_end); };
  const auto rho_exact = [&](double x) { return at(x).rho; };
  r.l1_rho = l1_error(x_all, rho_all, tube.domain_lo, tube.domain_hi, rho_exact);
  const ExactRiemann::Waves w = exact.waves();
  const double contact = tube.x0 + w.contact * tube.t_end;
  const double m1 = std::clamp(contact + 0.5 * (w.left_tail - w.contact) * tube.t_end,
                               tube.domain_lo, tube.domain_hi);
  const double m2 = std::clamp(contact + 0.5 * (w.right_tail - w.contact) * tube.t_end,
                               tube.domain_lo, tube.domain_hi);
  const auto part = [&](double a, double b) {  // share of ∫_a^b |ρ - ρ_exact| dx in l1_rho
    return l1_integral(x_all, rho_all, a, b, rho_exact) / (tube.domain_hi - tube.domain_lo);
  };
  r.l1_rho_left_wave = part(tube.domain_lo, m1);
  r.l1_rho_contact = part(m1, m2);
  r.l1_rho_right_wave = part(m2, tube.domain_hi);
  r.l1_u =
      l1_error(x_all, u_all, tube.domain_lo, tube.domain_hi, [&](double x) { return at(x).u; });
  r.l1_p =
      l1_error(x_all, p_all, tube.domain_lo, tube.domain_hi, [&](double x) { return at(x).p; });
  return r;
}

//! Runs `tube` to its end time with the given interaction and returns the comparison with the
//! exact solution (L1 as defined in hvsph::l1_error). Throws as ShockTube::validate and
//! SolverSettings::validate before anything is built.
template <class Interaction, Kernel<Line> K = CubicBSpline>
ShockTubeResult simulate_shock_tube(const ShockTube& tube, Interaction interaction = {},
                                    SolverSettings settings = {}) {
  tube.validate();
  settings.validate();
  const auto start = std::chrono::steady_clock::now();
  Solver<Line, K, Interaction, IdealGas> solver(tube.build(settings.eta), tube.materials(),
                                                interaction, settings);
  const Budget<Line> before = solver.budget();
  solver.run_until(tube.t_end);
  return shock_tube_result(
      tube, solver, before,
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}

//! The interactions the shock-tube examples and studies compile, by their names of
//! hvsph/interaction/named.hpp.
using ShockTubeInteractions =
    InteractionList<Standard<>, Riemann, RiemannKinematic, Riemann2, Riemann2Kinematic, RiemannSum,
                    Riemann2Sum, Riemann2SwitchedSum, RiemannConductingSum, Riemann2ConductingSum,
                    RiemannHllcSum, RiemannExactSum>;

// The project's own programs and tests link these runs compiled once (the CMake target
// hvsph_scheme_runs, examples/scheme-runs/, defines HVSPH_COMPILED_SCHEME_RUNS): twelve solvers
// that five of its translation units would otherwise each compile. Elsewhere a translation unit
// instantiates what it uses, as with any template.
#ifdef HVSPH_COMPILED_SCHEME_RUNS
extern template ShockTubeResult simulate_shock_tube(const ShockTube&, Standard<>, SolverSettings);
extern template ShockTubeResult simulate_shock_tube(const ShockTube&, Riemann, SolverSettings);
extern template ShockTubeResult simulate_shock_tube(const ShockTube&, RiemannKinematic,
                                                    SolverSettings);
extern template ShockTubeResult simulate_shock_tube(const ShockTube&, Riemann2, SolverSettings);
extern template ShockTubeResult simulate_shock_tube(const ShockTube&, Riemann2Kinematic,
                                                    SolverSettings);
extern template ShockTubeResult simulate_shock_tube(const ShockTube&, RiemannSum, SolverSettings);
extern template ShockTubeResult simulate_shock_tube(const ShockTube&, Riemann2Sum, SolverSettings);
extern template ShockTubeResult simulate_shock_tube(const ShockTube&, Riemann2SwitchedSum,
                                                    SolverSettings);
extern template ShockTubeResult simulate_shock_tube(const ShockTube&, RiemannConductingSum,
                                                    SolverSettings);
extern template ShockTubeResult simulate_shock_tube(const ShockTube&, Riemann2ConductingSum,
                                                    SolverSettings);
extern template ShockTubeResult simulate_shock_tube(const ShockTube&, RiemannHllcSum,
                                                    SolverSettings);
extern template ShockTubeResult simulate_shock_tube(const ShockTube&, RiemannExactSum,
                                                    SolverSettings);
#endif

//! A compiled interaction of the shock-tube runs under its run-time name (named.hpp): a name
//! picks a type once; no switch in the hot loops.
struct ShockTubeScheme {
  const char* name;
  const char* description;
  ShockTubeResult (*run)(const ShockTube&, const SolverSettings&);
};

namespace detail {
struct RunShockTube {
  template <class Interaction>
  static ShockTubeResult of(const ShockTube& tube, const SolverSettings& settings) {
    return simulate_shock_tube<Interaction>(tube, Interaction{}, settings);
  }
};
}  // namespace detail

//! Every interaction the shock-tube examples and studies can run (ShockTubeInteractions), or
//! those of another InteractionList. A template, so that only a translation unit that calls it
//! compiles the runs (about 1.6 s of every unit that includes hvsph.hpp otherwise).
template <class Interactions = ShockTubeInteractions>
const std::vector<ShockTubeScheme>& shock_tube_schemes() {
  static const std::vector<ShockTubeScheme> schemes =
      scheme_table<ShockTubeScheme, detail::RunShockTube>(Interactions{});
  return schemes;
}

//! The scheme called `name`; throws std::invalid_argument listing the known names.
template <class Interactions = ShockTubeInteractions>
const ShockTubeScheme& shock_tube_scheme(const std::string& name) {
  return detail::find_named(shock_tube_schemes<Interactions>(), name, "interaction");
}

}  // namespace hvsph

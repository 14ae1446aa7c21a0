#pragma once
#include <chrono>
#include <vector>

#include "hvsph/analysis/conservation.hpp"
#include "hvsph/analysis/l1_error.hpp"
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
  double wall_seconds = 0.0;
  std::size_t steps = 0;
  std::size_t particles_total = 0;
  double energy_drift = 0.0;    //!< |E(t_end) - E(0)| / E(0), total energy of the whole tube
  double momentum_drift = 0.0;  //!< |P(t_end) - P(0)| / Σ m|v| + Σ m c at t = 0
};

//! Runs `tube` to its end time with the given interaction and returns the comparison with the
//! exact solution (L1 as defined in hvsph::l1_error).
template <class Interaction, Kernel<Line> K = CubicBSpline>
ShockTubeResult simulate_shock_tube(const ShockTube& tube, Interaction interaction = {},
                                    SolverSettings settings = {}) {
  const auto start = std::chrono::steady_clock::now();
  Solver<Line, K, Interaction, IdealGas> solver(tube.build(settings.eta), tube.materials(),
                                                interaction, settings);
  const Budget<Line> before = solver.budget();
  double momentum_scale = 0.0;
  for (std::size_t i = 0; i < solver.particles().size(); ++i) {
    momentum_scale += solver.particles().m[i] *
                      (std::abs(solver.particles().v[i][0]) + solver.sound_speed(i));
  }
  solver.run_until(tube.t_end);
  ShockTubeResult r;
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.steps = solver.steps();
  const Particles<Line>& p = solver.particles();
  r.particles_total = p.size();
  const Budget<Line> after = solver.budget();
  r.energy_drift = relative_change(before.total_energy(), after.total_energy());
  r.momentum_drift = std::abs(after.momentum[0] - before.momentum[0]) / momentum_scale;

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
  r.l1_rho = l1_error(x_all, rho_all, tube.domain_lo, tube.domain_hi,
                      [&](double x) { return at(x).rho; });
  r.l1_u = l1_error(x_all, u_all, tube.domain_lo, tube.domain_hi,
                    [&](double x) { return at(x).u; });
  r.l1_p = l1_error(x_all, p_all, tube.domain_lo, tube.domain_hi,
                    [&](double x) { return at(x).p; });
  return r;
}

}  // namespace hvsph

#pragma once
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "hvsph/analysis/exact_riemann.hpp"
#include "hvsph/detail/checks.hpp"
#include "hvsph/detail/named.hpp"
#include "hvsph/dimension/cartesian.hpp"
#include "hvsph/eos/ideal_gas.hpp"
#include "hvsph/particles.hpp"
#include "hvsph/solver.hpp"

namespace hvsph {

//! A 1D Riemann problem of two ideal gases on a tube.
struct ShockTube {
  GasState left{1.0, 0.0, 1.0};
  GasState right{0.125, 0.0, 0.1};
  double gamma_left = 1.4;
  double gamma_right = 1.4;
  double x0 = 0.5;         //!< initial discontinuity
  double domain_lo = 0.0;  //!< the region that is analysed (A)
  double domain_hi = 1.0;  //!< (B)
  double t_end = 0.2;
  int particles = 1000;  //!< equal-mass particles inside [A, B] at t = 0
  //! Width of the logistic ramp of p and u about x0, in units of the coarser particle spacing;
  //! ρ stays sharp. 0.75 tames the start-up error of the sharp pressure jump
  //! (docs/accuracy-cost.md).
  double pressure_ramp = 0.75;

  //! Throws naming the first bad parameter.
  void validate() const {
    const char* where = "ShockTube";
    detail::require_positive(where, "left.rho", left.rho);
    detail::require_positive(where, "left.p", left.p);
    detail::require_positive(where, "right.rho", right.rho);
    detail::require_positive(where, "right.p", right.p);
    detail::require(std::isfinite(left.u), where, "left.u", "finite", left.u);
    detail::require(std::isfinite(right.u), where, "right.u", "finite", right.u);
    detail::require(std::isfinite(gamma_left) && gamma_left > 1.0, where, "gamma_left", "> 1",
                    gamma_left);
    detail::require(std::isfinite(gamma_right) && gamma_right > 1.0, where, "gamma_right", "> 1",
                    gamma_right);
    detail::require(std::isfinite(domain_lo) && std::isfinite(domain_hi) && domain_lo < domain_hi,
                    where, "domain", "an interval A < B",
                    std::to_string(domain_lo) + "," + std::to_string(domain_hi));
    detail::require(x0 > domain_lo && x0 < domain_hi, where, "x0", "inside the domain", x0);
    detail::require_positive(where, "t_end", t_end);
    detail::require(particles >= 20, where, "particles", ">= 20", particles);
    detail::require(std::isfinite(pressure_ramp) && pressure_ramp >= 0.0, where, "pressure_ramp",
                    ">= 0", pressure_ramp);
  }

  ExactRiemann exact() const { return ExactRiemann(left, right, gamma_left, gamma_right); }

  //! The two gases as materials 0 (left) and 1 (right).
  std::vector<IdealGas> materials() const { return {IdealGas(gamma_left), IdealGas(gamma_right)}; }

  //! Mass of every particle: the domain's mass over the particle count.
  double particle_mass() const {
    return (left.rho * (x0 - domain_lo) + right.rho * (domain_hi - x0)) / particles;
  }

  //! Length of tube added beyond each end of the domain so that nothing from the free ends
  //! reaches [A, B] by t_end: the fastest signal on that side, |u| + c of the initial and the
  //! star state, over t_end, plus `margin_left` / `margin_right` (a few smoothing lengths).
  std::pair<double, double> extensions(double margin_left, double margin_right) const {
    const ExactRiemann solution = exact();
    const auto reach = [&](const GasState& s, double gamma, double rho_star) {
      const double c = std::sqrt(gamma * s.p / s.rho);
      const double c_star = rho_star > 0.0 ? std::sqrt(gamma * solution.p_star() / rho_star) : 0.0;
      return std::max(std::abs(s.u) + c, std::abs(solution.u_star()) + c_star) * t_end;
    };
    return {reach(left, gamma_left, solution.rho_star_left()) + margin_left,
            reach(right, gamma_right, solution.rho_star_right()) + margin_right};
  }

  //! Solver settings the tube cases were tuned with: h = 1.45 (m/ρ) (docs/accuracy-cost.md).
  static SolverSettings recommended_settings() {
    SolverSettings s;
    s.eta = 1.45;
    return s;
  }

  //! Equal-mass particles on lattices of spacing m/ρ each side of x0, first layer half a spacing
  //! from x0, filling [A - ext_left, B + ext_right]. The density jump is sharp; p and u follow a
  //! logistic ramp of width pressure_ramp·max(dx_l, dx_r), the usual SPH precaution against the
  //! start-up error of a sharp jump, applied here to p and u only. Beyond the filled length,
  //! `held_layers` particles each side held at the initial state stand for the rest of an infinite
  //! tube (so the ends release no wave).
  //! Throws as validate(), and unless smoothing_eta > 0 and held_layers >= 1.
  Particles<Line> build(double smoothing_eta = 1.5, int held_layers = 8) const {
    validate();
    detail::require_positive("ShockTube::build", "smoothing_eta", smoothing_eta);
    detail::require(held_layers >= 1, "ShockTube::build", "held_layers", ">= 1", held_layers);
    const double m = particle_mass();
    const double dx_l = m / left.rho, dx_r = m / right.rho;
    const double ramp = pressure_ramp * std::max(dx_l, dx_r);
    const auto [ext_l, ext_r] = extensions(6.0 * smoothing_eta * dx_l, 6.0 * smoothing_eta * dx_r);
    Particles<Line> p;
    const auto add_side = [&](const GasState& s, double gamma, double dx, double end, double sign,
                              std::uint16_t material) {
      int held = 0;
      for (int k = 0; held < held_layers; ++k) {
        const double x = x0 + sign * (k + 0.5) * dx;
        const bool beyond = sign * (x - end) > 0.0;
        held += beyond;
        const double w_left = ramp > 0.0 ? 1.0 / (1.0 + std::exp((x - x0) / ramp)) : (sign < 0);
        const double pressure = w_left * left.p + (1.0 - w_left) * right.p;
        const double u = w_left * left.u + (1.0 - w_left) * right.u;
        p.add(Line::Vector(x), Line::Vector(u), m, s.rho, pressure / ((gamma - 1.0) * s.rho),
              material, beyond);
      }
    };
    add_side(left, gamma_left, dx_l, domain_lo - ext_l, -1.0, 0);
    add_side(right, gamma_right, dx_r, domain_hi + ext_r, +1.0, 1);
    return p;
  }
};

//! A named shock-tube case.
struct ShockTubeCase {
  const char* name;
  const char* description;
  ShockTube tube;
};

//! The shock tubes of the examples and studies. Units: the seed cases in mm, µs, g/cm³, GPa, km/s,
//! MJ/kg (docs/physics.md §1 and §4); Toro's cases (Toro 2009, Table 4.1; LeBlanc: Liska &
//! Wendroff 2003; the colliding cold flows: Noh 1987, planar) dimensionless.
inline std::vector<ShockTubeCase> shock_tube_cases() {
  const auto tube = [](GasState l, GasState r, double gamma, double x0, double a, double b,
                       double t_end, int n) {
    ShockTube t;
    t.left = l;
    t.right = r;
    t.gamma_left = t.gamma_right = gamma;
    t.x0 = x0;
    t.domain_lo = a;
    t.domain_hi = b;
    t.t_end = t_end;
    t.particles = n;
    return t;
  };
  const double leblanc_gamma = 5.0 / 3.0;
  const double noh_gamma = 5.0 / 3.0;
  return {
      {"seed", "seed §3 as printed, 3 | 1 GPa; its waves leave ±6 mm by 4 µs, so on ±12 mm",
       tube({1.5, 0, 3}, {1.2, 0, 1}, 3.0, 0.0, -12.0, 12.0, 4.0, 3200)},
      {"seed-kbar", "seed §3 read as 3e9 | 1e9 dyn/cm² = 0.3 | 0.1 GPa on the seed's ±6 mm",
       tube({1.5, 0, 0.3}, {1.2, 0, 0.1}, 3.0, 0.0, -6.0, 6.0, 4.0, 1600)},
      {"sod", "Sod (Toro test 1)", tube({1, 0, 1}, {0.125, 0, 0.1}, 1.4, 0.5, 0, 1, 0.2, 1000)},
      {"123", "Toro test 2, two rarefactions, near vacuum",
       tube({1, -2, 0.4}, {1, 2, 0.4}, 1.4, 0.5, 0, 1, 0.15, 1000)},
      {"blast-left", "Toro test 3, left half of the blast-wave problem",
       tube({1, 0, 1000}, {1, 0, 0.01}, 1.4, 0.5, 0, 1, 0.012, 1000)},
      {"leblanc", "LeBlanc: density ratio 1000, energy ratio 1e6",
       tube({1, 0, (leblanc_gamma - 1) * 1.0 * 0.1}, {1e-3, 0, (leblanc_gamma - 1) * 1e-3 * 1e-7},
            leblanc_gamma, 3.0, 0, 9, 6.0, 1000)},
      // Toro (2009) Table 4.1 test 5 (x0 = 0.4, t = 0.035 as in his Table 10.1 test 4): the star
      // states of tests 3 and 4 collide; exact p* = 1691.64, u* = 8.68975, ρ*L = 14.2823,
      // ρ*R = 31.0426 (Toro Table 4.2), three waves to the right: shock, contact, shock.
      {"blast-collision", "Toro test 5, collision of the two blast waves of tests 3 and 4",
       tube({5.99924, 19.5975, 460.894}, {5.99242, -6.19633, 46.0950}, 1.4, 0.4, 0, 1, 0.035,
            1000)},
      // Two cold streams colliding at x0: planar Noh (1987) as a Riemann problem with p = 1e-6
      // instead of 0 (ExactRiemann needs p > 0). Exact: u* = 0, p* = 1.33333, ρ* = 3.99999 and
      // two shocks at ±0.33333 (±0.2 from x0 at t = 0.6), each Mach 1033 into the cold gas
      // ((1 + 1/3)/c0, c0 = sqrt(γ p/ρ) = 1.291e-3).
      {"strong-shock", "colliding cold flows (planar Noh 1987), u = ±1, p = 1e-6: Mach 1033 shocks",
       tube({1, 1, 1e-6}, {1, -1, 1e-6}, noh_gamma, 0.5, 0, 1, 0.6, 1000)},
  };
}

//! The case called `name`; throws std::invalid_argument listing the known names.
inline ShockTubeCase shock_tube_case(const std::string& name) {
  return detail::find_named(shock_tube_cases(), name, "case");
}

}  // namespace hvsph

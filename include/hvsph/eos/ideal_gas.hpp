#pragma once
#include <algorithm>
#include <cmath>

#include "hvsph/concepts.hpp"
#include "hvsph/detail/checks.hpp"

namespace hvsph {

//! Ideal gas p = (γ - 1) ρ e, c² = γ p/ρ (Toro 2009, eq. 1.9 and 3.6).
struct IdealGas {
  double gamma = 1.4;

  IdealGas() = default;
  explicit IdealGas(double gamma_) : gamma(gamma_) {
    detail::require(std::isfinite(gamma) && gamma > 1.0, "IdealGas", "gamma", "> 1", gamma);
  }

  //! Pressure and sound speed; a negative e (never reached by a consistent scheme) gives p = 0.
  EosState state(double rho, double e) const {
    const double e_pos = std::max(e, 0.0);
    return {(gamma - 1.0) * rho * e_pos, std::sqrt(gamma * (gamma - 1.0) * e_pos)};
  }

  //! Slope of the shock velocity over the velocity jump in the strong-shock limit: the
  //! Rankine-Hugoniot compression ρ2/ρ1 = (γ + 1)/(γ - 1) and mass conservation
  //! ρ1 U_s = ρ2 (U_s - u_p) give U_s = (γ + 1)/2 u_p. For the two-shock contact solver.
  double shock_slope() const { return 0.5 * (gamma + 1.0); }
  //! Specific internal energy of a state (ρ, p): e = p/((γ - 1) ρ).
  double internal_energy(double rho, double p) const { return p / ((gamma - 1.0) * rho); }
};

}  // namespace hvsph

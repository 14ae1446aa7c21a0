#pragma once
#include <algorithm>
#include <cmath>
#include <limits>

#include "hvsph/analysis/exact_riemann.hpp"

namespace hvsph {

//! Normal velocity U* and pressure p* at the contact point of a pair.
struct ContactSolution {
  double u_star;
  double p_star;
};

//! One side of a pair's contact problem, velocities along the axis from left to right: U, p, the
//! density and sound speed, the slope A of the material's shock velocity over the particle
//! velocity jump (EOS `shock_slope()`; read by the two-shock solver only) and the ratio of
//! specific heats (IdealGas::gamma; read by the exact gas solver only).
struct ContactSide {
  double u;
  double p;
  double rho;
  double c;
  double shock_slope = 0.0;
  double gamma = 0.0;
};

//! Acoustic (linearised) Riemann solution between a left state (U_l, p_l, Z_l) and a right state
//! (U_r, p_r, Z_r), velocities along the axis from left to right, impedances Z = ρc
//! (seed eqs. 7-8; Parshikov & Medin 2002, J Comput Phys 180, eq. 31).
inline ContactSolution acoustic_contact(double u_l, double p_l, double z_l, double u_r, double p_r,
                                        double z_r) {
  const double inverse_z_sum = 1.0 / (z_l + z_r);  // one division for both
  return {(z_l * u_l + z_r * u_r - (p_r - p_l)) * inverse_z_sum,
          (z_r * p_l + z_l * p_r - z_l * z_r * (u_r - u_l)) * inverse_z_sum};
}

//! The contact solution and the part of p* that the velocity jump adds, p* - p̄_Z with
//! p̄_Z = (Z_r p_l + Z_l p_r)/(Z_l + Z_r) the pressure without a jump: -Z_l Z_r/(Z_l + Z_r)
//! (U_r - U_l) for a solver linear in the jump. The compatible energy flux dissipates with it.
struct ContactSolve {
  ContactSolution solution;
  double jump_pressure;
};

//! The ContactSolve of an acoustic-form solution with impedances z_l, z_r.
inline ContactSolve acoustic_solve(const ContactSide& l, const ContactSide& r, double z_l,
                                   double z_r) {
  return {acoustic_contact(l.u, l.p, z_l, r.u, r.p, z_r), -z_l * z_r / (z_l + z_r) * (r.u - l.u)};
}

//! The solution of a pair whose impedances vanish (cold gas at rest, p = c = 0 on both sides):
//! the mean velocity and pressure, no jump.
inline ContactSolve at_rest_solve(const ContactSide& l, const ContactSide& r) {
  return {{0.5 * (l.u + r.u), 0.5 * (l.p + r.p)}, 0.0};
}

//! The seed's contact solver: acoustic impedances Z = ρc (seed eqs. 7-8).
struct AcousticSolver {
  static constexpr bool needs_shock_slope = false;
  static constexpr bool needs_gamma = false;
  static ContactSolve solve(const ContactSide& l, const ContactSide& r) {
    return acoustic_solve(l, r, l.rho * l.c, r.rho * r.c);
  }
};

//! Two-shock approximate Riemann solver (Dukowicz 1985, J Comput Phys 61, 119): each
//! side's impedance is its Hugoniot's, Z = ρ(c + A|U* - U|), where the shock velocity in the
//! material is U_s = c + A u_p (a linear U_s-u_p solid: A = s; an ideal gas in the strong-shock
//! limit: A = (γ + 1)/2); solved by fixed-point iteration from U* = the mean of the two sides.
//! Where the acoustic impedance ρc is far too small (a cold gas hit at Mach 10⁴, Noh's problem)
//! this gives the strong-shock pressure ρ A u_p² that the acoustic solver misses. In expansion
//! (U* moving away from the side) the term still stiffens the side, which only adds dissipation.
struct TwoShockSolver {
  static constexpr bool needs_shock_slope = true;
  static constexpr bool needs_gamma = false;
  static constexpr int iterations = 2;  //!< after the first solve; a third changes p* < 1 %
  static ContactSolve solve(const ContactSide& l, const ContactSide& r) {
    const double half_jump = 0.5 * std::abs(r.u - l.u);  // |U* - U| of each side for U* = Ū
    ContactSolve s = {};
    double z_l = l.rho * (l.c + l.shock_slope * half_jump);
    double z_r = r.rho * (r.c + r.shock_slope * half_jump);
    for (int k = 0; k <= iterations; ++k) {
      if (!(z_l + z_r > 0.0)) return at_rest_solve(l, r);
      s = acoustic_solve(l, r, z_l, z_r);
      z_l = l.rho * (l.c + l.shock_slope * std::abs(s.solution.u_star - l.u));
      z_r = r.rho * (r.c + r.shock_slope * std::abs(s.solution.u_star - r.u));
    }
    return s;
  }
};

//! HLLC (Toro, Spruce & Speares 1994, Shock Waves 4, 25; Toro 2009, "Riemann Solvers and
//! Numerical Methods for Fluid Dynamics", §10.4): the contact speed S* and the star pressure
//! p* = p_L + ρ_L (S_L - u_L)(S* - u_L) of two waves S_L ≤ S_R bounding the fan, with Davis's
//! direct estimates S_L = min(u_L - c_L, u_R - c_R), S_R = max(u_L + c_L, u_R + c_R) (Davis 1988,
//! SIAM J Sci Stat Comput 9, 445; Toro 2009 §10.5.1). For any S_L < u_L and S_R > u_R these are
//! the acoustic formulas with Z_L = ρ_L (u_L - S_L) ≥ ρ_L c_L and Z_R = ρ_R (S_R - u_R) ≥ ρ_R c_R,
//! so the solve is the acoustic one with those impedances; in a cold gas hit at Δu they are
//! ρ Δu, 1.5 times the Hugoniot's ρ (γ + 1)/2 Δu/2 of γ = 5/3: more dissipation, never less.
struct HllcSolver {
  static constexpr bool needs_shock_slope = false;
  static constexpr bool needs_gamma = false;
  static ContactSolve solve(const ContactSide& l, const ContactSide& r) {
    const double s_l = std::min(l.u - l.c, r.u - r.c), s_r = std::max(l.u + l.c, r.u + r.c);
    const double z_l = l.rho * (l.u - s_l), z_r = r.rho * (s_r - r.u);
    if (!(z_l + z_r > 0.0)) return at_rest_solve(l, r);
    return acoustic_solve(l, r, z_l, z_r);
  }
};

//! The exact Riemann solution of two ideal gases (Toro 2009 ch. 4, exact_star_state), for
//! reference: p* and U* of the star region, p* = 0 where a vacuum opens. The jump pressure is
//! p*(U_l, U_r) - p*(Ū, Ū), what the velocity jump adds to the pressure that the two states give
//! at rest: two iterative solves a pair. Reads each side's γ: ideal gases only.
struct ExactGasSolver {
  static constexpr bool needs_shock_slope = false;
  static constexpr bool needs_gamma = true;
  static ContactSolve solve(const ContactSide& l, const ContactSide& r) {
    constexpr double tiny = std::numeric_limits<double>::min();  // p = 0 (e = 0) as a vacuum's edge
    const GasState left{l.rho, l.u, std::max(l.p, tiny)}, right{r.rho, r.u, std::max(r.p, tiny)};
    const ExactStar star = exact_star_state(left, right, l.gamma, r.gamma);
    const double mean = 0.5 * (l.u + r.u);
    const ExactStar still =
        exact_star_state({l.rho, mean, left.p}, {r.rho, mean, right.p}, l.gamma, r.gamma);
    return {{star.u, star.p}, star.p - still.p};
  }
};

}  // namespace hvsph

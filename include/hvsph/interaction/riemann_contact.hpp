#pragma once
#include <algorithm>
#include <cmath>

#include "hvsph/interaction/pair.hpp"

namespace hvsph {

//! Normal velocity U* and pressure p* at the contact point of a pair.
struct ContactSolution {
  double u_star;
  double p_star;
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

//! First-order contact states: each side of the contact carries its particle's own values (seed).
struct PiecewiseConstant {
  static constexpr bool needs_gradients = false;
  template <Dimension D>
  using State = PairState<D>;
};

//! Van Leer's harmonic limiter (van Leer 1974, J Comput Phys 14): limited slope from a particle's
//! own gradient estimate `own` and the pair's centred difference `centred`; 0 at extrema, and
//! never more than twice the smaller, so the reconstructed value stays between the two particles.
inline double van_leer_limit(double own, double centred) {
  const double product = own * centred;
  return product > 0.0 ? 2.0 * product / (own + centred) : 0.0;
}

//! Second-order contact states (beyond the seed): p and U extrapolated from each particle to the
//! pair midpoint with its SPH gradient, limited on the pair axis against the centred difference
//! (MUSCL after van Leer 1979, applied pairwise as in Inutsuka 2002, J Comput Phys 179, §3.3,
//! and Murante et al. 2011, MNRAS 417, §2.3).
struct LinearReconstruction {
  static constexpr bool needs_gradients = true;
  template <Dimension D>
  using State = PairStateWithGradients<D>;
};

//! Continuity through the contact velocity, seed eq. (11): dρ_i/dt = -2ρ_i Σ (m_j/ρ_j)(U_i - U*)
//! W'/h. U* carries the pressure term -(p_j - p_i)/(Z_i + Z_j), a diffusion of density that lets ρ
//! drift from the particles' spacing after a strong start-up (docs/accuracy-cost.md).
struct ContactContinuity {
  static constexpr bool kinematic = false;
};

//! Continuity through the particles' own velocities, seed eq. (4): dρ_i/dt = ρ_i Σ (m_j/ρ_j)
//! (v_i - v_j)·∇_i W_ij (beyond the seed for the Riemann scheme): ρ follows the particle spacing.
//! Momentum and energy are the seed's eqs. (12)-(13) either way, so both are still conserved.
struct KinematicContinuity {
  static constexpr bool kinematic = true;
};

//! The seed's contact pressure p* as eq. (8) gives it. Between particles that move apart it falls
//! below both particles' pressures, and below zero: a cohesion that no material state has.
struct AcousticContactPressure {
  static constexpr bool bounded = false;
};

//! p* bounded below by the lower of the two particles' pressures (beyond the seed): the pair
//! carries tension only where a material state does (the EOS's tensile cut-off, intact material),
//! and fragmented material (p ≥ 0) separates freely, as two rarefactions of the exact solution
//! end at p = 0 rather than in tension (Toro 2009, Riemann Solvers, §4.3.3, vacuum generation).
//! The debris clouds use it; without it the acoustic p* glues the expanding cloud together.
struct NoContactCohesion {
  static constexpr bool bounded = true;
};

//! Riemann-contact SPH (seed eqs. 7-13, after Parshikov et al. 2000 and Parshikov & Medin 2002):
//! the pair exchanges momentum and energy through the contact pressure p* and velocity U*;
//! no artificial viscosity. `Reconstruction` chooses first order (the seed) or second order;
//! `Continuity` the seed's eq. (11) or the kinematic eq. (4).
template <class Reconstruction = PiecewiseConstant, class Continuity = ContactContinuity,
          class ContactPressure = AcousticContactPressure>
struct RiemannContact {
  static constexpr bool needs_gradients = Reconstruction::needs_gradients;
  template <Dimension D>
  using State = typename Reconstruction::template State<D>;

  //! Contact solution of the pair, with reconstructed states when the policy asks for them.
  template <Dimension D>
  ContactSolution contact(const State<D>& i, const State<D>& j, const PairGeometry<D>& g) const {
    double u_i = axial_velocity(i, g), u_j = axial_velocity(j, g);
    double p_i = i.p, p_j = j.p;
    if constexpr (Reconstruction::needs_gradients) {
      const double half_r = 0.5 * g.r;
      const double dp = 0.5 * (p_j - p_i), du = 0.5 * (u_j - u_i);
      p_i += van_leer_limit(half_r * i.grad_p.dot(g.e_ij), dp);
      p_j -= van_leer_limit(half_r * j.grad_p.dot(g.e_ij), dp);
      u_i += van_leer_limit(half_r * g.e_ij.dot(i.strain_rate * g.e_ij), du);
      u_j -= van_leer_limit(half_r * g.e_ij.dot(j.strain_rate * g.e_ij), du);
    }
    return acoustic_contact(u_i, p_i, i.rho * i.c, u_j, p_j, j.rho * j.c);
  }

  //! Contribution of j to the rates of i (seed eqs. 11-13, with W'_ij/h = dW/dr).
  template <Dimension D>
  PairRate<D> rate(const State<D>& i, const State<D>& j, const PairGeometry<D>& g) const {
    return pair_rates(i, j, g).i;  // the compiler drops j's half
  }

  //! Both rates of the pair from one contact solution: seen from j the axis turns round, so p* is
  //! the same and U* changes sign (acoustic_contact with the sides swapped). i's half is bit for
  //! bit what rate() gives.
  template <Dimension D>
  PairRates<D> pair_rates(const State<D>& i, const State<D>& j, const PairGeometry<D>& g) const {
    ContactSolution s = contact<D>(i, j, g);
    if constexpr (ContactPressure::bounded) s.p_star = std::max(s.p_star, std::min(i.p, j.p));
    const double u_i = axial_velocity(i, g), u_j = axial_velocity(j, g);
    const double closing_i = u_i - s.u_star;  // U_i - U*
    const double closing_j = s.u_star - u_j;  // U_j - U* on j's axis e_ji = -e_ij
    const double inverse_rho_i = i.inverse_rho, inverse_rho_j = j.inverse_rho;
    const double inverse_rho_ij = inverse_rho_i * inverse_rho_j;
    const double pressure_factor_i = 2.0 * j.mass * s.p_star * inverse_rho_ij * g.dwdr;
    const double pressure_factor_j = 2.0 * i.mass * s.p_star * inverse_rho_ij * g.dwdr;
    PairRates<D> out;
    if constexpr (Continuity::kinematic) {  // seed eq. (4)
      out.i.drho = -i.rho * j.mass * inverse_rho_j * (u_i - u_j) * g.dwdr;
      out.j.drho = -j.rho * i.mass * inverse_rho_i * (u_i - u_j) * g.dwdr;
    } else {  // seed eq. (11)
      out.i.drho = -2.0 * i.rho * j.mass * inverse_rho_j * closing_i * g.dwdr;
      out.j.drho = -2.0 * j.rho * i.mass * inverse_rho_i * closing_j * g.dwdr;
    }
    out.i.dv = pressure_factor_i * g.e_ij;  // seed eq. (12)
    out.j.dv = pressure_factor_j * -g.e_ij;
    out.i.de = -pressure_factor_i * closing_i;  // seed eq. (13)
    out.j.de = -pressure_factor_j * closing_j;
    return out;
  }

  //! Signal velocity for the Courant limit (Monaghan 1997).
  template <Dimension D>
  double signal_velocity(const State<D>& i, const State<D>& j, const PairGeometry<D>& g) const {
    return monaghan_signal_velocity<D>(i, j, g);
  }
};

//! `riemann` of the debris clouds: the seed's scheme with p* ≥ min(p_i, p_j).
using RiemannNoCohesion = RiemannContact<PiecewiseConstant, ContactContinuity, NoContactCohesion>;
//! `riemann-kc` of the debris clouds: RiemannKinematic with p* ≥ min(p_i, p_j).
using RiemannKinematicNoCohesion =
    RiemannContact<PiecewiseConstant, KinematicContinuity, NoContactCohesion>;
//! `riemann2` of the debris clouds: Riemann2 with p* ≥ min(p_i, p_j).
using Riemann2NoCohesion =
    RiemannContact<LinearReconstruction, ContactContinuity, NoContactCohesion>;

//! The seed's first-order Riemann-contact SPH.
using Riemann = RiemannContact<PiecewiseConstant>;
//! Riemann-contact SPH with limited linear reconstruction (`riemann2` in the examples).
using Riemann2 = RiemannContact<LinearReconstruction>;
//! First-order Riemann-contact SPH with the kinematic continuity equation (`riemann-kc`).
using RiemannKinematic = RiemannContact<PiecewiseConstant, KinematicContinuity>;
//! Reconstructed Riemann-contact SPH with the kinematic continuity equation (`riemann2-kc`).
using Riemann2Kinematic = RiemannContact<LinearReconstruction, KinematicContinuity>;

}  // namespace hvsph

#pragma once
// The artificial heat flux of a pair: standard SPH's (Standard<Viscosity, HeatFlux>) and the
// Riemann schemes' conducting energy flux (CompatibleConductingFlux, riemann_contact.hpp).
#include <cmath>

#include "hvsph/detail/checks.hpp"
#include "hvsph/interaction/pair.hpp"

namespace hvsph {

//! Artificial heat flux after Noh (1987, J Comput Phys 72) in the SPH form of an artificial
//! conductivity (Price 2008, J Comput Phys 227, eq. 28-29):
//! de_i/dt += Σ_j m_j α_u v_sig^u (e_i - e_j)/ρ̄_ij · dW/dr,  v_sig^u = sqrt(|p_i - p_j|/ρ̄_ij).
struct ArtificialConductivity {
  static constexpr bool enabled = true;
  double alpha_u = 1.0;

  ArtificialConductivity() = default;
  explicit ArtificialConductivity(double alpha_u_) : alpha_u(alpha_u_) {
    detail::require(std::isfinite(alpha_u) && alpha_u >= 0.0, "ArtificialConductivity", "alpha_u",
                    ">= 0", alpha_u);
  }

  //! Whether the flux is on (α_u > 0); off at run time, Standard skips it.
  bool active() const { return alpha_u != 0.0; }

  //! What the two fluxes of a pair share: v_sig^u = sqrt(|p_i - p_j|/ρ̄_ij) and 1/ρ̄_ij.
  struct PairTerms {
    double v_sig;
    double inverse_rho_bar;
  };
  template <Dimension D>
  PairTerms pair_terms(const PairState<D>& i, const PairState<D>& j) const {
    return pair_terms(i, j, inverse_mean_density(i, j));
  }
  //! The same with 1/ρ̄_ij given.
  template <Dimension D>
  PairTerms pair_terms(const PairState<D>& i, const PairState<D>& j, double inverse_rho_bar) const {
    return {std::sqrt(std::abs(i.p - j.p) * inverse_rho_bar), inverse_rho_bar};
  }

  //! Price (2008) eq. 28 for one side: the flux into a particle of energy `e_to` from a
  //! neighbour of mass `mass_from` and energy `e_from` (j → i, or i → j with the roles swapped).
  double energy_rate(double mass_from, double e_to, double e_from, const PairTerms& t,
                     double dwdr) const {
    return mass_from * alpha_u * t.v_sig * (e_to - e_from) * t.inverse_rho_bar * dwdr;
  }

  //! Contribution of j to de_i/dt (Price 2008 eq. 28).
  template <Dimension D>
  double energy_rate(const PairState<D>& i, const PairState<D>& j, const PairGeometry<D>& g) const {
    return energy_rate(j.mass, i.e, j.e, pair_terms(i, j), g.dwdr);
  }
};

//! No artificial heat flux: the term is compiled out.
struct NoHeatFlux {
  static constexpr bool enabled = false;
  template <Dimension D>
  double energy_rate(const PairState<D>&, const PairState<D>&, const PairGeometry<D>&) const {
    return 0.0;
  }
};

}  // namespace hvsph

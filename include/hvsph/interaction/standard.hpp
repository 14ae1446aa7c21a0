#pragma once
#include <cmath>
#include <type_traits>

#include "hvsph/detail/checks.hpp"
#include "hvsph/interaction/heat_flux.hpp"
#include "hvsph/interaction/pair.hpp"

namespace hvsph {

//! Monaghan artificial viscosity (Monaghan & Gingold 1983, J Comput Phys 52; Monaghan 1992,
//! ARA&A 30, eq. 4.2): Π_ij = (-α c̄ μ + β μ²)/ρ̄ for approaching pairs, else 0,
//! μ = h̄ v_ij·x_ij/(r² + ε h̄²).
struct MonaghanViscosity {
  static constexpr bool enabled = true;
  double alpha = 1.0;
  double beta = 2.0;
  double epsilon = 0.01;  //!< keeps μ finite as r → 0

  MonaghanViscosity() = default;
  MonaghanViscosity(double alpha_, double beta_, double epsilon_ = 0.01)
      : alpha(alpha_), beta(beta_), epsilon(epsilon_) {
    detail::require(std::isfinite(alpha) && alpha >= 0.0, "MonaghanViscosity", "alpha", ">= 0",
                    alpha);
    detail::require(std::isfinite(beta) && beta >= 0.0, "MonaghanViscosity", "beta", ">= 0", beta);
    detail::require_positive("MonaghanViscosity", "epsilon", epsilon);
  }

  //! Whether the viscosity is on (α or β > 0); off at run time, Standard skips it.
  bool active() const { return alpha != 0.0 || beta != 0.0; }

  //! Π_ij of Monaghan (1992) eq. 4.2.
  template <Dimension D>
  double pi(const PairState<D>& i, const PairState<D>& j, const PairGeometry<D>& g) const {
    return pi(i, j, g, inverse_mean_density(i, j));
  }
  //! The same with 1/ρ̄_ij given (a pair loop that needs it for the heat flux too).
  template <Dimension D>
  double pi(const PairState<D>& i, const PairState<D>& j, const PairGeometry<D>& g,
            double inverse_rho_bar) const {
    // v_ij·x_ij = -r (U_i - U_j) with x_ij = x_i - x_j = -r e_ij; μ = 0 for a receding pair,
    // so Π = 0 there, without a branch (a loop across pairs vectorises)
    const double vx = -g.r * (axial_velocity(i, g) - axial_velocity(j, g));
    const double approaching_vx = vx < 0.0 ? vx : 0.0;
    const double mu = g.h_ij * approaching_vx / (g.r * g.r + epsilon * g.h_ij * g.h_ij);
    return (-alpha * 0.5 * (i.c + j.c) * mu + beta * mu * mu) * inverse_rho_bar;
  }
};

//! No artificial viscosity: the term is compiled out.
struct NoViscosity {
  static constexpr bool enabled = false;
  template <Dimension D>
  double pi(const PairState<D>&, const PairState<D>&, const PairGeometry<D>&) const {
    return 0.0;
  }
  //! The form Standard's pair loop calls (1/ρ̄_ij given), as MonaghanViscosity has it.
  template <Dimension D>
  double pi(const PairState<D>&, const PairState<D>&, const PairGeometry<D>&, double) const {
    return 0.0;
  }
};

//! Policy P (a viscosity or heat flux with a run-time switch) known to be on: `active()` is a
//! constant, so a pair takes no branch on it (Standard::with_terms_resolved).
template <class P>
struct SwitchedOn : P {
  static constexpr bool active() { return true; }
};

//! Standard SPH, the seed's comparison scheme: seed eqs. (4)-(6) with an optional artificial
//! viscosity and an optional artificial heat flux.
template <class Viscosity = MonaghanViscosity, class HeatFlux = ArtificialConductivity>
struct Standard {
  static constexpr bool needs_gradients = false;
  //! A solid's deviatoric stress adds its pair terms to these (interaction/deviatoric_pair.hpp).
  static constexpr bool accepts_deviatoric_stress = true;
  template <Dimension D>
  using State = PairState<D>;

  [[no_unique_address]] Viscosity viscosity{};
  [[no_unique_address]] HeatFlux heat_flux{};

  //! Contribution of j to the rates of i.
  template <Dimension D>
  PairRate<D> rate(const PairState<D>& i, const PairState<D>& j, const PairGeometry<D>& g) const {
    return pair_rates(i, j, g).i;  // the compiler drops j's half
  }

  //! Both rates of the pair in one evaluation: the pressure term, Π_ij = Π_ji and the heat
  //! flux's v_sig^u are the pair's, each particle weights them with the other's mass. Each half
  //! is bit for bit what rate() gives for its side.
  template <Dimension D>
  PairRates<D> pair_rates(const PairState<D>& i, const PairState<D>& j,
                          const PairGeometry<D>& g) const {
    // ∇_i W_ij = dW/dr (x_i - x_j)/r = -dW/dr e_ij; (v_i - v_j)·∇_i W_ij = -dW/dr (U_i - U_j),
    // the same seen from j (both factors change sign)
    const double v_dot_grad = -g.dwdr * (axial_velocity(i, g) - axial_velocity(j, g));
    const double inverse_rho_i = i.inverse_rho, inverse_rho_j = j.inverse_rho;
    // Π_ij and the heat flux share 1/ρ̄_ij: one division (where neither is on, compiled out)
    [[maybe_unused]] const double inverse_rho_bar = inverse_mean_density(i, j);
    double pressure_term = (i.p + j.p) * (inverse_rho_i * inverse_rho_j);
    if constexpr (Viscosity::enabled) {
      if (viscosity.active()) {  // a branch that never changes (none for SwitchedOn)
        pressure_term += viscosity.pi(i, j, g, inverse_rho_bar);
      }
    }
    PairRates<D> out;
    // seed eq. (4), read as m_j ρ_i/ρ_j (docs/physics.md §1)
    out.i.drho = j.mass * i.rho * inverse_rho_j * v_dot_grad;
    out.j.drho = i.mass * j.rho * inverse_rho_i * v_dot_grad;
    // seed eq. (5) with Π_ij: dv_i/dt = -Σ m_j ((p_i + p_j)/(ρ_i ρ_j) + Π_ij) ∇_i W_ij
    out.i.dv = (j.mass * pressure_term * g.dwdr) * g.e_ij;
    out.j.dv = (i.mass * pressure_term * g.dwdr) * -g.e_ij;
    // seed eq. (6) with Π_ij/2
    out.i.de = 0.5 * j.mass * pressure_term * v_dot_grad;
    out.j.de = 0.5 * i.mass * pressure_term * v_dot_grad;
    if constexpr (HeatFlux::enabled) {
      if (!heat_flux.active()) return out;  // α_u = 0: a branch that never changes
      const auto terms = heat_flux.pair_terms(i, j, inverse_rho_bar);  // one square root for both
      out.i.de += heat_flux.energy_rate(j.mass, i.e, j.e, terms, g.dwdr);
      out.j.de += heat_flux.energy_rate(i.mass, j.e, i.e, terms, g.dwdr);
    }
    return out;
  }

  //! Calls f with this interaction's switches resolved: each term that is off at run time
  //! (α = β = 0, α_u = 0) compiled out, each that is on SwitchedOn, so that its pairs take no
  //! branch on them (the pair pass across lanes, evaluation/lane_pass.hpp, which vectorises only
  //! a loop without branches). The rates are those of this interaction, bit for bit.
  template <class F>
  void with_terms_resolved(F&& f) const {
    const auto with_heat_flux = [&](const auto& resolved_viscosity) {
      using V = std::decay_t<decltype(resolved_viscosity)>;
      if constexpr (HeatFlux::enabled) {
        if (heat_flux.active()) {
          f(Standard<V, SwitchedOn<HeatFlux>>{resolved_viscosity, {heat_flux}});
        } else {
          f(Standard<V, NoHeatFlux>{resolved_viscosity, {}});
        }
      } else {
        f(Standard<V, HeatFlux>{resolved_viscosity, heat_flux});
      }
    };
    if constexpr (Viscosity::enabled) {
      if (viscosity.active()) {
        with_heat_flux(SwitchedOn<Viscosity>{viscosity});
      } else {
        with_heat_flux(NoViscosity{});
      }
    } else {
      with_heat_flux(viscosity);
    }
  }

  //! Signal velocity for the Courant limit (Monaghan 1997).
  template <Dimension D>
  double signal_velocity(const PairState<D>& i, const PairState<D>& j,
                         const PairGeometry<D>& g) const {
    return monaghan_signal_velocity(i, j, g);
  }
};

// The variants of Standard by name (Standard<> itself, Monaghan viscosity and artificial
// conductivity, is `standard`; the run-time names: hvsph/interaction/named.hpp).
//! `standard-no-heat-flux`: Monaghan viscosity, the heat-flux term compiled out.
using StandardNoHeatFlux = Standard<MonaghanViscosity, NoHeatFlux>;
//! Artificial conductivity alone, the viscosity term compiled out.
using StandardNoViscosity = Standard<NoViscosity, ArtificialConductivity>;
//! Seed eqs. (4)-(6) alone: neither viscosity nor heat flux.
using StandardNoDissipation = Standard<NoViscosity, NoHeatFlux>;

}  // namespace hvsph

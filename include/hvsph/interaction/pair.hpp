#pragma once
#include <Eigen/Core>
#include <concepts>
#include <limits>
#include <utility>

#include "hvsph/concepts.hpp"

namespace hvsph {

//! What an interaction sees of one particle of a pair.
template <Dimension D>
struct PairState {
  using Vector = typename D::Vector;
  Vector x;
  Vector v;
  double mass;  //!< mass in the kernel sums (D::kernel_mass)
  double rho;
  double e;
  double p;
  double c;
  //! 1/ρ, which the solver computes once per particle and evaluation, so that a pair takes no
  //! division for it; NaN until set, so that a state built without it cannot go unnoticed.
  double inverse_rho = std::numeric_limits<double>::quiet_NaN();
  //! The material's shock slope A (EOS shock_slope()), set only for interactions whose contact
  //! solver reads it (`I::needs_shock_slope`).
  double shock_slope = 0.0;
  //! The material's γ (IdealGas::gamma), set only for interactions whose contact solver reads it
  //! (`I::needs_gamma`: the exact gas solver).
  double gamma = 0.0;
};

//! PairState plus the limited-reconstruction gradients that second-order interactions need.
template <Dimension D>
struct PairStateWithGradients : PairState<D> {
  using Vector = typename D::Vector;
  using Matrix = Eigen::Matrix<double, D::dims, D::dims>;
  Vector grad_p = Vector::Zero();
  //! ½(∇v + ∇vᵀ), (∇v)_ab = ∂v_a/∂x_b: the symmetric part of ∇v is all that a reconstruction
  //! along the pair, e·∇v·e, reads.
  Matrix strain_rate = Matrix::Zero();
};

//! Geometry of the pair (i, j) as the solver hands it to an interaction.
template <Dimension D>
struct PairGeometry {
  typename D::Vector e_ij;  //!< unit vector from i to j
  double r;                 //!< |x_j - x_i| > 0
  double dwdr;              //!< symmetrised kernel slope ½(W'(r, h_i) + W'(r, h_j)) ≤ 0
  double h_ij;              //!< ½(h_i + h_j)
  //! The two slopes W'(r, h_i) and W'(r, h_j) of which dwdr is the mean, for interactions whose
  //! continuity is the derivative of i's own kernel sum; NaN until set.
  double dwdr_i = std::numeric_limits<double>::quiet_NaN();
  double dwdr_j = std::numeric_limits<double>::quiet_NaN();
};

//! Contribution of neighbour j to the rates of particle i.
template <Dimension D>
struct PairRate {
  double drho = 0.0;
  typename D::Vector dv = D::Vector::Zero();
  double de = 0.0;
};

//! What one evaluation of the pair (i, j) gives both particles: `i` from j and `j` from i.
template <Dimension D>
struct PairRates {
  PairRate<D> i;
  PairRate<D> j;
};

//! A pair interaction: `I::needs_gradients` (bool), `using State = PairState or
//! PairStateWithGradients`, `rate(i, j, g)` → PairRate for i, and `signal_velocity(i, j, g)`
//! for the CFL limit, which must be symmetric in the pair (the solver's symmetric pass applies
//! one value to both particles). Optional: `pair_rates(i, j, g)` → PairRates, both rates in one
//! evaluation (rates_of_pair() falls back on two calls of `rate`).
template <class I, class D>
concept PairInteraction = Dimension<D> &&
    requires(const I& interaction, const typename I::template State<D>& a,
             const PairGeometry<D>& g) {
  { I::needs_gradients } -> std::convertible_to<bool>;
  { interaction.rate(a, a, g) } -> std::same_as<PairRate<D>>;
  { interaction.signal_velocity(a, a, g) } -> std::convertible_to<double>;
};

//! The geometry of the pair (i, j) as j sees it: e_ji = -e_ij; r, dW/dr and h_ij are symmetric.
template <Dimension D>
PairGeometry<D> reversed(PairGeometry<D> g) {
  g.e_ij = -g.e_ij;
  std::swap(g.dwdr_i, g.dwdr_j);
  return g;
}

//! Both rates of the pair (i, j): the interaction's `pair_rates`, which shares the terms the two
//! have in common, where it has one, else `rate(i, j, g)` and `rate(j, i, reversed(g))`.
template <class I, Dimension D, class State>
PairRates<D> rates_of_pair(const I& interaction, const State& i, const State& j,
                           const PairGeometry<D>& g) {
  if constexpr (requires { interaction.pair_rates(i, j, g); }) {
    return interaction.pair_rates(i, j, g);
  } else {
    return {interaction.rate(i, j, g), interaction.rate(j, i, reversed(g))};
  }
}

//! Calls f with `interaction` with its run-time switches resolved (`with_terms_resolved`: the
//! terms that are off compiled out, those that are on without a test), where it has any, else
//! with the interaction itself.
template <class I, class F>
void with_terms_resolved(const I& interaction, F&& f) {
  if constexpr (requires { interaction.with_terms_resolved(f); }) {
    interaction.with_terms_resolved(f);
  } else {
    f(interaction);
  }
}

//! 1/ρ̄_ij = 2/(ρ_i + ρ_j), the inverse of the pair's mean density.
template <Dimension D>
double inverse_mean_density(const PairState<D>& i, const PairState<D>& j) {
  return 2.0 / (i.rho + j.rho);
}

//! Velocity of i along the pair axis, U_i = v_i·e_ij (seed §3).
template <Dimension D>
double axial_velocity(const PairState<D>& s, const PairGeometry<D>& g) {
  return s.v.dot(g.e_ij);
}

//! Monaghan (1997, J Comput Phys 136, eq. 3.9) signal velocity c_i + c_j - 3 w_ij,
//! w_ij = min(0, (v_i - v_j)·r̂_ij): grows when the pair approaches.
template <Dimension D>
double monaghan_signal_velocity(const PairState<D>& i, const PairState<D>& j,
                                const PairGeometry<D>& g) {
  const double approach = axial_velocity(i, g) - axial_velocity(j, g);  // > 0: closing in
  return i.c + j.c + 3.0 * (approach > 0.0 ? approach : 0.0);
}

}  // namespace hvsph

#pragma once
#include <Eigen/Core>
#include <concepts>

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
};

//! PairState plus the limited-reconstruction gradients that second-order interactions need.
template <Dimension D>
struct PairStateWithGradients : PairState<D> {
  using Vector = typename D::Vector;
  using Matrix = Eigen::Matrix<double, D::dims, D::dims>;
  Vector grad_p = Vector::Zero();
  Matrix grad_v = Matrix::Zero();  //!< (∇v)_ab = ∂v_a/∂x_b
};

//! Geometry of the pair (i, j) as the solver hands it to an interaction.
template <Dimension D>
struct PairGeometry {
  typename D::Vector e_ij;  //!< unit vector from i to j
  double r;                 //!< |x_j - x_i| > 0
  double dwdr;              //!< symmetrised kernel slope ½(W'(r, h_i) + W'(r, h_j)) ≤ 0
  double h_ij;              //!< ½(h_i + h_j)
};

//! Contribution of neighbour j to the rates of particle i.
template <Dimension D>
struct PairRate {
  double drho = 0.0;
  typename D::Vector dv = D::Vector::Zero();
  double de = 0.0;
};

//! A pair interaction: `I::needs_gradients` (bool), `using State = PairState or
//! PairStateWithGradients`, `rate(i, j, g)` → PairRate for i, and `signal_velocity(i, j, g)`
//! for the CFL limit.
template <class I, class D>
concept PairInteraction =
    Dimension<D> && requires(const I& interaction, const typename I::template State<D>& a,
                             const PairGeometry<D>& g) {
      { I::needs_gradients } -> std::convertible_to<bool>;
      { interaction.rate(a, a, g) } -> std::same_as<PairRate<D>>;
      { interaction.signal_velocity(a, a, g) } -> std::convertible_to<double>;
    };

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

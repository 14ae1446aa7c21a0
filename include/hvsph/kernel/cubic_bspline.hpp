#pragma once
#include <numbers>

namespace hvsph {

//! Cubic B-spline kernel of the seed paper (Xu, Tang & Luo 2006, eq. 17), support 2h.
//! W(φ) = σ_d (1 - 1.5φ² + 0.75φ³) on [0,1), σ_d 0.25 (2 - φ)³ on [1,2), 0 beyond; φ = r/h,
//! σ_d = 1/β with β = 1.5h (1D), 0.7πh² (2D), πh³ (3D) (seed eq. 17; Monaghan & Lattanzio 1985).
struct CubicBSpline {
  //! Support radius in units of h.
  static constexpr double support = 2.0;

  //! Normalisation 1/β of seed eq. (17) in `Dims` dimensions.
  template <int Dims>
  static constexpr double norm(double h) {
    static_assert(Dims >= 1 && Dims <= 3, "CubicBSpline: Dims must be 1, 2 or 3");
    if constexpr (Dims == 1)
      return 1.0 / (1.5 * h);
    else if constexpr (Dims == 2)
      return 1.0 / (0.7 * std::numbers::pi * h * h);
    else
      return 1.0 / (std::numbers::pi * h * h * h);
  }

  //! W(q h, h) with q = r/h (seed eq. 17).
  template <int Dims>
  static constexpr double value(double q, double h) {
    if (q >= 2.0) return 0.0;
    const double shape =
        q < 1.0 ? 1.0 - 1.5 * q * q + 0.75 * q * q * q : 0.25 * (2.0 - q) * (2.0 - q) * (2.0 - q);
    return norm<Dims>(h) * shape;
  }

  //! dW/dr at r = q h (derivative of seed eq. 17); ≤ 0 everywhere.
  template <int Dims>
  static constexpr double gradient(double q, double h) {
    return gradient_scale<Dims>(h) * shape_slope(q);
  }

  //! dW/dr = gradient_scale(h) · shape_slope(q): the factor that depends on h alone, which a
  //! pair loop computes once per particle (σ_d/h of seed eq. 17).
  template <int Dims>
  static constexpr double gradient_scale(double h) {
    return norm<Dims>(h) / h;
  }

  //! d(shape)/dq of seed eq. (17): -3q + 2.25q² on [0,1), -0.75(2 - q)² on [1,2), 0 beyond.
  static constexpr double shape_slope(double q) {
    if (q >= 2.0) return 0.0;
    return q < 1.0 ? -3.0 * q + 2.25 * q * q : -0.75 * (2.0 - q) * (2.0 - q);
  }
};

}  // namespace hvsph

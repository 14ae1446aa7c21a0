#pragma once
#include <Eigen/Core>

namespace hvsph {

//! One-dimensional planar geometry: particles are slabs of mass per unit area m.
struct Line {
  //! Number of spatial coordinates (and of kernel dimensions).
  static constexpr int dims = 1;
  //! Position and velocity type.
  using Vector = Eigen::Matrix<double, 1, 1>;
  //! Whether the conservation equations carry geometric source terms (hoop terms in RZ).
  static constexpr bool has_geometric_sources = false;

  //! Mass that enters the kernel sums for a particle of mass m at x (planar: m itself).
  static double kernel_mass(double m, const Vector& /*x*/) { return m; }
  //! Volume element m/ρ of a particle, the length whose d-th root scales h.
  static double volume(double m, double rho, const Vector& x) { return kernel_mass(m, x) / rho; }
};

}  // namespace hvsph

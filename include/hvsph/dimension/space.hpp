#pragma once
#include <Eigen/Core>

namespace hvsph {

//! Three-dimensional geometry: particles are volumes of mass m.
struct Space {
  //! Number of spatial coordinates (and of kernel dimensions).
  static constexpr int dims = 3;
  //! Position and velocity type.
  using Vector = Eigen::Vector3d;
  //! Whether the conservation equations carry geometric source terms (none in 3D).
  static constexpr bool has_geometric_sources = false;

  //! Mass that enters the kernel sums for a particle of mass m at x: m itself.
  static double kernel_mass(double m, const Vector& /*x*/) { return m; }
  //! Volume element m/ρ of a particle, whose cube root scales h.
  static double volume(double m, double rho, const Vector& x) { return kernel_mass(m, x) / rho; }
};

}  // namespace hvsph

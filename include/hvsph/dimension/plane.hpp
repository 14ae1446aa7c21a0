#pragma once
#include <Eigen/Core>

namespace hvsph {

//! Two-dimensional planar geometry: particles are prisms of mass per unit depth m.
struct Plane {
  //! Number of spatial coordinates (and of kernel dimensions).
  static constexpr int dims = 2;
  //! Position and velocity type.
  using Vector = Eigen::Vector2d;
  //! Whether the conservation equations carry geometric source terms (none in planar geometry).
  static constexpr bool has_geometric_sources = false;

  //! Mass that enters the kernel sums for a particle of mass m at x (planar: m itself).
  static double kernel_mass(double m, const Vector& /*x*/) { return m; }
  //! Area element m/ρ of a particle, whose square root scales h.
  static double volume(double m, double rho, const Vector& x) { return kernel_mass(m, x) / rho; }
};

}  // namespace hvsph

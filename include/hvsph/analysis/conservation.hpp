#pragma once
#include <cmath>

#include "hvsph/particles.hpp"

namespace hvsph {

//! Mass, momentum and energy totals of a particle set.
template <Dimension D>
struct Budget {
  double mass = 0.0;
  typename D::Vector momentum = D::Vector::Zero();
  double kinetic = 0.0;
  double internal = 0.0;
  double effects = 0.0;  //!< energy that the solver's effects hold (e.g. gravity's potential)
  double total_energy() const { return kinetic + internal + effects; }
};

//! Σ m, Σ m v, Σ ½ m v², Σ m e over all particles (in RZ: of the rings, so momentum is axial).
template <Dimension D>
Budget<D> budget_of(const Particles<D>& p) {
  Budget<D> b;
  for (std::size_t i = 0; i < p.size(); ++i) {
    b.mass += p.m[i];
    b.momentum += p.m[i] * p.v[i];
    b.kinetic += 0.5 * p.m[i] * p.v[i].squaredNorm();
    b.internal += p.m[i] * p.e[i];
  }
  return b;
}

//! |now - then| / scale, with scale = max(|then|, floor) so that zero totals stay meaningful.
inline double relative_change(double then, double now, double floor = 1e-300) {
  return std::abs(now - then) / std::max(std::abs(then), floor);
}

}  // namespace hvsph

#pragma once
#include <cmath>
#include <cstddef>

#include "hvsph/concepts.hpp"
#include "hvsph/detail/checks.hpp"
#include "hvsph/detail/openmp.hpp"
#include "hvsph/evaluation/rates.hpp"
#include "hvsph/particles.hpp"

namespace hvsph {

//! A uniform acceleration g on every particle (gravity; LLNL Spheral's ConstantAcceleration):
//! dv/dt += g (held particles keep their velocity all the same: HeldLayers constrains after the
//! effects), with the potential energy -Σ m g·x (zero at x = 0) in the budgets, so that
//! kinetic + internal + potential is conserved. In RZ, g must be axial.
template <Dimension D>
struct ConstantAcceleration {
  using Vector = typename D::Vector;
  Vector g = Vector::Zero();

  static const char* name() { return "constant_acceleration"; }

  void validate() const {
    for (int d = 0; d < D::dims; ++d) {
      detail::require(std::isfinite(g[d]), "ConstantAcceleration", "g[" + std::to_string(d) + "]",
                      "finite", g[d]);
    }
    if constexpr (D::has_axis) {
      detail::require(g[D::radial] == 0.0, "ConstantAcceleration", "g (radial component)",
                      "0 in an axisymmetric geometry", g[D::radial]);
    }
  }

  void add_rates(const Particles<D>& p, Rates<D>& r) const {
    const std::size_t n = p.size();
    HVSPH_PARALLEL_FOR
    for (std::size_t i = 0; i < n; ++i) r.dv[i] += g;
  }

  //! -Σ m g·x: the work gravity has yet to do, so that its sum with the kinetic and internal
  //! energy is conserved.
  double energy(const Particles<D>& p) const {
    double sum = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) sum -= p.m[i] * g.dot(p.x[i]);
    return sum;
  }
};

}  // namespace hvsph

#pragma once
#include <cmath>
#include <cstddef>

#include "hvsph/concepts.hpp"
#include "hvsph/detail/checks.hpp"
#include "hvsph/particles.hpp"

namespace hvsph {

//! A planar wall x[axis] = position, the matter on the side `side` (+1: x[axis] > position,
//! -1: below), that reflects like a mirror (LLNL Spheral's ReflectingBoundary): ghost images of
//! the particles near it, with the normal velocity reversed, give the particles next to it a
//! full kernel (no pressure deficit), and a particle that a stage carries through it is
//! reflected back (its normal velocity reversed: no mass, energy or tangential momentum lost).
//! Walls that meet at a corner each mirror the particles, not each other's images.
template <Dimension D>
struct ReflectingWall {
  using Vector = typename D::Vector;
  static constexpr bool mirrors = true;

  int axis = 0;           //!< the coordinate normal to the wall
  double position = 0.0;  //!< where the wall is along it
  double side = 1.0;      //!< +1 or -1: the side the matter is on

  //! Throws std::invalid_argument naming the first bad parameter.
  void validate() const {
    detail::require(axis >= 0 && axis < D::dims, "ReflectingWall", "axis",
                    "0 .. " + std::to_string(D::dims - 1), axis);
    detail::require(std::isfinite(position), "ReflectingWall", "position", "finite", position);
    detail::require(side == 1.0 || side == -1.0, "ReflectingWall", "side", "+1 or -1", side);
  }

  double distance(const Vector& x) const { return std::abs(x[axis] - position); }
  Vector reflect_point(Vector x) const {
    x[axis] = 2.0 * position - x[axis];
    return x;
  }
  Vector reflect_vector(Vector v) const {
    v[axis] = -v[axis];
    return v;
  }

  void after_stage(Particles<D>& p, std::size_t i) const {
    if (side * (p.x[i][axis] - position) < 0.0) {
      p.x[i] = reflect_point(p.x[i]);
      p.v[i] = reflect_vector(p.v[i]);
    }
  }
};

}  // namespace hvsph

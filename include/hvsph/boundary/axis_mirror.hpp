#pragma once
#include <cmath>
#include <cstddef>

#include "hvsph/concepts.hpp"
#include "hvsph/particles.hpp"

namespace hvsph {

//! The axis r = 0 of an axisymmetric geometry as a mirror (Omang, Børve & Trulsen 2006,
//! J Comput Phys 213, §4): the evaluator keeps ghost images across it of the particles near it,
//! and a particle that a stage carries across it is reflected in it, which keeps r ≥ 0 and
//! changes neither the axial momentum nor the energy. Every solver of a geometry with an axis
//! has it.
template <Dimension D>
requires D::has_axis struct AxisMirror {
  using Vector = typename D::Vector;
  static constexpr bool mirrors = true;

  double distance(const Vector& x) const { return std::abs(x[D::radial]); }
  Vector reflect_point(const Vector& x) const { return D::mirror(x); }
  Vector reflect_vector(const Vector& v) const { return D::mirror(v); }

  void after_stage(Particles<D>& p, std::size_t i) const {
    if (p.x[i][D::radial] < 0.0) {
      p.x[i] = D::mirror(p.x[i]);
      p.v[i] = D::mirror(p.v[i]);
    }
  }
};

}  // namespace hvsph

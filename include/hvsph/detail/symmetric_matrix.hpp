#pragma once
#include <Eigen/Core>

namespace hvsph::detail {

//! A symmetric Dims × Dims matrix stored as its upper triangle, row by row (6 numbers in 3D).
template <int Dims>
using PackedSymmetric = Eigen::Matrix<double, Dims*(Dims + 1) / 2, 1>;

//! The full matrix of a packed symmetric one.
template <int Dims>
Eigen::Matrix<double, Dims, Dims> unpack(const PackedSymmetric<Dims>& s) {
  Eigen::Matrix<double, Dims, Dims> m;
  for (int a = 0, k = 0; a < Dims; ++a) {
    for (int b = a; b < Dims; ++b, ++k) m(a, b) = m(b, a) = s[k];
  }
  return m;
}

//! The symmetric part ½(m + mᵀ) of m, packed.
template <int Dims>
PackedSymmetric<Dims> symmetric_part(const Eigen::Matrix<double, Dims, Dims>& m) {
  PackedSymmetric<Dims> s;
  for (int a = 0, k = 0; a < Dims; ++a) {
    for (int b = a; b < Dims; ++b, ++k) s[k] = 0.5 * (m(a, b) + m(b, a));
  }
  return s;
}

//! The symmetric part of the outer product u ⊗ w, ½(u wᵀ + w uᵀ), packed.
template <int Dims>
PackedSymmetric<Dims> symmetric_outer(const Eigen::Matrix<double, Dims, 1>& u,
                                      const Eigen::Matrix<double, Dims, 1>& w) {
  PackedSymmetric<Dims> s;
  for (int a = 0, k = 0; a < Dims; ++a) {
    for (int b = a; b < Dims; ++b, ++k) s[k] = 0.5 * (u[a] * w[b] + u[b] * w[a]);
  }
  return s;
}

}  // namespace hvsph::detail

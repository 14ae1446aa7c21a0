#pragma once
#include <cstddef>

namespace hvsph::detail {

//! A fixed-size vector of plain doubles with the few operations the pair interactions use. It
//! has no SIMD code of its own (Eigen's fixed-size vectors do), so that in a loop across pairs
//! (`omp simd`) the compiler vectorises across the pairs, each lane one pair. Each operation adds
//! and multiplies in the order of Eigen's for the same size: the results are Eigen's to the bit.
template <int N>
struct LaneVector {
  double c[N];

  static LaneVector Zero() {
    LaneVector z;
    for (int d = 0; d < N; ++d) z.c[d] = 0.0;
    return z;
  }
  double& operator[](int d) { return c[d]; }
  double operator[](int d) const { return c[d]; }
  double dot(const LaneVector& o) const {
    double s = c[0] * o.c[0];
    for (int d = 1; d < N; ++d) s += c[d] * o.c[d];
    return s;
  }
  double squaredNorm() const { return dot(*this); }
  LaneVector& operator+=(const LaneVector& o) {
    for (int d = 0; d < N; ++d) c[d] += o.c[d];
    return *this;
  }
  friend LaneVector operator+(LaneVector a, const LaneVector& b) { return a += b; }
  friend LaneVector operator-(const LaneVector& a, const LaneVector& b) {
    LaneVector r;
    for (int d = 0; d < N; ++d) r.c[d] = a.c[d] - b.c[d];
    return r;
  }
  friend LaneVector operator-(const LaneVector& a) {
    LaneVector r;
    for (int d = 0; d < N; ++d) r.c[d] = -a.c[d];
    return r;
  }
  friend LaneVector operator*(double s, const LaneVector& a) {
    LaneVector r;
    for (int d = 0; d < N; ++d) r.c[d] = s * a.c[d];
    return r;
  }
  friend LaneVector operator*(const LaneVector& a, double s) {
    LaneVector r;
    for (int d = 0; d < N; ++d) r.c[d] = a.c[d] * s;
    return r;
  }
};

//! Geometry D with LaneVector for its vectors: the dimension a pair interaction is instantiated
//! for inside a loop across pairs. Only the interactions' arithmetic runs on it; the geometry's
//! own functions are declared for the Dimension concept and never defined.
template <class D>
struct LaneDimension : D {
  using Vector = LaneVector<D::dims>;
  static double kernel_mass(double m, const Vector& x);
  static double volume(double m, double rho, const Vector& x);
};

}  // namespace hvsph::detail

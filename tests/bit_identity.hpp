#pragma once
// Comparing two runs bit for bit (test_determinism.cpp, mpi/test_mpi_domain.cpp), or two
// evaluations of the same expressions in two places of the code (test_pair.cpp,
// test_symmetric_pass.cpp, test_lane_pass.cpp).
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include <hvsph/particles.hpp>

//! Whether a and b are the same bits.
inline bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

//! Whether the compiler may contract a·b + c into one FMA (`-march=native` on a CPU with FMA:
//! the native preset). It then contracts the same expressions differently where they are inlined
//! into different code, so two places that compute them agree to round-off, not to the bit.
inline constexpr bool contracts_fma =
#if defined(__FMA__)
    true;
#else
    false;
#endif

//! The same expressions evaluated in two places agree: equal, or where the build contracts FMAs,
//! within `relative` (1e-13 unless given) of `scale` (unless given, the larger of |a| and |b|).
inline bool same_up_to_contraction(double a, double b, double scale = -1.0,
                                   double relative = 1e-13) {
  if (!contracts_fma) return a == b;
  if (scale < 0.0) scale = std::max(std::abs(a), std::abs(b));
  return std::abs(a - b) <= relative * scale;
}

//! Index of the first particle where x, v, rho, e, h or id differ in a bit, or a.size().
template <class D>
std::size_t first_difference(const hvsph::Particles<D>& a, const hvsph::Particles<D>& b) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    bool same = same_bits(a.rho[i], b.rho[i]) && same_bits(a.e[i], b.e[i]) &&
                same_bits(a.h[i], b.h[i]) && a.id[i] == b.id[i];
    for (int d = 0; d < D::dims; ++d) {
      same = same && same_bits(a.x[i][d], b.x[i][d]) && same_bits(a.v[i][d], b.v[i][d]);
    }
    if (!same) return i;
  }
  return a.size();
}

#pragma once
#include <bit>
#include <cstddef>
#include <cstdint>

#include "hvsph/detail/openmp.hpp"

namespace hvsph::detail {

//! A 64-bit fingerprint of everything an evaluation reads from the particles (every bit of x,
//! v, m, ρ, e, material and held, with the index): per particle a multiply-xor chain over its
//! words, finished by splitmix64's mixer (Steele, Lea & Flood 2014, OOPSLA, Fig. 1), and the sum
//! over particles, so the parallel sum's order does not matter. A debug check only (Leapfrog).
template <class P>
std::uint64_t fingerprint(const P& p) {
  constexpr std::uint64_t odd = 0x9e3779b97f4a7c15u;
  const auto mix = [](std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
    return z ^ (z >> 31);
  };
  const auto word = [](double v) { return std::bit_cast<std::uint64_t>(v); };
  const std::size_t n = p.size();
  std::uint64_t sum = mix(n);
  HVSPH_PRAGMA(omp parallel for schedule(static) reduction(+ : sum) HVSPH_TEAM)
  for (std::size_t i = 0; i < n; ++i) {
    std::uint64_t h = (i + 1) * odd;
    for (int d = 0; d < p.x[i].size(); ++d) {
      h = (h ^ word(p.x[i][d])) * odd;
      h = (h ^ word(p.v[i][d])) * odd;
    }
    h = (h ^ word(p.m[i])) * odd;
    h = (h ^ word(p.rho[i])) * odd;
    h = (h ^ word(p.e[i])) * odd;
    h = (h ^ (std::uint64_t{p.material[i]} << 8 | p.held[i])) * odd;
    sum += mix(h);
  }
  return sum;
}

}  // namespace hvsph::detail

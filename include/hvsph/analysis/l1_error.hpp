#pragma once
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <span>
#include <string>
#include <vector>

#include "hvsph/detail/checks.hpp"

namespace hvsph {

//! ∫_a^b |q - q_exact| dx of particle values q_i at x_i, each particle standing for its 1D
//! Voronoi cell (midpoints to its neighbours) clipped to [a, b]; 0 when b ≤ a. Throws
//! std::invalid_argument unless x and q have one value per particle, a and b are finite and
//! every x_i is finite ("l1_integral: x[3] must be finite, got nan").
template <class Exact>
double l1_integral(std::span<const double> x, std::span<const double> q, double a, double b,
                   Exact&& q_exact) {
  const char* where = "l1_integral";
  detail::require(q.size() == x.size(), where, "q.size()",
                  "== x.size() = " + std::to_string(x.size()), q.size());
  detail::require(std::isfinite(a), where, "a", "finite", a);
  detail::require(std::isfinite(b), where, "b", "finite", b);
  const auto bad = std::find_if(x.begin(), x.end(), [](double v) { return !std::isfinite(v); });
  if (bad != x.end()) {
    const auto i = static_cast<std::size_t>(bad - x.begin());
    detail::require(false, where, "x[" + std::to_string(i) + "]", "finite", *bad);
  }
  std::vector<std::size_t> order(x.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return x[i] < x[j]; });
  double sum = 0.0;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const std::size_t i = order[k];
    const double lo =
        k == 0 ? -std::numeric_limits<double>::infinity() : 0.5 * (x[order[k - 1]] + x[i]);
    const double hi = k + 1 == order.size() ? std::numeric_limits<double>::infinity()
                                            : 0.5 * (x[i] + x[order[k + 1]]);
    const double width = std::min(hi, b) - std::max(lo, a);
    if (width > 0.0) sum += width * std::abs(q[i] - q_exact(x[i]));
  }
  return sum;
}

//! L1 error (1/(B - A)) ∫_A^B |q - q_exact| dx, as l1_integral; throws as l1_integral, and
//! unless A < B ("l1_error: b must be finite and > a = 1, got 0").
template <class Exact>
double l1_error(std::span<const double> x, std::span<const double> q, double a, double b,
                Exact&& q_exact) {
  detail::require(std::isfinite(a), "l1_error", "a", "finite", a);
  detail::require(std::isfinite(b) && b > a, "l1_error", "b",
                  "finite and > a = " + detail::to_text(a), b);
  return l1_integral(x, q, a, b, q_exact) / (b - a);
}

}  // namespace hvsph

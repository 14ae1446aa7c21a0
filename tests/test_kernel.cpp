// Tests for hvsph::CubicBSpline (seed eq. 17; Monaghan & Lattanzio 1985): normalisation in
// 1, 2 and 3 dimensions, the analytic slope against finite differences of the value, sign,
// monotonicity, compact support and smoothness at the joint q = 1.
#include <doctest/doctest.h>

#include <hvsph/concepts.hpp>
#include <hvsph/dimension/cartesian.hpp>
#include <hvsph/kernel/cubic_bspline.hpp>

#include <array>
#include <cmath>
#include <numbers>

#include "unity_namespace.hpp"

namespace HVSPH_UNITY_ID {

using hvsph::CubicBSpline;

namespace {

static_assert(hvsph::Kernel<CubicBSpline, hvsph::Line>);

//! Measure of a spherical shell of radius r in `Dims` dimensions: 2 (two points), 2πr, 4πr².
template <int Dims>
double shell(double r) {
  if constexpr (Dims == 1)
    return 2.0;
  else if constexpr (Dims == 2)
    return 2.0 * std::numbers::pi * r;
  else
    return 4.0 * std::numbers::pi * r * r;
}

//! ∫_0^{2h} W(r) shell(r) dr by composite 5-point Gauss-Legendre on `panels` equal panels.
//! With an even panel count the joint r = h is a panel edge, so each panel integrates a
//! polynomial of degree ≤ 5 and the rule (exact to degree 9) leaves only round-off.
template <int Dims>
double integral_of_kernel(double h, int panels) {
  constexpr std::array<double, 5> node{0.0, -0.5384693101056831, 0.5384693101056831,
                                       -0.9061798459386640, 0.9061798459386640};
  constexpr std::array<double, 5> weight{0.5688888888888889, 0.4786286704993665, 0.4786286704993665,
                                         0.2369268850561891, 0.2369268850561891};
  const double support = CubicBSpline::support * h;
  const double width = support / panels;
  double sum = 0.0;
  for (int k = 0; k < panels; ++k) {
    const double mid = (k + 0.5) * width;
    for (std::size_t n = 0; n < node.size(); ++n) {
      const double r = mid + 0.5 * width * node[n];
      sum += 0.5 * width * weight[n] * CubicBSpline::value<Dims>(r / h, h) * shell<Dims>(r);
    }
  }
  return sum;
}

//! Same integral by the composite midpoint rule: an independent check that does not rely on
//! the polynomial exactness of Gauss-Legendre. Its error is O(width²): with 2·10⁵ panels
//! the relative error is ~(1e-5)²·W''/W ≈ 1e-10 at most.
template <int Dims>
double midpoint_integral_of_kernel(double h, int panels) {
  const double support = CubicBSpline::support * h;
  const double width = support / panels;
  double sum = 0.0;
  for (int k = 0; k < panels; ++k) {
    const double r = (k + 0.5) * width;
    sum += width * CubicBSpline::value<Dims>(r / h, h) * shell<Dims>(r);
  }
  return sum;
}

template <int Dims>
void check_normalisation() {
  for (const double h : {1e-3, 0.05, 0.37, 1.0, 2.5, 40.0}) {
    CAPTURE(Dims);
    CAPTURE(h);
    // Gauss-Legendre: exact up to round-off (~1e-15); 1e-10 is the brief's bar.
    CHECK(std::abs(integral_of_kernel<Dims>(h, 16) - 1.0) <= 1e-10);
    CHECK(std::abs(integral_of_kernel<Dims>(h, 64) - 1.0) <= 1e-10);
    // Midpoint: O(width²) truncation, see above; 1e-9 leaves a factor ~10 margin.
    CHECK(std::abs(midpoint_integral_of_kernel<Dims>(h, 200000) - 1.0) <= 1e-9);
  }
}

//! dW/dr by central differences of W with step δ = 1e-5 h. Truncation δ²/6·|W'''| ≲ 1e-10·W/h
//! (W''' ≤ 4.5σ/h³ and the joints at q = 1, 2 are C²), round-off ε·W/δ ≈ 1e-11·σ/h.
template <int Dims>
double fd_gradient(double q, double h) {
  const double delta = 1e-5 * h;
  const double r = q * h;
  return (CubicBSpline::value<Dims>((r + delta) / h, h) -
          CubicBSpline::value<Dims>((r - delta) / h, h)) /
         (2.0 * delta);
}

template <int Dims>
void check_gradient_against_fd() {
  for (const double h : {0.02, 0.5, 1.0, 3.0}) {
    // q from 0.05 to 1.95 (|W'| ≥ 1.9e-3 σ/h there, so the absolute FD error above is ≤ 1e-8
    // of it); 1e-6 relative is then a safe bar.
    for (int k = 0; k <= 190; ++k) {
      const double q = 0.05 + 0.01 * k;
      CAPTURE(Dims);
      CAPTURE(h);
      CAPTURE(q);
      const double g = CubicBSpline::gradient<Dims>(q, h);
      const double fd = fd_gradient<Dims>(q, h);
      CHECK(std::abs(fd - g) <= 1e-6 * std::abs(g));
    }
  }
}

template <int Dims>
void check_shape() {
  const double h = 0.7;
  const double sigma = CubicBSpline::norm<Dims>(h);
  double previous = CubicBSpline::value<Dims>(0.0, h);
  CHECK(previous > 0.0);
  // slope vanishes at the centre (W is a smooth even function of r)
  CHECK(CubicBSpline::gradient<Dims>(0.0, h) == 0.0);
  for (int k = 1; k <= 4000; ++k) {
    const double q = 2.0 * k / 4000.0 * 1.1;  // up to q = 2.2, past the support
    const double w = CubicBSpline::value<Dims>(q, h);
    const double g = CubicBSpline::gradient<Dims>(q, h);
    CAPTURE(q);
    CHECK(w >= 0.0);
    CHECK(g <= 0.0);
    CHECK(w <= previous);  // W non-increasing in r
    if (q >= 2.0) {
      CHECK(w == 0.0);
      CHECK(g == 0.0);
    } else {
      CHECK(w > 0.0);
    }
    previous = w;
  }
  // Compact support: W and W' go to 0 continuously as q → 2⁻ (W ~ (2-q)³, W' ~ (2-q)²).
  const double eps = 1e-6;
  CHECK(CubicBSpline::value<Dims>(2.0 - eps, h) <= sigma * eps * eps);
  CHECK(std::abs(CubicBSpline::gradient<Dims>(2.0 - eps, h)) <= sigma / h * eps);
  CHECK(CubicBSpline::value<Dims>(2.0, h) == 0.0);
  CHECK(CubicBSpline::value<Dims>(1e6, h) == 0.0);

  // Continuity of value and slope at the joint q = 1: both sides approach the same limit
  // within |W'|·ε resp. |W''|·ε (|W'| ≤ 0.75σ/h, |W''| ≤ 3σ/h² near q = 1; factor 2 margin).
  const double below = 1.0 - 1e-9, above = 1.0 + 1e-9;
  CHECK(std::abs(CubicBSpline::value<Dims>(below, h) - CubicBSpline::value<Dims>(above, h)) <=
        2.0 * 2e-9 * 0.75 * sigma);
  CHECK(std::abs(CubicBSpline::gradient<Dims>(below, h) - CubicBSpline::gradient<Dims>(above, h)) <=
        2.0 * 2e-9 * 3.0 * sigma / h);
  // The exact value at the joint from the two pieces: inner 1 - 1.5 + 0.75 = 0.25 = outer 0.25·1³.
  CHECK(std::abs(CubicBSpline::value<Dims>(1.0, h) - 0.25 * sigma) <= 1e-15 * sigma);
  // Slope at the joint: inner -3 + 2.25 = -0.75 = outer -0.75·1².
  CHECK(std::abs(CubicBSpline::gradient<Dims>(1.0, h) + 0.75 * sigma / h) <= 1e-15 * sigma / h);
}

//! W(q, h) = σ(h) f(q) with σ ∝ h^-d: value and slope scale as h^-d and h^-(d+1).
template <int Dims>
void check_scaling() {
  for (const double q : {0.0, 0.3, 0.99, 1.0, 1.5, 1.999}) {
    const double w1 = CubicBSpline::value<Dims>(q, 1.0);
    const double w2 = CubicBSpline::value<Dims>(q, 2.0);
    const double g1 = CubicBSpline::gradient<Dims>(q, 1.0);
    const double g2 = CubicBSpline::gradient<Dims>(q, 2.0);
    CAPTURE(q);
    CHECK(std::abs(w2 * std::pow(2.0, Dims) - w1) <= 1e-14 * std::abs(w1));
    CHECK(std::abs(g2 * std::pow(2.0, Dims + 1) - g1) <= 1e-14 * std::abs(g1));
  }
}

}  // namespace

TEST_CASE("CubicBSpline: support radius is 2h") { CHECK(CubicBSpline::support == 2.0); }

TEST_CASE("CubicBSpline: integral of W over space is 1 in 1, 2 and 3 dimensions") {
  check_normalisation<1>();
  check_normalisation<2>();
  check_normalisation<3>();
}

TEST_CASE("CubicBSpline: gradient matches central differences of the value") {
  check_gradient_against_fd<1>();
  check_gradient_against_fd<2>();
  check_gradient_against_fd<3>();
}

TEST_CASE("CubicBSpline: W >= 0, dW/dr <= 0, compact support, smooth joint at q = 1") {
  check_shape<1>();
  check_shape<2>();
  check_shape<3>();
}

TEST_CASE("CubicBSpline: value and slope scale as h^-d and h^-(d+1)") {
  check_scaling<1>();
  check_scaling<2>();
  check_scaling<3>();
}

TEST_CASE("CubicBSpline: 1D lattice sum of W is 1 (partition of unity on a regular lattice)") {
  // Σ_k Δx W(x - kΔx) for the cubic B-spline with h = Δx is exactly 1 for every x (a B-spline
  // partition of unity); for other h/Δx ratios ≥ 1 it is 1 to within a few 1e-3 (Price 2012).
  // Here only the exact case is asserted, to round-off.
  const double dx = 0.1;
  const double h = dx;
  for (const double shift : {0.0, 0.013, 0.05, 0.077}) {
    double sum = 0.0;
    for (int k = -30; k <= 30; ++k) {
      const double r = std::abs(shift - k * dx);
      sum += dx * CubicBSpline::value<1>(r / h, h);
    }
    CAPTURE(shift);
    CHECK(std::abs(sum - 1.0) <= 1e-13);
  }
}

}  // namespace HVSPH_UNITY_ID

// The same solver in 1D, 2D planar and 3D: on a jittered lattice with random velocities and
// energies, the semi-discrete rates conserve momentum and total energy to round-off for every
// interaction, and a uniform state at rest stays at rest (zero rates inside the lattice).
#include <doctest/doctest.h>

#include <hvsph/hvsph.hpp>

#include "jittered_lattice.hpp"

#include <cmath>

#include "unity_namespace.hpp"

namespace HVSPH_UNITY_ID {

namespace {

using test_support::lattice;

template <class D, class I>
void check_conservation(int cells) {
  hvsph::Solver<D, hvsph::CubicBSpline, I, hvsph::IdealGas> solver(lattice<D>(cells, 0.2, 0.5, 7),
                                                                   {hvsph::IdealGas(1.4)});
  const auto& rates = solver.evaluate_rates();
  const auto& p = solver.particles();
  typename D::Vector momentum = D::Vector::Zero();
  double momentum_scale = 0.0, energy = 0.0, energy_scale = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    momentum += p.m[i] * rates.dv[i];
    momentum_scale += p.m[i] * rates.dv[i].norm();
    const double power = p.m[i] * (p.v[i].dot(rates.dv[i]) + rates.de[i]);
    energy += power;
    energy_scale += p.m[i] * (std::abs(p.v[i].dot(rates.dv[i])) + std::abs(rates.de[i]));
  }
  CHECK(solver.pair_count() > 0);
  CHECK(momentum.norm() <= 1e-12 * momentum_scale);
  CHECK(std::abs(energy) <= 1e-12 * energy_scale);
}

//! A uniform gas at rest on a perfect lattice: the particles far from the edges feel no force
//! and see no density or energy change (zeroth-order consistency of the sums).
template <class D, class I>
void check_uniform_rest(int cells) {
  hvsph::Solver<D, hvsph::CubicBSpline, I, hvsph::IdealGas> solver(lattice<D>(cells, 0.0, 0.0, 1),
                                                                   {hvsph::IdealGas(1.4)});
  const auto& rates = solver.evaluate_rates();
  const auto& p = solver.particles();
  const double pressure = solver.pressure(0), scale = pressure / (p.rho[0] * (1.0 / cells));
  int interior = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    bool inside = true;
    for (int d = 0; d < D::dims; ++d) inside = inside && std::abs(p.x[i][d] - 0.5) < 0.2;
    if (!inside) continue;
    ++interior;
    CHECK(rates.dv[i].norm() <= 1e-10 * scale);
    CHECK(std::abs(rates.drho[i]) <= 1e-12);
    CHECK(std::abs(rates.de[i]) <= 1e-12);
  }
  CHECK(interior > 0);
}

}  // namespace

TEST_CASE_TEMPLATE("rates conserve momentum and energy in 1D, 2D and 3D", I, hvsph::Standard<>,
                   hvsph::Riemann, hvsph::RiemannKinematic, hvsph::Riemann2) {
  check_conservation<hvsph::Line, I>(60);
  check_conservation<hvsph::Plane, I>(14);
  check_conservation<hvsph::Space, I>(7);
}

TEST_CASE_TEMPLATE("a uniform gas at rest stays at rest in 1D, 2D and 3D", I, hvsph::Standard<>,
                   hvsph::Riemann, hvsph::Riemann2) {
  check_uniform_rest<hvsph::Line, I>(40);
  check_uniform_rest<hvsph::Plane, I>(20);
  check_uniform_rest<hvsph::Space, I>(12);
}

}  // namespace HVSPH_UNITY_ID

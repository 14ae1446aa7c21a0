#pragma once
// A jittered lattice with random velocities, densities and energies, shared by the solver tests
// (test_solver_dimensions.cpp, test_symmetric_pass.cpp).
#include <hvsph/particles.hpp>

#include <cmath>
#include <cstdint>
#include <random>

namespace test_support {

//! A cube of side `cells` lattice points with spacing dx, jittered by `jitter`·dx.
template <class D>
hvsph::Particles<D> lattice(int cells, double jitter, double velocity, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double dx = 1.0 / cells;
  hvsph::Particles<D> p;
  int total = 1;
  for (int d = 0; d < D::dims; ++d) total *= cells;
  for (int k = 0; k < total; ++k) {
    typename D::Vector x, v;
    int rest = k;
    for (int d = 0; d < D::dims; ++d) {
      x[d] = (rest % cells + 0.5 + jitter * u(rng)) * dx;
      v[d] = velocity * u(rng);
      rest /= cells;
    }
    const double rho = 1.0 + 0.2 * jitter * u(rng);
    p.add(x, v, std::pow(dx, D::dims), rho, 2.0 + jitter * u(rng));
  }
  return p;
}

}  // namespace test_support

// The axisymmetric (z, r) geometry: the rates conserve axial momentum and total energy to
// round-off; a uniform state is in exact equilibrium down to the axis, where mirror ghosts
// complete the kernel sums; a homologous flow v = a x has ∇·v = 3a (the hoop term); a flow that
// converges on the axis never carries a particle across it; over a collision of two gas
// cylinders, mass is exact and axial momentum and total energy are kept. The gases' compatible
// flux (variational hoop terms, docs/physics.md §7): the same conservation, each ring's entropy
// production >= 0, and its equilibrium at rest, balanced but beside the axis.
#include <doctest/doctest.h>

#include <hvsph/hvsph.hpp>
#include <hvsph/dimension/axisymmetric.hpp>

#include <cmath>
#include <numbers>
#include <random>

#include "unity_namespace.hpp"

namespace HVSPH_UNITY_ID {

namespace {

using hvsph::Axisymmetric;
using hvsph::Plane;

constexpr double spacing = 0.1;
constexpr double density = 1.0;
constexpr double energy = 2.5;  // p = 1 for γ = 1.4

//! Rings at the cell centres of a (z, r) lattice, nz × nr cells, velocity field v(x).
template <class VelocityField>
hvsph::Particles<Axisymmetric> ring_lattice(int nz, int nr, VelocityField velocity) {
  hvsph::Particles<Axisymmetric> p;
  for (int k = 0; k < nz; ++k) {
    for (int l = 0; l < nr; ++l) {
      const Axisymmetric::Vector x{(k + 0.5) * spacing, (l + 0.5) * spacing};
      p.add(x, velocity(x), Axisymmetric::ring_mass(density, x[1], spacing * spacing), density,
            energy);
    }
  }
  return p;
}

template <class D, class I>
using GasSolver = hvsph::Solver<D, hvsph::CubicBSpline, I, hvsph::IdealGas>;

//! The compatible flux with the mass-weighted continuity (no sum): its dρ/dt is the rate whose
//! reversible work the energy equation carries, ring by ring.
using RiemannMass = hvsph::RiemannContact<hvsph::PiecewiseConstant, hvsph::MassContinuity,
                                          hvsph::AcousticContactPressure, hvsph::TwoShockSolver,
                                          hvsph::CompatibleEnergyFlux>;

//! Interior rings (away from the z ends and the outer radius, every row down to the axis) of a
//! lattice with v = a x, where ∇·v = ∂v_z/∂z + ∂v_r/∂r + v_r/r = 3a: dρ/dt = -3aρ, with the
//! lattice sums' discrete moment error (about 1 %), and de/dt = -(p/ρ) 3a.
template <class I>
void check_homologous_divergence(double a) {
  const auto field = [a](const Eigen::Vector2d& x) { return Eigen::Vector2d(a * x[0], a * x[1]); };
  const int nz = 24, nr = 14;
  GasSolver<Axisymmetric, I> rz(ring_lattice(nz, nr, field), {hvsph::IdealGas(1.4)});
  const auto& rates = rz.evaluate_rates();
  const auto& p = rz.particles();
  int checked = 0, at_axis = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double z = p.x[i][0], r = p.x[i][1];
    if (z < 6 * spacing || z > (nz - 6) * spacing || r > (nr - 6) * spacing) continue;
    CHECK(rates.drho[i] == doctest::Approx(-3.0 * a * density).epsilon(0.02));
    // de/dt = -(p/ρ)∇·v. In the row next to the axis the energy-conserving pair weights leave a
    // consistency error of 7-9 % (docs/validation.md, "RZ"); elsewhere it is the lattice's 1 %.
    const double energy_tolerance = r < spacing ? 0.10 : 0.02;
    CHECK(rates.de[i] ==
          doctest::Approx(-3.0 * a * rz.pressure(i) / density).epsilon(energy_tolerance));
    ++checked;
    if (r < spacing) ++at_axis;
  }
  CHECK(checked > 20);
  CHECK(at_axis > 5);
}

//! Rings on a jittered lattice with random velocities and energies, down to the axis.
hvsph::Particles<Axisymmetric> jittered_rings() {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  hvsph::Particles<Axisymmetric> p;
  for (int k = 0; k < 16; ++k) {
    for (int l = 0; l < 10; ++l) {
      const Axisymmetric::Vector x{(k + 0.5 + 0.2 * u(rng)) * spacing,
                                   (l + 0.5 + 0.2 * u(rng)) * spacing};
      const double rho = density * (1.0 + 0.1 * u(rng));
      p.add(x, {0.5 * u(rng), 0.5 * u(rng)}, Axisymmetric::ring_mass(rho, x[1], spacing * spacing),
            rho, energy * (1.0 + 0.2 * u(rng)));
    }
  }
  return p;
}

//! The semi-discrete rates of jittered_rings conserve axial momentum Σ m dv_z/dt and total
//! energy Σ m (v·dv/dt + de/dt) to round-off.
template <class I>
void check_rz_conservation() {
  GasSolver<Axisymmetric, I> solver(jittered_rings(), {hvsph::IdealGas(1.4)});
  const auto& rates = solver.evaluate_rates();
  const auto& q = solver.particles();
  double momentum = 0.0, momentum_scale = 0.0, power = 0.0, power_scale = 0.0;
  for (std::size_t i = 0; i < q.size(); ++i) {
    momentum += q.m[i] * rates.dv[i][0];
    momentum_scale += q.m[i] * std::abs(rates.dv[i][0]);
    power += q.m[i] * (q.v[i].dot(rates.dv[i]) + rates.de[i]);
    power_scale += q.m[i] * (std::abs(q.v[i].dot(rates.dv[i])) + std::abs(rates.de[i]));
  }
  CHECK(std::abs(momentum) <= 1e-12 * momentum_scale);
  CHECK(std::abs(power) <= 1e-12 * power_scale);
}

}  // namespace

TEST_CASE_TEMPLATE("RZ: the rates conserve axial momentum and total energy to round-off", I,
                   hvsph::Standard<>, hvsph::Riemann, hvsph::Riemann2, hvsph::RiemannSum,
                   hvsph::Riemann2Sum, hvsph::RiemannHybridNoCohesion, RiemannMass) {
  check_rz_conservation<I>();
}

TEST_CASE_TEMPLATE("RZ: a homologous flow v = a x has dρ/dt = -3aρ, at the axis too", I,
                   hvsph::Standard<>, hvsph::Riemann, hvsph::Riemann2, RiemannMass) {
  check_homologous_divergence<I>(0.3);
}

// The compatible flux in RZ (docs/physics.md §7): each ring's energy rate is the reversible work
// (p/ρ²) dρ/dt of its continuity, whose hoop part is the derivative of the ring density's sum,
// plus the contact solver's dissipation, which is ≥ 0 ring by ring.
TEST_CASE("RZ: the compatible flux's entropy production is >= 0 ring by ring") {
  GasSolver<Axisymmetric, RiemannMass> solver(jittered_rings(), {hvsph::IdealGas(1.4)});
  const auto& rates = solver.evaluate_rates();
  const auto& p = solver.particles();
  int dissipating = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double work = solver.pressure(i) / (p.rho[i] * p.rho[i]);
    const double entropy = rates.de[i] - work * rates.drho[i];
    const double scale = std::abs(rates.de[i]) + std::abs(work * rates.drho[i]);
    CAPTURE(i);
    CHECK(entropy >= -1e-12 * scale);
    dissipating += entropy > 1e-6 * scale;
  }
  CHECK(dissipating > 20);  // not vacuous
}

TEST_CASE("RZ: a uniform gas at rest is in exact equilibrium down to the axis") {
  const auto rest = [](const Eigen::Vector2d&) { return Eigen::Vector2d::Zero().eval(); };
  GasSolver<Axisymmetric, hvsph::Riemann> solver(ring_lattice(20, 12, rest),
                                                 {hvsph::IdealGas(1.4)});
  const auto& rates = solver.evaluate_rates();
  const auto& p = solver.particles();
  int interior = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.x[i][0] < 5 * spacing || p.x[i][0] > 15 * spacing || p.x[i][1] > 7 * spacing) continue;
    ++interior;
    CHECK(rates.dv[i].norm() <= 1e-10 / spacing);
    CHECK(std::abs(rates.drho[i]) <= 1e-12);
    CHECK(std::abs(rates.de[i]) <= 1e-12);
  }
  CHECK(interior >= 50);
}

TEST_CASE_TEMPLATE("RZ: a flow converging on the axis never carries a particle across it", I,
                   hvsph::Standard<>, hvsph::Riemann) {
  // Cylindrical Noh-like implosion (Noh 1987): v_r = -1 toward the axis, cold gas.
  const auto inward = [](const Eigen::Vector2d&) { return Eigen::Vector2d(0.0, -1.0); };
  auto rings = ring_lattice(12, 16, inward);
  for (auto& e : rings.e) e = 1e-6;
  GasSolver<Axisymmetric, I> solver(std::move(rings), {hvsph::IdealGas(5.0 / 3.0)});
  const auto initial = solver.budget();
  solver.run_until(0.6);
  const auto& p = solver.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    REQUIRE(p.x[i][1] >= 0.0);
    REQUIRE(p.rho[i] > 0.0);
    REQUIRE(std::isfinite(p.e[i]));
  }
  CHECK(solver.budget().mass == doctest::Approx(initial.mass).epsilon(1e-14));
}

TEST_CASE_TEMPLATE("RZ: mass exact, axial momentum and energy kept in a collision of two rings", I,
                   hvsph::Standard<>, hvsph::Riemann, hvsph::Riemann2) {
  // Two gas cylinders (z < 1 moving +z, z > 1 at rest) on the axis, like a projectile on a plate.
  const auto field = [](const Eigen::Vector2d& x) {
    return Eigen::Vector2d(x[0] < 1.0 ? 1.0 : 0.0, 0.0);
  };
  GasSolver<Axisymmetric, I> solver(ring_lattice(20, 8, field), {hvsph::IdealGas(1.4)});
  const auto initial = solver.budget();
  solver.run_until(0.3);
  const auto final = solver.budget();
  const double momentum_change =
      std::abs(final.momentum[0] - initial.momentum[0]) / std::abs(initial.momentum[0]);
  const double energy_change = hvsph::relative_change(initial.total_energy(), final.total_energy());
  MESSAGE("steps " << solver.steps() << ", axial momentum change " << momentum_change
                   << ", energy change " << energy_change);
  CHECK(final.mass == doctest::Approx(initial.mass).epsilon(1e-14));
  CHECK(momentum_change <= 1e-3);
  CHECK(energy_change <= 1e-3);
}

// The compatible flux's hoop force is the variational one, which keeps energy and each ring's
// entropy exact but balances the pair sums only to the lattice's discretisation error: at rest in
// a uniform gas (p = ρ = 1, Δ = 0.1), the rings of the first row beside the axis are pushed out
// at 1.95 p/(ρΔ), the second row at 0.026 p/(ρΔ), the rest at ≤ 0.004 p/(ρΔ) (the seed's flux:
// exactly 0, above). Asserted as measured.
TEST_CASE("RZ: the compatible flux at rest in a uniform gas: balanced but beside the axis") {
  const auto rest = [](const Eigen::Vector2d&) { return Eigen::Vector2d::Zero().eval(); };
  GasSolver<Axisymmetric, hvsph::RiemannSum> solver(ring_lattice(20, 12, rest),
                                                    {hvsph::IdealGas(1.4)});
  const auto& rates = solver.evaluate_rates();
  const auto& p = solver.particles();
  const double scale = 1.0 / (density * spacing);  // p/(ρΔ), p = 1
  int rows[3] = {0, 0, 0};
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.x[i][0] < 5 * spacing || p.x[i][0] > 15 * spacing || p.x[i][1] > 7 * spacing) continue;
    CHECK(std::abs(rates.dv[i][0]) <= 1e-12 * scale);  // no axial force
    const double radial = rates.dv[i][1] / scale;
    if (p.x[i][1] < spacing) {
      CHECK(radial == doctest::Approx(1.95).epsilon(0.02));
      ++rows[0];
    } else if (p.x[i][1] < 2 * spacing) {
      CHECK(std::abs(radial) <= 0.03);
      ++rows[1];
    } else {
      CHECK(std::abs(radial) <= 0.004);
      ++rows[2];
    }
  }
  CHECK(rows[0] >= 10);
  CHECK(rows[2] >= 50);
}

}  // namespace HVSPH_UNITY_ID

// ctest-labels: unit acceptance
// The density updates of issue 18 (interaction/density_update.hpp, evaluation/density_sum.hpp):
// the lattice sum that the summation density divides by, a lattice at rest summed to exactly
// its set-up density, the hybrid density's choice of the particles it sums (each material on its
// own) and its floor, and a ball of gas (3D) and a cylinder (RZ) expanding freely into vacuum,
// which the seed's continuity takes below zero and the summation density carries to t = 1.2
// (acceptance runs of 2 s: labelled so that the sanitizer workflow, which runs the stress suites'
// summation-density cases, does not run them again at ten times the cost).
#include <doctest/doctest.h>

#include <hvsph/dimension/axisymmetric.hpp>
#include <hvsph/dimension/cartesian.hpp>
#include <hvsph/eos/ideal_gas.hpp>
#include <hvsph/eos/mie_gruneisen.hpp>
#include <hvsph/evaluation/density_sum.hpp>
#include <hvsph/interaction/riemann_contact.hpp>
#include <hvsph/kernel/cubic_bspline.hpp>
#include <hvsph/material/library.hpp>
#include <hvsph/solver.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#ifdef _OPENMP
#include <omp.h>

#include "unity_namespace.hpp"

namespace HVSPH_UNITY_ID {
#endif

using hvsph::CubicBSpline;
using hvsph::Space;

namespace {

//! A box of n³ particles of spacing Δ at rest, material `material` where x < split (else 1).
hvsph::Particles<Space> box(int n, double spacing, double rho, double e, double split = 1e300) {
  hvsph::Particles<Space> p;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      for (int k = 0; k < n; ++k) {
        const Space::Vector x{(i + 0.5) * spacing, (j + 0.5) * spacing, (k + 0.5) * spacing};
        p.add(x, Space::Vector::Zero(), rho * spacing * spacing * spacing, rho, e,
              x[0] < split ? 0 : 1);
      }
    }
  }
  return p;
}

//! Whether x lies at least `depth` inside the box [0, n Δ]³.
bool interior(const Space::Vector& x, int n, double spacing, double depth) {
  for (int d = 0; d < 3; ++d) {
    if (x[d] < depth || x[d] > n * spacing - depth) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("lattice_kernel_sum: S(η) of the cubic B-spline, independent of Δ, near 1") {
  // Σ_k W(|k|Δ, ηΔ) Δ^d: the kernel's normalisation on the lattice; 1 in the continuum limit
  for (const double eta : {1.2, 1.3, 1.45}) {
    CAPTURE(eta);
    const double s1 = hvsph::lattice_kernel_sum<CubicBSpline, 1>(eta);
    const double s2 = hvsph::lattice_kernel_sum<CubicBSpline, 2>(eta);
    const double s3 = hvsph::lattice_kernel_sum<CubicBSpline, 3>(eta);
    CHECK(std::abs(s1 - 1.0) < 5e-3);  // 1.00180, 1.00347, 1.00447 (docs/physics.md §6)
    CHECK(std::abs(s2 - 1.0) < 5e-3);
    CHECK(std::abs(s3 - 1.0) < 5e-3);
    // 1D by hand: W(0) + 2 Σ_k W(k) with h = η (Δ = 1)
    double by_hand = CubicBSpline::value<1>(0.0, eta);
    for (int k = 1; k <= 3; ++k) by_hand += 2.0 * CubicBSpline::value<1>(k / eta, eta);
    CHECK(s1 == doctest::Approx(by_hand).epsilon(1e-15));
  }
  MESSAGE("S(1.2): 1D " << hvsph::lattice_kernel_sum<CubicBSpline, 1>(1.2) << ", 2D "
                        << hvsph::lattice_kernel_sum<CubicBSpline, 2>(1.2) << ", 3D "
                        << hvsph::lattice_kernel_sum<CubicBSpline, 3>(1.2));
}

TEST_CASE("summation density: a lattice at rest sums to its set-up density inside, less at faces") {
  using Solver = hvsph::Solver<Space, CubicBSpline, hvsph::RiemannSum, hvsph::IdealGas>;
  const int n = 10;
  const double spacing = 0.1;
  Solver solver(box(n, spacing, 2.0, 1.0), {hvsph::IdealGas(1.4)});
  solver.evaluate_rates();
  const auto& p = solver.particles();
  double lowest = std::numeric_limits<double>::infinity();
  int inside = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    lowest = std::min(lowest, p.rho[i]);
    if (interior(p.x[i], n, spacing, 2.0 * 1.2 * spacing + 1e-9)) {  // kernel support inside
      CHECK(p.rho[i] == doctest::Approx(2.0).epsilon(1e-13));
      ++inside;
    }
  }
  CHECK(inside == 216);       // the 6³ particles whose kernel lies inside the box
  CHECK(lowest < 0.5 * 2.0);  // a corner sees an eighth of its kernel full
  CHECK(solver.evaluator().rates().drho[0] == 0.0);  // no rate: ρ is the sum's
}

TEST_CASE("hybrid density: summed where the own material fills the kernel, continuity elsewhere") {
  using Solver =
      hvsph::Solver<Space, CubicBSpline, hvsph::RiemannHybridNoCohesion, hvsph::MieGruneisen>;
  const hvsph::MieGruneisen al = hvsph::find_material("al6061-t6").eos();
  const int n = 10;
  const double spacing = 0.1, split = 0.5;  // two materials (the same EOS) meeting at x = 0.5
  Solver solver(box(n, spacing, al.rho0, 0.0, split), {al, al});
  const hvsph::Rates<Space>& r = solver.evaluate_rates();
  const auto& p = solver.particles();
  const auto& summed = solver.evaluator().summed();
  int summed_count = 0;
  double largest_dv = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    // every particle keeps ρ0: summed inside, its continuity value at faces and the interface
    CHECK(p.rho[i] == doctest::Approx(al.rho0).epsilon(1e-13));
    const bool deep = interior(p.x[i], n, spacing, 2.0 * 1.2 * spacing + 1e-9) &&
                      std::abs(p.x[i][0] - split) > 2.0 * 1.2 * spacing;
    if (deep) CHECK(summed[i] == 1);
    const bool at_face =
        !interior(p.x[i], n, spacing, spacing) || std::abs(p.x[i][0] - split) < spacing;
    if (at_face) CHECK(summed[i] == 0);
    summed_count += summed[i];
    largest_dv = std::max(largest_dv, r.dv[i].norm());
  }
  CHECK(summed_count > 0);
  CHECK(largest_dv < 1e-12);  // p = 0 everywhere (to round-off) and nothing moves: no force
}

TEST_CASE("hybrid density: a surface particle's continuity ρ is held at its own kernel sum") {
  // The mass-weighted rate does not vanish with ρ: a fragment that flies apart would integrate
  // below zero; the partial kernel sum is its floor. The end particle of a line at ρ0 whose
  // continuity ρ fell to ρ0/2: its kernel is half empty (not summed), but the sum is above ρ0/2.
  using Solver =
      hvsph::Solver<hvsph::Line, CubicBSpline, hvsph::RiemannHybridNoCohesion, hvsph::MieGruneisen>;
  const hvsph::MieGruneisen al = hvsph::find_material("al6061-t6").eos();
  const double spacing = 0.1, mass = al.rho0 * spacing;
  hvsph::Particles<hvsph::Line> line;
  for (int k = 0; k < 20; ++k) {
    line.add(hvsph::Line::Vector(k * spacing), hvsph::Line::Vector(0.0), mass,
             k == 19 ? 0.5 * al.rho0 : al.rho0, 0.0);
  }
  Solver solver(std::move(line), {al});
  solver.evaluate_rates();
  const auto& p = solver.particles();
  const std::size_t end =
      static_cast<std::size_t>(std::find(p.id.begin(), p.id.end(), 19u) - p.id.begin());
  const double h = p.h[end];
  double sum = mass * CubicBSpline::value<1>(0.0, h);
  for (int k = 1; k < 19; ++k) sum += mass * CubicBSpline::value<1>(k * spacing / h, h);
  sum /= hvsph::lattice_kernel_sum<CubicBSpline, 1>(solver.settings().eta);
  CHECK(solver.evaluator().summed()[end] == 0);
  CHECK(sum > 0.5 * al.rho0);
  CHECK(p.rho[end] == doctest::Approx(sum).epsilon(1e-13));
}

TEST_CASE(
    "gas into vacuum: riemann-sum carries a 3D ball to t = 1.2; the seed's continuity fails") {
#ifdef _OPENMP
  omp_set_num_threads(1);
#endif
  // A ball of diameter 1 (ρ = 1, p = 1, γ = 1.4) at Δ = 0.05: 4224 particles, the scene
  // examples/scenes/gas-sphere-vacuum.json.
  const auto ball = [] {
    hvsph::Particles<Space> p;
    const double dx = 0.05;
    for (int i = -10; i < 10; ++i) {
      for (int j = -10; j < 10; ++j) {
        for (int k = -10; k < 10; ++k) {
          const Space::Vector x{(i + 0.5) * dx, (j + 0.5) * dx, (k + 0.5) * dx};
          if (x.norm() <= 0.5) p.add(x, Space::Vector::Zero(), dx * dx * dx, 1.0, 1.0 / 0.4);
        }
      }
    }
    return p;
  };
  hvsph::SolverSettings settings;
  settings.min_dt_fraction = 1e-3;
  {
    hvsph::Solver<Space, CubicBSpline, hvsph::RiemannSum, hvsph::IdealGas> solver(
        ball(), {hvsph::IdealGas(1.4)}, {}, settings);
    const hvsph::Budget<Space> before = solver.budget();
    double lowest = std::numeric_limits<double>::infinity();
    solver.run_until(1.2, [&](const auto& s, const hvsph::TimeStepInfo&) {
      for (const double rho : s.particles().rho) lowest = std::min(lowest, rho);
    });
    CHECK(solver.time() == 1.2);
    CHECK(lowest > 0.0);
    CHECK(hvsph::relative_change(before.total_energy(), solver.budget().total_energy()) < 1e-4);
    MESSAGE("riemann-sum: t = 1.2 in " << solver.steps() << " steps, lowest ρ " << lowest);
  }
  {
    hvsph::Solver<Space, CubicBSpline, hvsph::Riemann, hvsph::IdealGas> solver(
        ball(), {hvsph::IdealGas(1.4)}, {}, settings);
    CHECK_THROWS_AS(solver.run_until(1.2), hvsph::SimulationFault);  // ρ ≤ 0 (docs/stability.md)
    MESSAGE("riemann: stopped at t = " << solver.time());
  }
}

TEST_CASE("gas into vacuum: riemann-sum carries an RZ cylinder to t = 1.2; the seed's fails") {
#ifdef _OPENMP
  omp_set_num_threads(1);
#endif
  // A cylinder of diameter 1 and length 1 (ρ = 1, p = 1, γ = 1.4) in RZ at Δ = 0.05: 200 rings.
  using hvsph::Axisymmetric;
  const auto cylinder = [] {
    hvsph::Particles<Axisymmetric> p;
    const double dx = 0.05;
    for (int k = -10; k < 10; ++k) {
      for (int l = 0; l < 10; ++l) {
        const Axisymmetric::Vector x{(k + 0.5) * dx, (l + 0.5) * dx};
        p.add(x, Axisymmetric::Vector::Zero(), Axisymmetric::ring_mass(1.0, x[1], dx * dx), 1.0,
              1.0 / 0.4);
      }
    }
    return p;
  };
  hvsph::SolverSettings settings;
  settings.min_dt_fraction = 1e-3;
  {
    hvsph::Solver<Axisymmetric, CubicBSpline, hvsph::RiemannSum, hvsph::IdealGas> solver(
        cylinder(), {hvsph::IdealGas(1.4)}, {}, settings);
    const hvsph::Budget<Axisymmetric> before = solver.budget();
    double lowest = std::numeric_limits<double>::infinity();
    solver.run_until(1.2, [&](const auto& s, const hvsph::TimeStepInfo&) {
      for (const double rho : s.particles().rho) lowest = std::min(lowest, rho);
    });
    CHECK(solver.time() == 1.2);
    CHECK(lowest > 0.0);
    const double energy_change =
        hvsph::relative_change(before.total_energy(), solver.budget().total_energy());
    MESSAGE("riemann-sum RZ: t = 1.2 in " << solver.steps() << " steps, lowest ρ " << lowest
                                          << ", ΔE " << energy_change);
    CHECK(energy_change < 1e-4);
  }
  {
    hvsph::Solver<Axisymmetric, CubicBSpline, hvsph::Riemann, hvsph::IdealGas> solver(
        cylinder(), {hvsph::IdealGas(1.4)}, {}, settings);
    CHECK_THROWS_AS(solver.run_until(1.2), hvsph::SimulationFault);
    MESSAGE("riemann RZ: stopped at t = " << solver.time());
  }
}

}  // namespace HVSPH_UNITY_ID

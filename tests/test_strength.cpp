// Material strength (docs/physics.md §8): the deviator's mathematics as free functions (the
// Jaumann rate turns a stress with the body, the radial return lands on the yield surface), a
// Solid without strength that is its EOS bit for bit, checkpoints, conservation, RZ's hoop
// terms, the persistent spall, the fragment table and angular momentum. The longer runs (the
// elastic precursor, the rigid rotation) are in test_strength_waves.cpp.
#include <doctest/doctest.h>

#include "strength_support.hpp"
#include "support.hpp"
#include "thread_support.hpp"

#include <hvsph/analysis/fragments.hpp>
#include <hvsph/dimension/axisymmetric.hpp>
#include <hvsph/dimension/cartesian.hpp>
#include <hvsph/eos/mie_gruneisen.hpp>
#include <hvsph/interaction/riemann_contact.hpp>
#include <hvsph/interaction/standard.hpp>
#include <hvsph/io/checkpoint.hpp>
#include <hvsph/kernel/cubic_bspline.hpp>
#include <hvsph/material/deviatoric_stress.hpp>
#include <hvsph/material/grady_kipp.hpp>
#include <hvsph/material/johnson_cook.hpp>
#include <hvsph/material/johnson_cook_failure.hpp>
#include <hvsph/material/library.hpp>
#include <hvsph/material/solid.hpp>
#include <hvsph/material/steinberg_guinan.hpp>
#include <hvsph/scene/elastic_plastic_impact.hpp>
#include <hvsph/solver.hpp>

#include <Eigen/Geometry>
#include <algorithm>
#include <cstdint>
#include <cmath>
#include <cstring>
#include <numbers>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "unity_namespace.hpp"

namespace HVSPH_UNITY_ID {

using namespace strength_test;  // NOLINT(google-build-using-namespace): the shared helpers

TEST_CASE("the Jaumann rate is traceless and turns a deviator with a rigid rotation") {
  Eigen::Matrix3d l;
  l << 0.3, -1.2, 0.5, 0.7, -0.1, 0.2, -0.4, 0.9, 0.6;
  const PackedTensor rate = hvsph::jaumann_stress_rate(shear_modulus, l, prestress);
  CHECK(hvsph::tensor_block<2>(prestress) == hvsph::unpack_tensor(prestress).topLeftCorner<2, 2>());
  CHECK(std::abs(rate[0] + rate[3] + rate[5]) < 1e-14);

  // dS/dt = W S - S W under a spin about z, integrated by SSP-RK2 through 90°: S turns to
  // R S0 Rᵀ (a sign slip turns it the other way) and J2 is kept.
  const double omega = 2.0;
  Eigen::Matrix3d spin = Eigen::Matrix3d::Zero();
  spin(0, 1) = -omega;  // v = ω ẑ × x: ∂v_x/∂y = -ω, ∂v_y/∂x = ω
  spin(1, 0) = omega;
  const double angle = std::numbers::pi / 2.0, steps = 2000;
  const double dt = angle / omega / steps;
  PackedTensor s = prestress;
  for (int n = 0; n < steps; ++n) {
    const PackedTensor f0 = hvsph::jaumann_stress_rate(shear_modulus, spin, s);
    PackedTensor s1;
    for (int k = 0; k < 6; ++k) s1[k] = s[k] + dt * f0[k];
    const PackedTensor f1 = hvsph::jaumann_stress_rate(shear_modulus, spin, s1);
    for (int k = 0; k < 6; ++k) s[k] = 0.5 * (s[k] + s1[k] + dt * f1[k]);
  }
  const double size = std::sqrt(hvsph::second_invariant(prestress));
  CHECK(tensor_distance(s, rotated(prestress, angle)) < 1e-5 * size);  // RK2's phase error
  CHECK(tensor_distance(s, rotated(prestress, -angle)) > 0.5 * size);
  CHECK(std::abs(std::sqrt(hvsph::second_invariant(s)) / size - 1.0) < 1e-6);
}

TEST_CASE("the radial return puts a deviator outside the von Mises surface on it") {
  const PackedTensor inside = prestress;
  const hvsph::PlasticReturn kept = hvsph::radial_return(inside, yield_stress, shear_modulus);
  CHECK(kept.stress == inside);
  CHECK(kept.plastic_strain == 0.0);

  PackedTensor outside;
  for (int k = 0; k < 6; ++k) outside[k] = 20.0 * prestress[k];
  const double von_mises = std::sqrt(3.0 * hvsph::second_invariant(outside));
  REQUIRE(von_mises > yield_stress);
  const hvsph::PlasticReturn r = hvsph::radial_return(outside, yield_stress, shear_modulus);
  CHECK(std::sqrt(3.0 * hvsph::second_invariant(r.stress)) == doctest::Approx(yield_stress));
  for (int k = 0; k < 6; ++k) {
    CHECK(r.stress[k] == doctest::Approx(outside[k] * yield_stress / von_mises));
  }
  CHECK(r.plastic_strain ==
        doctest::Approx((von_mises - yield_stress) / (3.0 * shear_modulus)).epsilon(1e-12));
}

TEST_CASE("a strength model refuses a shear modulus or yield stress that is not > 0") {
  CHECK(what_of([] { hvsph::VonMises(0.0, 0.29); }) ==
        "VonMises: shear_modulus must be > 0, got 0");
  CHECK(what_of([] { hvsph::VonMises(27.6, -1.0); }) ==
        "VonMises: yield_stress must be > 0, got -1");
  CHECK(contains(what_of([] { hvsph::VonMises(27.6, std::nan("")); }), "yield_stress"));
}

TEST_CASE("a Solid without strength is its equation of state, bit for bit") {
  using Fluid = hvsph::Solid<hvsph::MieGruneisen>;
  using Plain =
      hvsph::Solver<hvsph::Line, hvsph::CubicBSpline, hvsph::Standard<>, hvsph::MieGruneisen>;
  using Wrapped = hvsph::Solver<hvsph::Line, hvsph::CubicBSpline, hvsph::Standard<>, Fluid>;
  static_assert(std::is_same_v<Wrapped::ParticleStore, hvsph::Particles<hvsph::Line>>);
  static_assert(!Wrapped::evolves_fields);
  const hvsph::MieGruneisen eos = hvsph::find_material("al6061-t6").eos();
  Plain plain(plates(0.5, 1.0, 0.01, 1.0), {eos});
  Wrapped wrapped(plates(0.5, 1.0, 0.01, 1.0), {Fluid{eos}});
  for (int n = 0; n < 40; ++n) {
    plain.step();
    wrapped.step();
  }
  const auto& a = plain.particles();
  const auto& b = wrapped.particles();
  CHECK(plain.time() == wrapped.time());
  CHECK(std::memcmp(a.x.data(), b.x.data(), a.size() * sizeof(a.x[0])) == 0);
  CHECK(std::memcmp(a.v.data(), b.v.data(), a.size() * sizeof(a.v[0])) == 0);
  CHECK(a.rho == b.rho);
  CHECK(a.e == b.e);
}

TEST_CASE("Steinberg-Guinan with constant G and Y is von Mises, bit for bit") {
  // The programs compile one solid type (Solid<MieGruneisen, SteinbergGuinan>) for both models.
  using Constant = hvsph::Solid<hvsph::MieGruneisen, hvsph::SteinbergGuinan>;
  const hvsph::MieGruneisen eos = hvsph::find_material("al6061-t6").eos();
  const Constant constant{
      eos, hvsph::SteinbergGuinan(eos, hvsph::SteinbergGuinanParameters::perfectly_plastic(
                                           shear_modulus, yield_stress))};
  hvsph::Solver<hvsph::Line, hvsph::CubicBSpline, hvsph::Standard<>, Elastic> plain(
      plates(0.5, 1.0, 0.01, 0.5), {aluminium()});
  hvsph::Solver<hvsph::Line, hvsph::CubicBSpline, hvsph::Standard<>, Constant> modelled(
      plates(0.5, 1.0, 0.01, 0.5), {constant});
  for (int n = 0; n < 60; ++n) {
    plain.step();
    modelled.step();
  }
  const auto& a = plain.particles();
  const auto& b = modelled.particles();
  CHECK(std::memcmp(a.x.data(), b.x.data(), a.size() * sizeof(a.x[0])) == 0);
  CHECK(std::memcmp(a.v.data(), b.v.data(), a.size() * sizeof(a.v[0])) == 0);
  CHECK(a.e == b.e);
  CHECK(a.fields.get<hvsph::DeviatoricStress>() == b.fields.get<hvsph::DeviatoricStress>());
  CHECK(a.fields.get<hvsph::PlasticStrain>() == b.fields.get<hvsph::PlasticStrain>());
  double yielded = 0.0;  // 0.5 km/s is above the HEL: the return did work
  for (const double e : b.fields.get<hvsph::PlasticStrain>()) yielded = std::max(yielded, e);
  CHECK(yielded > 0.0);
}

TEST_CASE("Johnson-Cook reads the equivalent strain rate of the velocity gradient") {
  // A bar compressed uniformly, v = -rate x: ε̇ = diag(-rate, 0, 0), whose equivalent rate
  // √(2/3 ε̇':ε̇') is 2/3 rate, exact from the corrected gradient of a linear v. After the step
  // the free ends' own deceleration has bent v within 2h of them: they are left out.
  using Rated = hvsph::Solid<hvsph::MieGruneisen, hvsph::JohnsonCook>;
  static_assert(
      hvsph::detail::has_field<
          hvsph::Solver<hvsph::Line, hvsph::CubicBSpline, hvsph::Standard<>, Rated>::ParticleStore,
          hvsph::EquivalentStrainRate>());
  const hvsph::Material& al = hvsph::find_material("al6061-t6");
  const double rate = 0.01;  // 1/µs = 10⁴ /s
  hvsph::Particles<hvsph::Line> bar;
  const double dx = 0.01;
  for (double x = -0.5 + 0.5 * dx; x < 0.5; x += dx) {
    bar.add(hvsph::Line::Vector(x), hvsph::Line::Vector(-rate * x), al.rho0 * dx, al.rho0, 0.0);
  }
  hvsph::Solver<hvsph::Line, hvsph::CubicBSpline, hvsph::Standard<>, Rated> solver(
      std::move(bar), {hvsph::material_model<Rated>(al)});
  solver.step();
  const auto& p = solver.particles();
  const auto& measured = p.fields.get<hvsph::EquivalentStrainRate>();
  double worst = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (std::abs(p.x[i][0]) < 0.45) {
      worst = std::max(worst, std::abs(measured[i] / (2.0 / 3.0 * rate) - 1.0));
    }
  }
  MESSAGE("equivalent strain rate: worst relative error ", worst, " away from the ends");
  CHECK(worst < 1e-5);  // the velocity after one step is linear to O(dt rate)
}

TEST_CASE("Johnson-Cook failure accumulates Δε_p/ε_f and fails a particle when it reaches 1") {
  // Copper plates at 0.5 km/s with a constant strain to fracture ε_f = D1 = 0.01 (D2 = 0): the
  // damage of every particle is its plastic strain over 0.01 while intact; past that it fails,
  // for good: no deviator, no tension. (Copper's own fit has ε_f ≥ D1 = 0.54, far more plastic
  // strain than uniaxial compression gives: docs/physics.md §8, S15.)
  using Ductile = hvsph::Solid<hvsph::MieGruneisen, hvsph::VonMises, hvsph::JohnsonCookFailure>;
  const hvsph::Material& cu = hvsph::find_material("copper");
  const hvsph::JohnsonCookParameters& q = cu.johnson_cook;
  const double fracture = 0.01;
  const Ductile ductile{
      cu.eos(), cu.von_mises(),
      hvsph::JohnsonCookFailure(cu.eos(), {fracture, 0.0, 0.0, 0.0, 0.0}, q.room_temperature,
                                q.melt_temperature, q.reference_rate, q.specific_heat)};
  hvsph::Particles<hvsph::Line> p;
  const double dx = 0.01;
  for (double x = -0.5 + 0.5 * dx; x < 0.0; x += dx) {
    p.add(hvsph::Line::Vector(x), hvsph::Line::Vector(0.5), cu.rho0 * dx, cu.rho0, 0.0);
  }
  for (double x = 0.5 * dx; x < 1.0; x += dx) {
    p.add(hvsph::Line::Vector(x), hvsph::Line::Vector(0.0), cu.rho0 * dx, cu.rho0, 0.0);
  }
  hvsph::Solver<hvsph::Line, hvsph::CubicBSpline, hvsph::Standard<>, Ductile> solver(std::move(p),
                                                                                     {ductile});
  solver.run_until(0.15);  // the plastic wave well inside the target
  const auto& a = solver.particles();
  const auto& damage = a.fields.get<hvsph::DuctileDamage>();
  const auto& strain = a.fields.get<hvsph::PlasticStrain>();
  std::size_t failed = 0, intact_checked = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    CAPTURE(i);
    if (a.fields.get<hvsph::Damage>()[i]) {
      ++failed;
      CHECK(damage[i] >= 1.0);
      CHECK(hvsph::second_invariant(a.fields.get<hvsph::DeviatoricStress>()[i]) == 0.0);
      CHECK(solver.pressure(i) >= 0.0);
    } else {
      CHECK(damage[i] < 1.0);
      CHECK(damage[i] == doctest::Approx(strain[i] / fracture).epsilon(1e-9));
      intact_checked += strain[i] > 0.0;
    }
  }
  MESSAGE(failed, " of ", a.size(), " particles failed; ", intact_checked,
          " intact ones flowed plastically");
  CHECK(failed > 0);
  CHECK(intact_checked > 0);
}

namespace {
// A 6061-T6 bar pulled apart at 5·10⁴ /s (v = rate x) with Grady-Kipp flaws whose first
// activates near 5e-3 local strain (k V ε^m = 1 there, m = 6, V = m/ρ0 per unit area). The free
// ends' release reaches the middle after 0.16 µs; the tension there peaks near 0.8 GPa.
using Brittle = hvsph::Solid<hvsph::MieGruneisen, hvsph::VonMises, hvsph::GradyKipp>;
using BrittleSolver = hvsph::Solver<hvsph::Line, hvsph::CubicBSpline, hvsph::Standard<>, Brittle>;
constexpr double bar_spacing = 0.01;
Brittle brittle_aluminium() {
  const hvsph::Material& al = hvsph::find_material("al6061-t6");
  const double k = 1.0 / (bar_spacing * std::pow(5e-3, 6.0));
  return {al.eos(), al.von_mises(),
          hvsph::GradyKipp(al.eos(), al.shear_modulus(), {k, 6.0, 16, 3})};
}
hvsph::Particles<hvsph::Line> pulled_bar() {
  const double rho0 = hvsph::find_material("al6061-t6").rho0, rate = 0.05;
  hvsph::Particles<hvsph::Line> p;
  for (double x = -1.0 + 0.5 * bar_spacing; x < 1.0; x += bar_spacing) {
    p.add(hvsph::Line::Vector(x), hvsph::Line::Vector(rate * x), rho0 * bar_spacing, rho0, 0.0);
  }
  return p;
}
}  // namespace

TEST_CASE("Grady-Kipp: a pulled bar cracks into fragments, the same for any thread count") {
  const auto run = [](int threads) {
    return with_threads(threads, [] {
      BrittleSolver solver(pulled_bar(), {brittle_aluminium()});
      solver.run_until(0.3);
      return solver.particles();
    });
  };
  const auto one = run(1);
  const auto two = run(2);
  const auto& cube_root = one.fields.get<hvsph::TensileDamage>();
  std::size_t failed = 0, damaged = 0;
  for (std::size_t i = 0; i < one.size(); ++i) {
    failed += one.fields.get<hvsph::Damage>()[i];
    damaged += cube_root[i] > 0.0 && cube_root[i] < 1.0;
  }
  const auto table = hvsph::fragment_table(one, 1.5 * bar_spacing);
  MESSAGE(failed, " of ", one.size(), " particles failed, ", damaged, " partly damaged; ",
          table.fragments.size(), " fragments");
  CHECK(failed > 0);
  CHECK(table.fragments.size() >= 2);
  CHECK(cube_root == two.fields.get<hvsph::TensileDamage>());
  CHECK(std::memcmp(one.x.data(), two.x.data(), one.size() * sizeof(one.x[0])) == 0);
  const auto other = hvsph::fragment_table(two, 1.5 * bar_spacing);
  REQUIRE(other.fragments.size() == table.fragments.size());
  for (std::size_t f = 0; f < table.fragments.size(); ++f) {
    CHECK(other.fragments[f].mass == table.fragments[f].mass);
    CHECK(other.fragments[f].velocity == table.fragments[f].velocity);
  }
}

TEST_CASE("Grady-Kipp: the damage is checkpointed, and a restart cracks the same") {
  BrittleSolver solver(pulled_bar(), {brittle_aluminium()});
  solver.run_until(0.05);  // before the first flaw activates
  TempDir dir;
  const auto file = dir.path / "brittle.ckp";
  hvsph::write_checkpoint(file, solver);
  BrittleSolver resumed = hvsph::restore_solver<BrittleSolver>(
      hvsph::read_checkpoint<hvsph::Line>(file), {brittle_aluminium()});
  solver.run_until(0.3);
  resumed.run_until(0.3);
  const auto& a = solver.particles();
  const auto& b = resumed.particles();
  CHECK(a.fields.get<hvsph::TensileDamage>() == b.fields.get<hvsph::TensileDamage>());
  CHECK(a.fields.get<hvsph::Damage>() == b.fields.get<hvsph::Damage>());
  CHECK(std::memcmp(a.v.data(), b.v.data(), a.size() * sizeof(a.v[0])) == 0);
  const auto before = hvsph::fragment_table(a, 1.5 * bar_spacing);
  const auto after = hvsph::fragment_table(b, 1.5 * bar_spacing);
  CHECK(before.fragments.size() == after.fragments.size());
  CHECK(before.single_particles == after.single_particles);
}

namespace {
// The smallest and largest gap between neighbours, in spacings, of a 6061-T6 bar at rest under
// a uniform pressure p0 (from its internal energy), its ends held, its inner particles moved by
// up to 2 % of the spacing (a fixed draw), after 1 µs (docs/physics.md §8, S18).
template <class M>
std::pair<double, double> gaps_after_a_microsecond(const M& material, double p0) {
  const hvsph::Material& al = hvsph::find_material("al6061-t6");
  const double dx = 0.01, e0 = p0 / (al.gamma0 * al.rho0);
  hvsph::Particles<hvsph::Line> p;
  for (int k = 0; k < 200; ++k) {
    const bool held = k < 4 || k >= 196;
    const double jitter = held ? 0.0 : 0.02 * dx * std::sin(12.9898 * k);  // in [-2 %, 2 %]
    p.add(hvsph::Line::Vector(-1.0 + (k + 0.5) * dx + jitter), hvsph::Line::Vector(0.0),
          al.rho0 * dx, al.rho0, e0);
    p.held.back() = held ? 1 : 0;
  }
  hvsph::Solver<hvsph::Line, hvsph::CubicBSpline, hvsph::Standard<>, M> solver(std::move(p),
                                                                               {material});
  solver.run_until(1.0);
  std::vector<double> x;
  for (const auto& position : solver.particles().x) x.push_back(position[0]);
  std::sort(x.begin(), x.end());
  double smallest = 1e9, largest = 0.0;
  for (std::size_t k = 1; k < x.size(); ++k) {
    smallest = std::min(smallest, (x[k] - x[k - 1]) / dx);
    largest = std::max(largest, (x[k] - x[k - 1]) / dx);
  }
  return {smallest, largest};
}
}  // namespace

TEST_CASE("the tensile instability: a bar in tension clumps, unless it has artificial stress") {
  using Tensioned = hvsph::Solid<hvsph::MieGruneisen, hvsph::VonMises, hvsph::NoFailure,
                                 hvsph::MonaghanArtificialStress>;
  const Tensioned cured{aluminium().eos, aluminium().strength, {}, {}};  // ε = 0.3, n = 4
  const auto [tension_min, tension_max] = gaps_after_a_microsecond(aluminium(), -0.8);
  const auto [compression_min, compression_max] = gaps_after_a_microsecond(aluminium(), 0.8);
  const auto [cured_min, cured_max] = gaps_after_a_microsecond(cured, -0.8);
  MESSAGE("gaps in spacings: tension ", tension_min, "-", tension_max, ", compression ",
          compression_min, "-", compression_max, ", tension with artificial stress ", cured_min,
          "-", cured_max);
  // The asserted negative result (Swegle, Hicks & Attaway 1995): in tension the particles pair.
  CHECK(tension_min < 0.7);
  CHECK(tension_max > 1.4);
  CHECK(compression_min > 0.95);
  CHECK(compression_max < 1.05);
  CHECK(cured_min > 0.95);
  CHECK(cured_max < 1.05);
  CHECK(what_of([] { hvsph::MonaghanArtificialStress(-0.3); }) ==
        "MonaghanArtificialStress: epsilon must be > 0, got -0.3");
}

TEST_CASE("a solid's stress is checkpointed, and its run goes on bit for bit") {
  using Solver = hvsph::Solver<hvsph::Line, hvsph::CubicBSpline, hvsph::Standard<>, Elastic>;
  hvsph::SolverSettings settings;
  settings.integrator = hvsph::Integrator::leapfrog;  // its saved evaluation holds dS/dt
  Solver solver(plates(1.0, 2.0, 0.02, 0.5), {aluminium()}, {}, settings);
  for (int k = 0; k < 30; ++k) solver.step();
  TempDir dir;
  const auto file = dir.path / "solid.ckp";
  hvsph::write_checkpoint(file, solver);
  Solver resumed =
      hvsph::restore_solver<Solver>(hvsph::read_checkpoint<hvsph::Line>(file), {aluminium()});
  for (int k = 0; k < 25; ++k) {
    solver.step();
    resumed.step();
  }
  const auto& a = solver.particles();
  const auto& b = resumed.particles();
  CHECK(std::memcmp(a.x.data(), b.x.data(), a.size() * sizeof(a.x[0])) == 0);
  CHECK(std::memcmp(a.v.data(), b.v.data(), a.size() * sizeof(a.v[0])) == 0);
  CHECK(a.e == b.e);
  CHECK(a.fields.get<hvsph::DeviatoricStress>() == b.fields.get<hvsph::DeviatoricStress>());
  CHECK(a.fields.get<hvsph::PlasticStrain>() == b.fields.get<hvsph::PlasticStrain>());
  double yielded = 0.0;  // the impact at 0.5 km/s is above the HEL: the target flows
  for (const double e : a.fields.get<hvsph::PlasticStrain>()) yielded = std::max(yielded, e);
  CHECK(yielded > 0.0);
}

TEST_CASE("an impact of solids with strength conserves momentum and energy") {
  using Solver = hvsph::Solver<hvsph::Line, hvsph::CubicBSpline, hvsph::Standard<>, Elastic>;
  Solver solver(plates(1.0, 2.0, 0.02, 0.5), {aluminium()});
  const hvsph::Budget<hvsph::Line> before = solver.budget();
  solver.run_until(0.6);  // past the flyer's release and the separation of the waves
  const hvsph::Budget<hvsph::Line> after = solver.budget();
  const double energy_change =
      std::abs(after.total_energy() - before.total_energy()) / before.total_energy();
  const double momentum_change =
      std::abs(after.momentum[0] - before.momentum[0]) / std::abs(before.momentum[0]);
  double plastic_strain_sum = 0.0;
  for (const double e : solver.particles().fields.get<hvsph::PlasticStrain>())
    plastic_strain_sum += e;
  MESSAGE(solver.steps(), " steps: energy changed by ", energy_change, ", momentum by ",
          momentum_change, "; kinetic energy ", before.kinetic, " -> ", after.kinetic);
  CHECK(plastic_strain_sum > 0.0);  // the target flowed
  CHECK(momentum_change < 1e-12);
  CHECK(energy_change < 1e-4);
}

TEST_CASE_TEMPLATE(
    "in RZ a uniform deviator pulls as the cylindrical divergence says: (S_rr - S_tt)/r", I,
    hvsph::Standard<>, hvsph::RiemannHybridNoCohesion) {
  using Solver = hvsph::Solver<hvsph::Axisymmetric, hvsph::CubicBSpline, I, Elastic>;
  using V = hvsph::Axisymmetric::Vector;
  const double dx = 0.05, rho0 = hvsph::find_material("al6061-t6").rho0;
  hvsph::Particles<hvsph::Axisymmetric> rings;
  for (int a = 0; a < 40; ++a) {
    for (int b = 0; b < 60; ++b) {
      const V x((a + 0.5) * dx, (b + 0.5) * dx);
      rings.add(x, V::Zero(), hvsph::Axisymmetric::ring_mass(rho0, x[1], dx * dx), rho0, 0.0);
    }
  }
  Solver solver(std::move(rings), {aluminium()});
  // (z, r, θ): S_zz, S_zr, S_rr, S_θθ, traceless; in RZ S_zθ = S_rθ = 0
  const double s_zr = 0.03, s_rr = 0.05, s_tt = 0.15, s_zz = -(s_rr + s_tt);
  solver.modify_particles().fields.template get<hvsph::DeviatoricStress>().assign(
      solver.particles().size(), PackedTensor{s_zz, s_zr, 0.0, s_rr, 0.0, s_tt});
  const auto& rates = solver.evaluate_rates();
  const auto& p = solver.particles();
  double worst_r = 0.0, worst_z = 0.0;
  int interior = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double z = p.x[i][0], r = p.x[i][1];
    if (z < 0.5 || z > 1.5 || r < 0.5 || r > 2.5) continue;  // 10 spacings off every face
    ++interior;
    const double scale = std::abs(s_tt - s_rr) / (rho0 * r);
    worst_r = std::max(worst_r, std::abs(rates.dv[i][1] - (s_rr - s_tt) / (rho0 * r)) / scale);
    worst_z = std::max(worst_z, std::abs(rates.dv[i][0] - s_zr / (rho0 * r)) / scale);
  }
  MESSAGE(interior, " interior rings: dv_r off by ", worst_r, ", dv_z by ", worst_z,
          " of (S_tt - S_rr)/(rho r)");
  CHECK(interior > 500);
  CHECK(worst_r < 0.02);
  CHECK(worst_z < 0.02);
}

TEST_CASE("spall that stays: a failed particle carries no tension and no shear, for good") {
  using Failing = hvsph::Solid<hvsph::MieGruneisen, hvsph::VonMises, hvsph::PersistentSpall>;
  using Solver = hvsph::Solver<hvsph::Line, hvsph::CubicBSpline, hvsph::Standard<>, Failing>;
  const hvsph::Material& al = hvsph::find_material("al6061-t6");
  const Failing material{al.eos(), al.von_mises(), {}};
  // 1 km/s: the releases from the flyer's rear and the target's rear face meet in the target
  // in about 7 GPa of tension, far past the cut-off of -1.2 GPa
  Solver solver(plates(1.0, 3.0, 0.02, 1.0), {material}, {},
                hvsph::PlateImpact::recommended_settings());
  const auto failed_ids = [&] {
    std::vector<std::uint32_t> ids;
    const auto& p = solver.particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.fields.get<hvsph::Damage>()[i]) ids.push_back(p.id[i]);
    }
    std::sort(ids.begin(), ids.end());
    return ids;
  };
  solver.run_until(1.2);
  const std::vector<std::uint32_t> early = failed_ids();
  solver.run_until(1.8);
  const std::vector<std::uint32_t> late = failed_ids();
  MESSAGE(early.size(), " particles failed at 1.2 us, ", late.size(), " at 1.8 us");
  REQUIRE(!early.empty());
  CHECK(std::includes(late.begin(), late.end(), early.begin(), early.end()));  // never heals
  const auto& p = solver.particles();
  std::size_t failed = p.size(), intact = p.size();
  bool tensionless = true, shearless = true;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.fields.get<hvsph::Damage>()[i]) {
      failed = i;
      tensionless = tensionless && solver.pressure(i) >= 0.0;
      shearless = shearless && p.fields.get<hvsph::DeviatoricStress>()[i] == PackedTensor{};
    } else if (p.x[i][0] < 0.0) {
      intact = i;  // the flyer's rear, released but whole
    }
  }
  CHECK(tensionless);
  CHECK(shearless);
  REQUIRE(failed < p.size());
  REQUIRE(intact < p.size());
  // Between the spall density and ρ0 an intact particle is in tension; a failed one, brought
  // back there, is not: the failure is remembered, where the EOS's own criterion forgets it.
  const double between = 0.5 * (al.eos().spall_density() + al.rho0);
  auto& modified = solver.modify_particles();
  for (const std::size_t i : {failed, intact}) {
    modified.rho[i] = between;
    modified.e[i] = 0.0;
  }
  CHECK(solver.pressure(failed) == 0.0);
  CHECK(solver.pressure(intact) < 0.0);
  // the pressures of the whole store (what the snapshots of a distributed run write) say so too
  const std::vector<double> pressures = solver.pressures(solver.particles());
  for (std::size_t i = 0; i < p.size(); ++i) CHECK(pressures[i] == solver.pressure(i));
}

TEST_CASE("the fragment table links intact neighbours and leaves failed particles alone") {
  using Failing = hvsph::Solid<hvsph::MieGruneisen, hvsph::VonMises, hvsph::PersistentSpall>;
  using Store =
      hvsph::Solver<hvsph::Line, hvsph::CubicBSpline, hvsph::Standard<>, Failing>::ParticleStore;
  using V = hvsph::Line::Vector;
  hvsph::Particles<hvsph::Line> core;
  // two bodies 1 apart at spacing 0.1 (10 and 5 particles), one particle far away
  for (int k = 0; k < 10; ++k) core.add(V(0.1 * k), V(1.0), 1.0, 1.0, 0.0);
  for (int k = 0; k < 5; ++k) core.add(V(2.0 + 0.1 * k), V(-2.0), 2.0, 1.0, 0.0);
  core.add(V(10.0), V(0.0), 1.0, 1.0, 0.0);
  Store p(std::move(core));
  hvsph::FragmentTable<hvsph::Line> t = hvsph::fragment_table(p, 0.15);
  REQUIRE(t.fragments.size() == 2);
  CHECK(t.fragments[0].mass == 10.0);  // both 10: the first body has the lower ids
  CHECK(t.fragments[0].particles == 10);
  CHECK(t.fragments[0].velocity[0] == doctest::Approx(1.0));
  CHECK(t.fragments[1].velocity[0] == doctest::Approx(-2.0));
  CHECK(t.fragments[1].centre[0] == doctest::Approx(2.2));
  CHECK(t.single_particles == 1);
  // a failed particle in the middle of the first body splits it in two and is left alone
  p.fields.get<hvsph::Damage>()[4] = 1;
  t = hvsph::fragment_table(p, 0.15);
  REQUIRE(t.fragments.size() == 3);
  CHECK(t.fragments[0].particles == 5);  // the second body, 10 in mass
  CHECK(t.fragments[1].particles == 5);  // ids 5-9 of the first
  CHECK(t.fragments[2].particles == 4);  // ids 0-3
  CHECK(t.single_particles == 2);
  CHECK(contains(what_of([&] { hvsph::fragment_table(p, 0.0); }), "link_length"));
}

namespace {
// |ΔL_z|/L_z of a free cube of 6061-T6 spinning about z at 0.5 rad/µs through 45°, with the
// leapfrog.
template <class E>
double spin_drift(const E& material) {
  using S = hvsph::Space;
  const int count = 6;
  const double dx = 1.0 / count, omega = 0.5, rho0 = hvsph::find_material("al6061-t6").rho0;
  hvsph::Particles<S> cube;
  for (int a = 0; a < count; ++a) {
    for (int b = 0; b < count; ++b) {
      for (int c = 0; c < count; ++c) {
        const S::Vector x = dx * S::Vector(a + 0.5, b + 0.5, c + 0.5) - 0.5 * S::Vector::Ones();
        cube.add(x, omega * S::Vector(-x[1], x[0], 0.0), rho0 * dx * dx * dx, rho0, 0.0);
      }
    }
  }
  hvsph::SolverSettings settings;
  settings.integrator = hvsph::Integrator::leapfrog;
  hvsph::Solver<S, hvsph::CubicBSpline, hvsph::Standard<>, E> solver(std::move(cube), {material},
                                                                     {}, settings);
  const auto angular_momentum = [&] {
    double l = 0.0;
    const auto& p = solver.particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
      l += p.m[i] * (p.x[i][0] * p.v[i][1] - p.x[i][1] * p.v[i][0]);
    }
    return l;
  };
  const double before = angular_momentum();
  solver.run_until(0.25 * std::numbers::pi / omega);
  return std::abs(angular_momentum() - before) / std::abs(before);
}
}  // namespace

TEST_CASE("angular momentum: exact for central pair forces, not for the deviator's (S4)") {
  const hvsph::Material& al = hvsph::find_material("al6061-t6");
  const double fluid = spin_drift(al.eos());
  const double solid = spin_drift(aluminium());
  MESSAGE("|dLz|/Lz through 45 degrees with the leapfrog: hydrodynamic ", fluid, ", von Mises ",
          solid);
  CHECK(fluid < 1e-12);  // the pressure's pair force lies along the pair: round-off only
  // the deviator's T ∇W is not along the pair (docs/physics.md §8, S4): an asserted, known loss
  CHECK(solid > 1e-8);
  CHECK(solid < 1e-3);
}

TEST_CASE("a solid's fields count in the solver's memory") {
  using Fluid =
      hvsph::Solver<hvsph::Line, hvsph::CubicBSpline, hvsph::Standard<>, hvsph::MieGruneisen>;
  using Solid = hvsph::Solver<hvsph::Line, hvsph::CubicBSpline, hvsph::Standard<>, Elastic>;
  Fluid fluid(plates(0.5, 1.0, 0.01, 1.0), {hvsph::find_material("al6061-t6").eos()});
  Solid solid(plates(0.5, 1.0, 0.01, 1.0), {aluminium()});
  fluid.step();
  solid.step();
  const std::size_t n = solid.particles().size();
  // S, dS/dt and ε_p, twice (the particles and the step's start), and ∇v of the stress pass
  const std::size_t fields = 2 * n * (2 * sizeof(PackedTensor) + sizeof(double));
  CHECK(solid.memory_bytes() >= fluid.memory_bytes() + fields + n * sizeof(double));
}

}  // namespace HVSPH_UNITY_ID

// Material strength, the longer runs (label acceptance: not under the sanitizers): a
// pre-stressed cube in rigid rotation whose stress turns with it, and the 1D elastic precursor
// of a plate impact below and above the Hugoniot elastic limit, von Mises and Steinberg-Guinan
// (docs/physics.md §8).
// ctest-labels: acceptance
#include <doctest/doctest.h>

#include "strength_support.hpp"
#include "support.hpp"

#include <hvsph/dimension/cartesian.hpp>
#include <hvsph/interaction/riemann_contact.hpp>
#include <hvsph/interaction/standard.hpp>
#include <hvsph/kernel/cubic_bspline.hpp>
#include <hvsph/material/steinberg_guinan.hpp>
#include <hvsph/scene/elastic_plastic_impact.hpp>
#include <hvsph/solver.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "unity_namespace.hpp"

namespace HVSPH_UNITY_ID {

using namespace strength_test;  // NOLINT(google-build-using-namespace): the shared helpers

namespace {
// The test's kinematics: every particle moves with the rigid rotation v = ω ẑ × x of its
// current position (reset after each stage) under the centripetal acceleration, whatever the
// stresses; so ∇v is the spin alone, and the stress may only turn.
struct PrescribedRotation {
  double omega;
  static const char* name() { return "prescribed rotation"; }
  template <class P, class R>
  void add_rates(const P& p, R& r) const {
    for (std::size_t i = 0; i < p.size(); ++i) {
      r.dv[i] = -omega * omega * hvsph::Space::Vector(p.x[i][0], p.x[i][1], 0.0);
    }
  }
  template <class P>
  void after_stage(P& p, std::size_t i) const {
    p.v[i] = omega * hvsph::Space::Vector(-p.x[i][1], p.x[i][0], 0.0);
  }
};
}  // namespace

TEST_CASE("a pre-stressed cube turned rigidly by 90 degrees carries its stress round with it") {
  using Solver = hvsph::Solver<hvsph::Space, hvsph::CubicBSpline, hvsph::Standard<>, Elastic,
                               hvsph::Effects<PrescribedRotation>>;
  const double omega = 0.5, side = 1.0;  // rad/µs, mm
  const int count = 8;
  const double dx = side / count, rho0 = hvsph::find_material("al6061-t6").rho0;
  hvsph::Particles<hvsph::Space> cube;
  for (int a = 0; a < count; ++a) {
    for (int b = 0; b < count; ++b) {
      for (int c = 0; c < count; ++c) {
        const hvsph::Space::Vector x = dx * hvsph::Space::Vector(a + 0.5, b + 0.5, c + 0.5) -
                                       0.5 * side * hvsph::Space::Vector::Ones();
        cube.add(x, omega * hvsph::Space::Vector(-x[1], x[0], 0.0), rho0 * dx * dx * dx, rho0, 0.0);
      }
    }
  }
  Solver solver(std::move(cube), {aluminium()}, {}, {},
                hvsph::Effects<PrescribedRotation>{{{omega}}});
  solver.modify_particles().fields.get<hvsph::DeviatoricStress>().assign(solver.particles().size(),
                                                                         prestress);
  const double angle = std::numbers::pi / 2.0;
  solver.run_until(angle / omega);

  const double size = std::sqrt(hvsph::second_invariant(prestress));
  const PackedTensor expected = rotated(prestress, angle);
  double worst_turn = 0.0, worst_invariant = 0.0, worst_plastic = 0.0;
  const auto& s = solver.particles().fields.get<hvsph::DeviatoricStress>();
  for (std::size_t i = 0; i < s.size(); ++i) {
    worst_turn = std::max(worst_turn, tensor_distance(s[i], expected) / size);
    worst_invariant =
        std::max(worst_invariant, std::abs(std::sqrt(hvsph::second_invariant(s[i])) / size - 1.0));
    worst_plastic =
        std::max(worst_plastic, solver.particles().fields.get<hvsph::PlasticStrain>()[i]);
  }
  MESSAGE("steps ", solver.steps(), ", |S - R S0 Rt|/|S0| ", worst_turn, ", sqrt(J2) change ",
          worst_invariant);
  CHECK(worst_invariant < 1e-6);
  CHECK(worst_turn < 1e-5);
  CHECK(worst_plastic == 0.0);
}

namespace {
//! The goals for the two waves above the HEL.
void check_two_waves(const hvsph::TwoWaveResult& r) {
  REQUIRE(!r.exact.elastic_only);
  CHECK(r.exact.elastic.stress == doctest::Approx(r.hugoniot_elastic_limit).epsilon(0.01));
  MESSAGE("precursor ", r.elastic_precursor_speed,
          " km/s against c_L = ", r.longitudinal_sound_speed, ", ", r.elastic_precursor_stress,
          " GPa against the HEL ", r.hugoniot_elastic_limit, " (finite strain ",
          r.exact.elastic.stress, "); plastic wave ", r.plastic_wave_speed, " km/s against ",
          r.exact_plastic_wave_speed, ", ", r.plastic_stress, " GPa against ",
          r.exact.plastic.stress, "; energy drift ", r.energy_drift);
  CHECK(std::abs(r.elastic_precursor_speed / r.longitudinal_sound_speed - 1.0) < 0.01);
  CHECK(std::abs(r.elastic_precursor_stress / r.hugoniot_elastic_limit - 1.0) < 0.03);
  CHECK(std::abs(r.plastic_wave_speed / r.exact_plastic_wave_speed - 1.0) < 0.02);
  CHECK(std::abs(r.plastic_stress / r.exact.plastic.stress - 1.0) < 0.02);
}
}  // namespace

TEST_CASE("a plate impact sends an elastic precursor at the longitudinal sound speed") {
  // PlateImpact's recommended η = 1.45: at the default 1.2 every wave of this 1D scheme runs
  // 2 % fast, and so would the precursor
  hvsph::PlateImpact setup;
  setup.flyer_thickness = 6.0;  // its release reaches the interface after the profiles
  setup.target_thickness = 8.0;
  setup.particles = 800;
  SUBCASE("below the elastic limit: one elastic wave") {
    setup.velocity = 0.05;  // km/s: σ ≈ ρ0 c_L V/2 = 0.43 GPa < the HEL, 0.58 GPa
    const hvsph::TwoWaveResult r = hvsph::simulate_elastic_plastic_impact(setup);
    REQUIRE(r.exact.elastic_only);
    const hvsph::Material& al = setup.target;
    CHECK(
        r.exact.plastic.stress ==
        doctest::Approx(al.rho0 * r.longitudinal_sound_speed * 0.5 * setup.velocity).epsilon(0.01));
    MESSAGE("speed ", r.elastic_precursor_speed, " km/s against c_L = ", r.longitudinal_sound_speed,
            "; stress ", r.elastic_precursor_stress, " GPa against ", r.exact.plastic.stress);
    CHECK(std::abs(r.elastic_precursor_speed / r.longitudinal_sound_speed - 1.0) < 0.01);
    CHECK(std::abs(r.elastic_precursor_stress / r.exact.plastic.stress - 1.0) < 0.03);
    CHECK(std::isnan(r.plastic_stress));
  }
  // the standard interaction with the deviator's pair terms, and the plate impacts' default
  // Riemann scheme with its contact solved for the normal stress (docs/physics.md §8, S10)
  SUBCASE("above it: the precursor carries the HEL ahead of the plastic wave (standard)") {
    setup.velocity = 0.5;
    check_two_waves(hvsph::simulate_elastic_plastic_impact(setup));
  }
  SUBCASE("above it, with riemann-hybrid-cd") {
    setup.velocity = 0.5;
    check_two_waves(hvsph::simulate_elastic_plastic_impact<hvsph::RiemannHybridCompression>(setup));
  }
  SUBCASE("above it, Steinberg-Guinan: G and Y stiffen with the pressure (standard)") {
    setup.velocity = 0.5;
    const hvsph::TwoWaveResult r =
        hvsph::simulate_elastic_plastic_impact<hvsph::Standard<>, hvsph::CubicBSpline,
                                               hvsph::SteinbergGuinan>(setup);
    REQUIRE(!r.exact.elastic_only);
    MESSAGE("precursor ", r.elastic_precursor_speed,
            " km/s against c_L(G0) = ", r.longitudinal_sound_speed, ", ",
            r.elastic_precursor_stress, " GPa against the model's HEL ", r.exact.elastic.stress,
            " (small strain, G0 and Y0: ", r.hugoniot_elastic_limit, "); plastic wave ",
            r.plastic_wave_speed, " km/s against ", r.exact_plastic_wave_speed, ", ",
            r.plastic_stress, " GPa against ", r.exact.plastic.stress);
    // The cause of the HEL's distance from Y0(1 - ν)/(1 - 2ν): G and Y grow by A p/χ^{1/3}
    // with the HEL's mean pressure, 2-3 % (eq. S12); against that formula the measured HEL is
    // 3.1 % high, against the model's own within 1 % (docs/validation.md, "Strength").
    CHECK(r.exact.elastic.stress / r.hugoniot_elastic_limit - 1.0 > 0.02);
    CHECK(r.exact.elastic.stress / r.hugoniot_elastic_limit - 1.0 < 0.03);
    CHECK(std::abs(r.elastic_precursor_speed / r.longitudinal_sound_speed - 1.0) < 0.01);
    CHECK(std::abs(r.elastic_precursor_stress / r.exact.elastic.stress - 1.0) < 0.03);
    CHECK(std::abs(r.plastic_wave_speed / r.exact_plastic_wave_speed - 1.0) < 0.02);
    CHECK(std::abs(r.plastic_stress / r.exact.plastic.stress - 1.0) < 0.02);
  }
  SUBCASE("two materials are refused: the exact solution is the symmetric impact's") {
    setup.flyer = hvsph::find_material("copper");
    CHECK(contains(what_of([&] { hvsph::simulate_elastic_plastic_impact(setup); }),
                   "got 'copper' and 'al6061-t6'"));
  }
}

}  // namespace HVSPH_UNITY_ID

// ctest-labels: unit acceptance
// Planar plate impact. Unit: the exact impact of analysis/hugoniot.hpp, symmetric 6061-T6 at
// 1 km/s against docs/physics.md §2 (p = 8.03 GPa, U_s = 5.94 km/s, ρ = 2.951 g/cm³); steel on
// aluminium with equal pressure and balanced mass and momentum fluxes across both shocks (and the
// mirror impact); the target's free-surface velocity from the release isentrope within 1 % of
// 2 u_p at 1 km/s and above it at 6.7 km/s (about 1.03 V, docs/physics.md §5); the inputs are
// validated. Acceptance: scene/plate_impact.hpp runs 6061-T6 on 6061-T6 at 1 and 6.7 km/s with
// the standard and the riemann interactions (400 target particles, h = 1.45 m/ρ): plateau
// pressure, particle velocity, shock speed and free-surface velocity within 2 % of the exact
// values. The first-order riemann scheme's plateau pressure at 6.7 km/s is a known miss (about
// -4.8 % at any resolution: its continuity equation through U*, seed eq. 11, leaves ρ 1.6 % below
// the particles' spacing behind a strong shock), checked as an expected failure beside the same
// run with the kinematic continuity of seed eq. (4), which meets the target.
#include <doctest/doctest.h>

#include <cmath>
#include <hvsph/analysis/hugoniot.hpp>
#include <hvsph/interaction/riemann_contact.hpp>
#include <hvsph/interaction/standard.hpp>
#include <hvsph/material/library.hpp>
#include <hvsph/scene/plate_impact.hpp>
#include <limits>
#include <map>
#include <string>
#include <utility>

#include "support.hpp"

#include "unity_namespace.hpp"

namespace HVSPH_UNITY_ID {

using hvsph::find_material;
using hvsph::Material;
using hvsph::planar_impact;
using hvsph::PlanarImpact;
using hvsph::PlateImpact;
using hvsph::PlateImpactResult;

namespace {

bool rel_close(double a, double b, double tolerance) {
  return std::abs(a - b) <= tolerance * std::abs(b);
}

const Material& al6061() { return find_material("al6061-t6"); }

//! The acceptance runs, each simulated once and shared by the test cases.
const PlateImpactResult& acceptance_run(const std::string& interaction, double velocity) {
  static std::map<std::pair<std::string, double>, PlateImpactResult> runs;
  const auto key = std::make_pair(interaction, velocity);
  auto it = runs.find(key);
  if (it == runs.end()) {
    PlateImpact setup;  // 6061-T6, 2 mm on 4 mm
    setup.velocity = velocity;
    setup.particles = 400;  // the example's default
    PlateImpactResult r;
    if (interaction == "riemann-kc") {
      r = hvsph::simulate_plate_impact<hvsph::RiemannKinematic>(setup);
    } else {
      r = hvsph::plate_impact_scheme(interaction).run(setup, PlateImpact::recommended_settings());
    }
    MESSAGE(interaction << " at " << velocity << " km/s, " << r.target_particles << " + "
                        << r.flyer_particles << " particles, " << r.steps << " steps, "
                        << r.wall_seconds << " s: p " << r.plateau_pressure << " GPa ("
                        << 100 * r.plateau_pressure_error() << " %), u_p " << r.particle_velocity
                        << " (" << 100 * r.particle_velocity_error() << " %), U_s " << r.shock_speed
                        << " (" << 100 * r.shock_speed_error() << " %), u_fs "
                        << r.free_surface_velocity << " (" << 100 * r.free_surface_velocity_error()
                        << " %)");
    it = runs.emplace(key, r).first;
  }
  return it->second;
}

}  // namespace

TEST_CASE("planar_impact: symmetric 6061-T6 at 1 km/s matches docs/physics.md §2") {
  const PlanarImpact x = planar_impact(al6061(), al6061(), 1.0);
  CHECK(x.interface_velocity == doctest::Approx(0.5).epsilon(1e-12));  // u_p = V/2
  CHECK(std::abs(x.pressure - 8.03) < 0.005);                          // 8.0279 GPa
  CHECK(x.target.shock_speed == doctest::Approx(5.94).epsilon(1e-12));
  CHECK(std::abs(x.target.density - 2.951) < 0.0005);  // 2.95144 g/cm³
  // The flyer is the mirror image: the same shocked state, its shock at V - U_s in the lab.
  CHECK(x.flyer.density == doctest::Approx(x.target.density).epsilon(1e-12));
  CHECK(x.flyer.shock_speed == doctest::Approx(1.0 - 5.94).epsilon(1e-12));
  CHECK(x.flyer.particle_velocity == x.interface_velocity);
  CHECK(x.target.specific_energy == doctest::Approx(0.125).epsilon(1e-12));  // ½ u_p²
}

TEST_CASE("planar_impact: steel on aluminium balances pressure, mass and momentum fluxes") {
  const Material& steel = find_material("steel");
  const double v = 1.0;
  const PlanarImpact x = planar_impact(steel, al6061(), v);
  const double u = x.interface_velocity;
  CHECK(u > 0.5 * v);  // the denser flyer keeps more than half its speed
  CHECK(u < v);
  // Pressure from each side's momentum jump p = ρ0 U_s Δu (lab frame: ahead v0, p = 0).
  const double p_target = al6061().rho0 * (x.target.shock_speed - 0.0) * (u - 0.0);
  const double p_flyer = steel.rho0 * (v - x.flyer.shock_speed) * (v - u);
  CHECK(p_flyer == doctest::Approx(p_target).epsilon(1e-12));
  CHECK(x.pressure == doctest::Approx(p_target).epsilon(1e-12));
  // Mass flux through each moving front: ρ0 (v0 - U) = ρ (u - U).
  CHECK(al6061().rho0 * (0.0 - x.target.shock_speed) ==
        doctest::Approx(x.target.density * (u - x.target.shock_speed)).epsilon(1e-12));
  CHECK(steel.rho0 * (v - x.flyer.shock_speed) ==
        doctest::Approx(x.flyer.density * (u - x.flyer.shock_speed)).epsilon(1e-12));
  // Momentum flux ρ w² + p with w the velocity relative to the front, equal on both sides.
  const auto flux = [](double rho, double w, double p) { return rho * w * w + p; };
  CHECK(
      flux(al6061().rho0, 0.0 - x.target.shock_speed, 0.0) ==
      doctest::Approx(flux(x.target.density, u - x.target.shock_speed, x.pressure)).epsilon(1e-12));
  CHECK(flux(steel.rho0, v - x.flyer.shock_speed, 0.0) ==
        doctest::Approx(flux(x.flyer.density, u - x.flyer.shock_speed, x.pressure)).epsilon(1e-12));
  // Linear Hugoniots: U_s = c0 + s Δu on each side.
  CHECK(x.target.shock_speed_material == doctest::Approx(al6061().c0 + al6061().s * u));
  CHECK(x.flyer.shock_speed_material == doctest::Approx(steel.c0 + steel.s * (v - u)));
  // The mirror impact (aluminium on steel) has the same pressure and interface speed V - u.
  const PlanarImpact mirror = planar_impact(al6061(), steel, v);
  CHECK(mirror.pressure == doctest::Approx(x.pressure).epsilon(1e-12));
  CHECK(mirror.interface_velocity == doctest::Approx(v - u).epsilon(1e-12));
}

TEST_CASE("planar_impact: free-surface velocity against the 2 u_p approximation") {
  const PlanarImpact slow = planar_impact(al6061(), al6061(), 1.0);
  CHECK(slow.free_surface_velocity_doubling == doctest::Approx(1.0).epsilon(1e-12));
  CHECK(slow.free_surface_velocity >= slow.free_surface_velocity_doubling);
  CHECK(rel_close(slow.free_surface_velocity, slow.free_surface_velocity_doubling, 0.01));

  const PlanarImpact fast = planar_impact(al6061(), al6061(), 6.7);
  CHECK(fast.free_surface_velocity > 1.01 * fast.free_surface_velocity_doubling);
  CHECK(std::abs(fast.free_surface_velocity / 6.7 - 1.03) < 0.01);  // docs/physics.md §5

  // The release ends at p = 0 below ρ0 (the shock left heat behind) and has converged in steps.
  const hvsph::MieGruneisen eos = al6061().eos();
  const hvsph::ReleaseToZeroPressure rel = fast.target_release;
  CHECK(rel.density < al6061().rho0);
  CHECK(std::abs(hvsph::MieGruneisen(eos.rho0, eos.c0, eos.s, eos.gamma0)
                     .state(rel.density, rel.specific_energy)
                     .pressure) < 1e-9);
  const hvsph::ReleaseToZeroPressure coarse =
      hvsph::release_to_zero_pressure(eos, fast.target.density, fast.target.specific_energy, 100);
  CHECK(coarse.velocity_gain == doctest::Approx(rel.velocity_gain).epsilon(1e-9));
  // A shock-free state at ρ0 with e = 0 has nothing to release.
  CHECK(hvsph::release_to_zero_pressure(eos, eos.rho0, 0.0).velocity_gain == 0.0);
}

TEST_CASE("planar_impact and PlateImpact validate their inputs, naming parameter and value") {
  const auto nan = std::numeric_limits<double>::quiet_NaN();
  const auto inf = std::numeric_limits<double>::infinity();
  std::string what = what_of([&] { planar_impact(al6061(), al6061(), 0.0); });
  CHECK(contains(what, "velocity"));
  CHECK(contains(what, "got 0"));
  CHECK(contains(what_of([&] { planar_impact(al6061(), al6061(), -1.0); }), "got -1"));
  CHECK(contains(what_of([&] { planar_impact(al6061(), al6061(), nan); }), "velocity"));
  CHECK(contains(what_of([&] { planar_impact(al6061(), al6061(), inf); }), "velocity"));
  Material bad = al6061();
  bad.c0 = -1.0;
  CHECK(contains(what_of([&] { planar_impact(bad, al6061(), 1.0); }), "flyer.c0"));

  PlateImpact setup;
  CHECK_NOTHROW(setup.validate());
  setup.particles = 5;
  what = what_of([&] { setup.validate(); });
  CHECK(contains(what, "particles"));
  CHECK(contains(what, "got 5"));
  setup = PlateImpact{};
  setup.flyer_thickness = 0.0;
  CHECK(contains(what_of([&] { setup.validate(); }), "flyer_thickness"));
  setup = PlateImpact{};
  setup.t_end = -1.0;
  CHECK(contains(what_of([&] { setup.validate(); }), "t_end"));
  CHECK(contains(what_of([] { hvsph::plate_impact_scheme("bogus"); }), "riemann2"));
}

TEST_CASE("PlateImpact: set-up and schedule") {
  PlateImpact setup;  // 2 mm on 4 mm, 400 particles
  CHECK(setup.flyer_particles() == 200);
  const hvsph::Particles<hvsph::Line> p = setup.build();
  REQUIRE(p.size() == 600);
  CHECK(p.x[0][0] == doctest::Approx(-0.005));  // the plates touch at x = 0
  CHECK(p.x[200][0] == doctest::Approx(0.005));
  CHECK(p.v[0][0] == 1.0);
  CHECK(p.v[200][0] == 0.0);
  CHECK(p.material[0] == 0);
  CHECK(p.material[599] == 1);
  const hvsph::PlateImpactSchedule s = setup.schedule();
  CHECK(s.breakout == doctest::Approx(4.0 / 5.94));
  CHECK(s.flyer_shock_transit == doctest::Approx(2.0 / 5.94));
  CHECK(s.plateau_time < s.flyer_shock_transit);
  CHECK(s.front_times.back() < s.breakout);
  CHECK(s.release_at_interface < s.breakout);  // but the release is far behind the shock
  CHECK(s.release_overtakes_shock > s.breakout);
  CHECK(s.t_end > s.free_surface_from);
  CHECK(s.free_surface_from > s.breakout);
  CHECK(s.t_end < s.release_arrival);
}

TEST_CASE("plate impact acceptance: 6061-T6 on 6061-T6, standard interaction") {
  for (const double v : {1.0, 6.7}) {
    CAPTURE(v);
    const PlateImpactResult& r = acceptance_run("standard", v);
    CHECK(std::abs(r.plateau_pressure_error()) <= 0.02);
    CHECK(std::abs(r.shock_speed_error()) <= 0.02);
    CHECK(std::abs(r.particle_velocity_error()) <= 0.02);
    CHECK(std::abs(r.free_surface_velocity_error()) <= 0.02);
    CHECK(r.plateau_samples >= 50);
    CHECK(r.front_times.size() == 8);
    CHECK(r.free_surface_samples >= 50);
    CHECK(r.energy_drift < 1e-3);
  }
}

TEST_CASE("plate impact acceptance: 6061-T6 on 6061-T6, riemann interaction") {
  for (const double v : {1.0, 6.7}) {
    CAPTURE(v);
    const PlateImpactResult& r = acceptance_run("riemann", v);
    CHECK(std::abs(r.shock_speed_error()) <= 0.02);
    CHECK(std::abs(r.particle_velocity_error()) <= 0.02);
    CHECK(std::abs(r.free_surface_velocity_error()) <= 0.02);
    CHECK(r.energy_drift < 1e-3);
  }
  CHECK(std::abs(acceptance_run("riemann", 1.0).plateau_pressure_error()) <= 0.02);
}

// Known miss, kept at the 2 % target: seed eq. (11) moves density through U*, whose pressure term
// leaves ρ about 1.6 % below the particles' spacing behind the 6.7 km/s shock, and the stiff
// Hugoniot turns that into about -4.8 % of pressure at 200 to 1600 target particles alike. The same
// run with the kinematic continuity of seed eq. (4) meets the target (next test case).
TEST_CASE("plate impact acceptance: riemann plateau pressure at 6.7 km/s (known miss)" *
          doctest::should_fail()) {
  CHECK(std::abs(acceptance_run("riemann", 6.7).plateau_pressure_error()) <= 0.02);
}

TEST_CASE("plate impact: riemann with kinematic continuity at 6.7 km/s") {
  const PlateImpactResult& r = acceptance_run("riemann-kc", 6.7);
  CHECK(std::abs(r.plateau_pressure_error()) <= 0.02);
  CHECK(std::abs(r.shock_speed_error()) <= 0.02);
}

// Issue 18: the hybrid density (sum inside, continuity at the free surfaces and the flyer/target
// interface), the two-shock contact solver and the compatible flux dissipating in compression
// only: every measured quantity within 1 % at 6.7 and 10 km/s, where the seed's scheme misses
// the plateau pressure by -4.8 % and -7.9 % (docs/validation.md, "Plate impact").
TEST_CASE("plate impact: riemann-hybrid-cd within 1 % at 6.7 and 10 km/s (issue 18)") {
  for (const double v : {6.7, 10.0}) {
    CAPTURE(v);
    const PlateImpactResult& r = acceptance_run("riemann-hybrid-cd", v);
    CHECK(std::abs(r.plateau_pressure_error()) <= 0.01);
    CHECK(std::abs(r.shock_speed_error()) <= 0.01);
    CHECK(std::abs(r.particle_velocity_error()) <= 0.01);
    CHECK(std::abs(r.free_surface_velocity_error()) <= 0.01);
    CHECK(r.plateau_samples >= 50);
    CHECK(r.energy_drift < 1e-4);
  }
}

TEST_CASE("plate impact: riemann-hybrid-cd, steel on 6061-T6 at 6.7 km/s within 1 %") {
  PlateImpact setup;
  setup.flyer = find_material("steel");
  setup.velocity = 6.7;
  const PlateImpactResult r = hvsph::simulate_plate_impact<hvsph::RiemannHybridCompression>(setup);
  MESSAGE("steel on 6061-T6, riemann-hybrid-cd: p "
          << 100 * r.plateau_pressure_error() << " %, U_s " << 100 * r.shock_speed_error()
          << " %, u_fs " << 100 * r.free_surface_velocity_error() << " %");
  CHECK(std::abs(r.plateau_pressure_error()) <= 0.01);
  CHECK(std::abs(r.shock_speed_error()) <= 0.01);
  CHECK(std::abs(r.free_surface_velocity_error()) <= 0.01);
  CHECK(r.energy_drift < 1e-4);
}

}  // namespace HVSPH_UNITY_ID

// The Taylor bar (include/hvsph/scene/taylor_bar.hpp; docs/validation.md, "Taylor bars"): the
// measurement of a bar's length and footprint on an undeformed lattice, and two coarse RZ runs
// (5 particles across the radius, Δ = 0.762 mm, riemann2, about 2 s each) that must shorten
// and mushroom the bar, keep it finite and its mass exact, bring it to rest, and land where this
// resolution genuinely lands: OFHC copper at 190 m/s 7.5 % long and its footprint 8.7 % wide
// (the goals, 3 % and 5 %, are missed: the validation table says why), 6061-T6 at
// 373 m/s within them. Label acceptance: ci-asan does not run it (83 s under the sanitizers).
// ctest-labels: unit acceptance
#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include <hvsph/dimension/axisymmetric.hpp>
#include <hvsph/dimension/cartesian.hpp>
#include <hvsph/scene/taylor_bar.hpp>

#include "unity_namespace.hpp"

namespace HVSPH_UNITY_ID {

namespace {

//! A copper bar whose length and diameter are multiples of 0.762 mm (30 and 10 spacings).
hvsph::TaylorShot lattice_bar() {
  constexpr double none = std::numeric_limits<double>::quiet_NaN();
  return {"lattice", "a bar of whole cells", "copper", 22.86, 7.62, 0.19, none, none, "none"};
}

hvsph::TaylorBarResult coarse(const char* shot) {
  hvsph::TaylorBarRun run;
  run.spacing = 0.762;
  return hvsph::simulate_taylor_bar<hvsph::Axisymmetric>(hvsph::find_taylor_shot(shot), run);
}

void check_run(const hvsph::TaylorBarResult& r) {
  CHECK(r.finite);
  CHECK(r.at_rest);
  CHECK(r.kinetic_fraction < 0.005);
  CHECK(r.mass_change < 1e-12);
  CHECK(r.energy_change < 1e-3);
  CHECK(r.length_ratio < 0.75);    // it shortens by a quarter or more,
  CHECK(r.footprint_ratio > 1.5);  // and its foot spreads by half or more,
  CHECK(r.max_plastic_strain > 1.0);
  CHECK(r.max_density_ratio < 1.05);  // a bar at rest is not left compressed
}

}  // namespace

TEST_CASE("a Taylor bar of whole cells measures L0 and D0 before the impact") {
  const hvsph::TaylorShot bar = lattice_bar();
  const double dx = 0.762;
  const auto rz = hvsph::measure_taylor_bar<hvsph::Axisymmetric>(
      hvsph::taylor_bar_particles<hvsph::Axisymmetric>(bar, dx));
  CHECK(rz.length == doctest::Approx(bar.length).epsilon(1e-12));
  CHECK(rz.footprint_diameter == doctest::Approx(bar.diameter).epsilon(1e-12));
  const auto space =
      hvsph::measure_taylor_bar<hvsph::Space>(hvsph::taylor_bar_particles<hvsph::Space>(bar, dx));
  CHECK(space.length == doctest::Approx(bar.length).epsilon(1e-12));
  MESSAGE("3D lattice footprint ", space.footprint_diameter, " mm for D0 = ", bar.diameter);
  // a cubic lattice's outermost cells lie between R - Δ and R - Δ/2 from the axis: the sectors'
  // largest extents overshoot D0 by up to Δ (0.476 mm here)
  CHECK(space.footprint_diameter > bar.diameter);
  CHECK(space.footprint_diameter < bar.diameter + dx);
}

TEST_CASE("measure_taylor_bar refuses an empty bar, naming it") {
  const hvsph::Particles<hvsph::Axisymmetric> none;
  CHECK_THROWS_WITH_AS(hvsph::measure_taylor_bar<hvsph::Axisymmetric>(none),
                       doctest::Contains("measure_taylor_bar"), std::invalid_argument);
}

TEST_CASE("Taylor bar, OFHC copper at 190 m/s in RZ at 5 particles a radius: the goals missed") {
  const hvsph::TaylorShot& shot = hvsph::find_taylor_shot("cu-190");
  const hvsph::TaylorBarResult r = coarse("cu-190");
  MESSAGE("cu-190, RZ, 0.762 mm: L_f/L0 ", r.length_ratio, " (measured ", shot.length_ratio,
          "), D_f/D0 ", r.footprint_ratio, " (measured ", shot.footprint_ratio, "), at rest at ",
          r.time, " us, ", r.steps, " steps, ", r.wall_seconds, " s");
  check_run(r);
  // The goals (length within 3 %, footprint within 5 %) are missed, at every spacing measured
  // (+7.5 to +8.9 % and +5.9 to +9.4 %, docs/validation.md, "Taylor bars"): the library's
  // Johnson-Cook copper, too stiff for this shot, while it lands Wilkins & Guinan's copper within
  // 1.5-2.1 %. Asserted as the expected failure it is, and bounded as this spacing gives it.
  const double length_error = r.length_ratio / shot.length_ratio - 1.0;
  const double footprint_error = r.footprint_ratio / shot.footprint_ratio - 1.0;
  CHECK(length_error > 0.03);
  CHECK(footprint_error > 0.05);
  CHECK(length_error < 0.08);
  CHECK(footprint_error < 0.10);
}

TEST_CASE("Taylor bar, 6061-T6 at 373 m/s in RZ at 5 particles a radius: within the goals") {
  const hvsph::TaylorShot& shot = hvsph::find_taylor_shot("al-wg-373");
  const hvsph::TaylorBarResult r = coarse("al-wg-373");
  MESSAGE("al-wg-373, RZ, 0.762 mm: L_f/L0 ", r.length_ratio, " (measured ", shot.length_ratio,
          "), D_f/D0 ", r.footprint_ratio, " (measured ", shot.footprint_ratio, "), at rest at ",
          r.time, " us, ", r.steps, " steps, ", r.wall_seconds, " s");
  check_run(r);
  CHECK(std::abs(r.length_ratio / shot.length_ratio - 1.0) < 0.03);
  CHECK(std::abs(r.footprint_ratio / shot.footprint_ratio - 1.0) < 0.05);
}

}  // namespace HVSPH_UNITY_ID

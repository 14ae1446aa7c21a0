// Debris clouds (scene/debris_cloud.hpp, analysis/debris_cloud.hpp): the mass quantiles and the
// fitted point velocities on hand-made samples; every seed case is a valid scene; and coarse
// runs of 4-1289 in RZ and 3D with each interaction stay finite with no particle across the
// axis, mass exact, axial momentum to round-off and total energy within 1e-3, and slow the
// projectile without stopping it; at the seed's 0.2 mm the centre of the projectile
// material moves within 5 % of Piekutowski's u_c2 for 4-1289 and 4-1291 (seed Table 1).
// ctest-labels: unit acceptance
#include <doctest/doctest.h>

#include "support.hpp"

#include <hvsph/hvsph.hpp>
#include <hvsph/analysis/debris_cloud.hpp>
#include <hvsph/dimension/axisymmetric.hpp>
#include <hvsph/scene/debris_cloud.hpp>

#include <cmath>

#include "unity_namespace.hpp"

namespace HVSPH_UNITY_ID {

TEST_CASE("weighted_quantile is the inverse of the mass-weighted distribution") {
  const std::vector<std::pair<double, double>> sample{{3.0, 1.0}, {1.0, 1.0}, {2.0, 2.0}};
  CHECK(hvsph::weighted_quantile(sample, 0.0) == 1.0);
  CHECK(hvsph::weighted_quantile(sample, 0.25) == 1.0);
  CHECK(hvsph::weighted_quantile(sample, 0.5) == 2.0);
  CHECK(hvsph::weighted_quantile(sample, 0.75) == 2.0);
  CHECK(hvsph::weighted_quantile(sample, 0.76) == 3.0);
  CHECK(contains(what_of([&] { hvsph::weighted_quantile(sample, 1.5); }), "q must be in [0, 1]"));
  CHECK(contains(what_of([] { hvsph::weighted_quantile({}, 0.5); }), "empty"));
}

TEST_CASE("fitted_velocity is the least-squares slope") {
  CHECK(hvsph::fitted_velocity({0.0, 1.0, 2.0, 3.0}, {1.0, 3.0, 5.0, 7.0}) == doctest::Approx(2.0));
  CHECK(hvsph::fitted_velocity({0.0, 1.0, 2.0}, {0.0, 1.1, 1.9}) == doctest::Approx(0.95));
  CHECK(contains(what_of([] { hvsph::fitted_velocity({1.0}, {1.0}); }), "samples"));
}

TEST_CASE("cloud_points: debris beyond the plate, quantiles of the projectile's mass") {
  hvsph::Particles<hvsph::Axisymmetric> p;
  // projectile material (0) at z = 1..4, plate material (1) at z = -1 (ejecta) and 5 (bubble)
  for (int k = 1; k <= 4; ++k) p.add({double(k), 1.0}, {double(k), 0.0}, 1.0, 1.0, 0.0, 0);
  p.add({-1.0, 1.0}, {-1.0, 0.0}, 1.0, 1.0, 0.0, 1);
  p.add({5.0, 1.0}, {5.0, 0.0}, 1.0, 1.0, 0.0, 1);
  const auto c = hvsph::cloud_points(p, 0.0, 0.5, 0);
  CHECK(c.debris_mass == 5.0);
  CHECK(c.front == 5.0);
  CHECK(c.centre == 2.0);
  CHECK(c.rear == 1.0);
  CHECK(c.projectile_centre == doctest::Approx(2.5));
  CHECK(c.debris_centre == doctest::Approx(3.0));
  CHECK(c.debris_velocity == doctest::Approx(3.0));
}

TEST_CASE("every seed case is a valid scene at 0.2 mm") {
  CHECK(hvsph::debris_cloud_cases().size() == 11);
  for (const auto& c : hvsph::debris_cloud_cases()) {
    CAPTURE(c.name);
    CHECK_NOTHROW(c.scene.validate());
    CHECK(c.scene.t_end == 7.2);
  }
  CHECK(hvsph::debris_cloud_case("4-1289").experiment->centre == 6.4);
  CHECK(contains(what_of([] { hvsph::debris_cloud_case("4-9999"); }), "unknown case '4-9999'"));
  hvsph::DebrisCloud thin = hvsph::debris_cloud_case("4-1289").scene;
  thin.plate_thickness = 0.1;
  CHECK(contains(what_of([&] { thin.validate(); }), "thickness must be >= spacing 0.2, got 0.1"));
  hvsph::DebrisCloud shape = thin;
  shape.projectile_shape = "cube";
  CHECK(contains(what_of([&] { shape.validate(); }), "projectile must be sphere, cylinder"));
}

namespace {

template <class D, class I>
void check_coarse_cloud(double spacing) {
  hvsph::DebrisCloud scene = hvsph::debris_cloud_case("4-1289").scene;
  scene.spacing = spacing;
  scene.plate_thickness = 2.0 * spacing;
  bool axis_ok = true;
  const auto result =
      hvsph::simulate_debris_cloud<D, I>(scene, 2, [&](const auto& solver, double, int) {
        const auto& p = solver.particles();
        for (std::size_t i = 0; i < p.size(); ++i) {
          if constexpr (D::has_axis) axis_ok = axis_ok && p.x[i][1] >= 0.0;
          axis_ok = axis_ok && p.x[i].allFinite() && p.rho[i] > 0.0 && std::isfinite(p.e[i]);
        }
      });
  MESSAGE(result.particles << " particles, " << result.steps << " steps: u_c1 "
                           << result.velocities.front << ", u_c2 " << result.velocities.centre
                           << ", u_c4 " << result.velocities.rear);
  CHECK(axis_ok);
  CHECK(result.final.mass == doctest::Approx(result.initial.mass).epsilon(1e-14));
  CHECK(std::abs(result.final.momentum[0] / result.initial.momentum[0] - 1.0) <= 1e-12);
  CHECK(hvsph::relative_change(result.initial.total_energy(), result.final.total_energy()) <= 1e-3);
  // The plate slows the projectile material but does not stop it (the plate is two particles,
  // a quarter to a half of the projectile's mass per area) and never speeds it up.
  CHECK(result.velocities.projectile_centre > 0.5 * scene.velocity);
  CHECK(result.velocities.projectile_centre < scene.velocity);
}

}  // namespace

TEST_CASE_TEMPLATE("a coarse 4-1289 in RZ stays physical and conservative", I, hvsph::Standard<>,
                   hvsph::RiemannNoCohesion, hvsph::Riemann2NoCohesion) {
  check_coarse_cloud<hvsph::Axisymmetric, I>(0.6);
}

TEST_CASE("a coarse 4-1289 in 3D stays physical and conservative") {
  check_coarse_cloud<hvsph::Space, hvsph::RiemannNoCohesion>(1.2);
}

TEST_CASE("4-1289 and 4-1291 in RZ at 0.2 mm, riemann-nc: u_c2 within 5 % of the experiment") {
  // The front and rear points of the same runs miss 5 % (docs/validation.md): reported there.
  for (const char* name : {"4-1289", "4-1291"}) {
    const auto& c = hvsph::debris_cloud_case(name);
    const auto r = hvsph::simulate_debris_cloud<hvsph::Axisymmetric, hvsph::RiemannNoCohesion>(
        c.scene, 1, [](const auto&, double, int) {});
    MESSAGE(std::string(name) << ": u_c1 " << r.velocities.front << ", u_c2 " << r.velocities.centre
                              << ", u_c4 " << r.velocities.rear << " km/s");
    CHECK(r.velocities.centre == doctest::Approx(c.experiment->centre).epsilon(0.05));
    CHECK(r.final.mass == doctest::Approx(r.initial.mass).epsilon(1e-14));
    CHECK(hvsph::relative_change(r.initial.total_energy(), r.final.total_energy()) <= 1e-3);
  }
}

}  // namespace HVSPH_UNITY_ID

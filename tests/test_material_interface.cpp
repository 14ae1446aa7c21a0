// Two materials in one run: a 2024-T4 cylinder striking a 6061-T6 cylinder face on at 6.7 km/s
// in RZ. Neither interaction lets the materials interpenetrate: along every radial row, no
// projectile particle gets more than one spacing past the plate's rearmost particle of that row,
// and the shocked plate's pressure is the impedance-match value of the two Hugoniots within 5 %
// (the Riemann contact weighs the two materials' impedances).
#include <doctest/doctest.h>

#include <hvsph/hvsph.hpp>
#include <hvsph/analysis/hugoniot.hpp>
#include <hvsph/dimension/axisymmetric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "unity_namespace.hpp"

namespace HVSPH_UNITY_ID {

namespace {

template <class I>
void check_interface() {
  const double spacing = 0.2, velocity = 6.7;
  const auto& al2024 = hvsph::find_material("al2024-t4");
  const auto& al6061 = hvsph::find_material("al6061-t6");
  auto particles = hvsph::impact_scene<hvsph::Axisymmetric>(
      hvsph::Cylinder{6.0, 2.0}, hvsph::Plate{2.0, 3.0}, velocity, al2024, al6061, spacing);
  hvsph::SolverSettings settings;
  settings.eta = 1.3;
  hvsph::Solver<hvsph::Axisymmetric, hvsph::CubicBSpline, I, hvsph::MieGruneisen> solver(
      std::move(particles), {al2024.eos(), al6061.eos()}, I{}, settings);
  solver.run_until(0.15);  // the shocks have run ~1.4 mm into each body
  const auto& p = solver.particles();
  // per radial row: the projectile's foremost and the plate's rearmost particle
  std::map<long, std::pair<double, double>> rows;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const long row = std::lround(p.x[i][1] / spacing - 0.5);
    auto [it, fresh] = rows.try_emplace(row, -std::numeric_limits<double>::infinity(),
                                        std::numeric_limits<double>::infinity());
    if (p.material[i] == 0)
      it->second.first = std::max(it->second.first, p.x[i][0]);
    else
      it->second.second = std::min(it->second.second, p.x[i][0]);
  }
  double worst = -std::numeric_limits<double>::infinity();
  for (const auto& [row, z] : rows) {
    if (row < 10) worst = std::max(worst, z.first - z.second);  // away from the bodies' edge
  }
  MESSAGE("deepest projectile particle past the plate's rear of its row: " << worst / spacing
                                                                           << " spacings");
  CHECK(worst < spacing);
  // Pressure of the shocked plate near the axis, between the contact (at u t) and the plate's
  // shock (at U_s t), against the impedance match of the two Hugoniots.
  const auto exact = hvsph::planar_impact(al2024, al6061, velocity);
  const double contact = exact.interface_velocity * solver.time();
  double pressure = 0.0;
  int count = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.material[i] == 1 && p.x[i][1] < 1.0 && p.x[i][0] > contact + 0.2 &&
        p.x[i][0] < contact + 0.6) {
      pressure += solver.pressure(i);
      ++count;
    }
  }
  REQUIRE(count > 0);
  MESSAGE("interface pressure " << pressure / count << " GPa, impedance match " << exact.pressure);
  CHECK(pressure / count == doctest::Approx(exact.pressure).epsilon(0.05));
}

}  // namespace

TEST_CASE_TEMPLATE("two materials do not interpenetrate and meet at the impedance-match pressure",
                   I, hvsph::Standard<>, hvsph::RiemannKinematicNoCohesion) {
  check_interface<I>();
}

// Known miss, kept at 5 %: with the seed's continuity (eq. 11) the shocked density, and with it
// the pressure, ends low behind a strong shock (8.5 % here, 0.15 µs after contact; 4.8 % in the
// steady 1D plate impact, docs/validation.md). The materials still do not interpenetrate.
TEST_CASE("riemann (seed continuity): interface pressure at 6.7 km/s (known miss)" *
          doctest::should_fail()) {
  check_interface<hvsph::RiemannNoCohesion>();
}

}  // namespace HVSPH_UNITY_ID

// ctest-labels: stability slow
// (`slow`: the RZ impacts take about half a minute in Release, too long for the sanitizer run)
// Mie-Grüneisen stress cases in RZ (issue 4's stress suite, last bullet), each with the four
// interactions the RZ impacts run (the debris clouds' set, examples/debris_cloud.cpp: standard,
// riemann, riemann-kc and riemann2, the Riemann ones with p* ≥ min(p_i, p_j), NoContactCohesion,
// as every RZ impact in hvsph runs them), on the impact scenes of scene/bodies.hpp (rings on the
// lattice r = (l + ½)Δ, η = 1.3, debris_cloud_settings()):
//   - steel on aluminium: a steel cylinder (Ø 6 × 2 mm) on a 6061-T6 plate (2 × 3 mm), Δ = 0.2
//     mm, 6.7 km/s, 0.15 µs after contact: the pressure of the shocked plate near the axis against
//     the two-material impedance match (analysis/hugoniot.hpp; measured as
//     test_material_interface.cpp does);
//   - plates one and two particles thick: the seed's 9.6 mm 2024-T4 sphere at 6.68 km/s on 6061-T6
//     plates of 0.4 and 0.8 mm at Δ = 0.4 mm (the 0.8 mm plate is shot 4-1289's), to 3 µs;
//   - a projectile with a row of particles on the axis: scene/bodies.hpp never puts a ring at
//     r = 0 (its rings are cell centres), so the cylinder (Ø 4 × 2 mm, Δ = 0.2) is built by hand
//     on the lattice r = lΔ. With the row exactly at r = 0 the solver cannot start (a ring of
//     radius 0 has planar mass m/(2π r) = ∞, so h = ∞): kept as an asserted failure. With the
//     row at r = 1e-6 Δ (ring mass 2π r ρ Δ², the planar mass ρΔ² of every other row) every
//     interaction fails too (asserted: the pair mass of Axisymmetric diverges as 1/r); at r = 0.2 Δ
//     it runs;
//   - the debris clouds of seed §5.3 at 3 km/s (plugging) and 10 km/s (debris_cloud_cases() "v3",
//     "v10"), coarse: Δ = 0.8 mm, 7.2 µs.
// For every (case, interaction) that runs through, after every step: every field finite, ρ > 0,
// c > 0, no ring at r < 0, e above its floor (mg::energy_floor), p ≥ p_min, and, in the rows
// within half the projectile's radius of the axis, no projectile particle more than one spacing
// past the foremost plate particle of its row; at the end mass exact to 1e-14 and axial momentum
// and total energy within the case's bounds (closed systems: the exact change is 0; bounds 1.25 ×
// the worst measured over the interactions; momentum 1e-13, round-off).
//
// Regenerate the table of docs/stability.md with
//   OMP_NUM_THREADS=1 ctest --test-dir <build> -V -R test_stability_mg_rz
#include <doctest/doctest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <hvsph/analysis/hugoniot.hpp>
#include <hvsph/scene/bodies.hpp>
#include <hvsph/scene/debris_cloud.hpp>
#include <initializer_list>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include "mg_stability.hpp"

#include "unity_namespace.hpp"

namespace HVSPH_UNITY_ID {

namespace {

using hvsph::Axisymmetric;
using RingParticles = hvsph::Particles<Axisymmetric>;

//! An RZ impact: its particles (projectile material 0, plate material 1), materials, spacing, end
//! time after contact and where interpenetration is watched.
struct RzCase {
  RingParticles particles;
  std::vector<hvsph::MieGruneisen> materials;
  double spacing = 0.0;
  double contact = 0.0;  //!< time of first contact
  double t_end = 0.0;    //!< after contact
  double rows_within = 0.0;
};

//! A run and its final state.
struct RzRun {
  mg::Outcome o;
  RingParticles p;
  std::vector<double> pressure;
  double time = 0.0;
};

template <class I>
RzRun run_rz(const RzCase& c) {
  RzRun out;
  mg::Outcome& o = out.o;
  o.particles = c.particles.size();
  const auto start = std::chrono::steady_clock::now();
  try {
    hvsph::Solver<Axisymmetric, hvsph::CubicBSpline, I, hvsph::MieGruneisen> solver(
        c.particles, c.materials, I{}, mg::with_collapse_limit(hvsph::debris_cloud_settings()));
    const auto before = solver.budget();
    double first_dt = 0.0;
    try {
      solver.run_until(c.contact + c.t_end, [&](const auto& s, const hvsph::TimeStepInfo& info) {
        if (first_dt == 0.0) first_dt = info.dt;
        mg::watch(o, s, info, first_dt, c.spacing, c.rows_within, true);
      });
    } catch (const std::exception& e) {
      o.faulted = true;
      o.fault = e.what();
    }
    o.steps = solver.steps();
    mg::fill_budgets(o, before, solver.budget());
    out.p = solver.particles();
    out.pressure = solver.pressures(out.p);
    out.time = solver.time();
  } catch (const std::exception& e) {  // the solver refused to start
    o.faulted = true;
    o.fault = e.what();
  }
  o.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

struct Runner {
  const char* name;
  RzRun (*run)(const RzCase&);
};
const std::vector<Runner> runners{
    {"standard", &run_rz<hvsph::Standard<>>},
    {"riemann", &run_rz<hvsph::RiemannNoCohesion>},
    {"riemann-kc", &run_rz<hvsph::RiemannKinematicNoCohesion>},
    {"riemann2", &run_rz<hvsph::Riemann2NoCohesion>},
};

//! Mass-weighted mean axial velocity of the projectile material (0).
double projectile_velocity(const RingParticles& p) {
  double m = 0.0, mv = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.material[i] != 0) continue;
    m += p.m[i];
    mv += p.m[i] * p.v[i][0];
  }
  return mv / m;
}

//! Runs every interaction on `c` once, printing a table row per run with `measure`'s text.
template <class Measure>
std::map<std::string, RzRun> run_all(const std::string& name, const RzCase& c, Measure measure) {
  mg::one_thread();
  std::map<std::string, RzRun> runs;
  for (const Runner& r : runners) {
    RzRun run = r.run(c);
    MESSAGE(mg::row(name, r.name, run.o, run.o.faulted ? std::string() : measure(run)));
    runs.emplace(r.name, std::move(run));
  }
  return runs;
}

const hvsph::Material& material(const char* name) { return hvsph::find_material(name); }

//! An impact scene of bodies.hpp: `projectile` of `projectile_material` at `velocity` on a plate
//! of 6061-T6, half a spacing apart.
RzCase impact(const hvsph::ProjectileShape& projectile, const hvsph::Plate& plate, double velocity,
              const char* projectile_material, double spacing, double t_end) {
  RzCase c;
  const hvsph::Material& a = material(projectile_material);
  const hvsph::Material& b = material("al6061-t6");
  c.particles =
      hvsph::impact_scene<Axisymmetric>(projectile, plate, velocity, a, b, spacing, 0.5 * spacing);
  c.materials = {a.eos(), b.eos()};
  c.spacing = spacing;
  c.contact = 0.5 * spacing / velocity;
  c.t_end = t_end;
  c.rows_within = 0.5 * projectile.radial_extent();
  return c;
}

//! The checks of one (case, interaction): check_health (or the documented fault), then
//! mg::check_mg with the documented failures of the energy floor asserted.
bool check_run(const std::map<std::string, RzRun>& runs, const char* interaction,
               const mg::Budgets& b, const char* fault = nullptr, bool floor_holds = true) {
  CAPTURE(std::string(interaction));
  const RzRun& run = runs.at(interaction);
  if (!check_health(run.o, fault)) return false;
  mg::check_mg(run.o, b, true, floor_holds);
  return true;
}

//! Whether `name` is one of `names`.
bool among(const char* name, std::initializer_list<const char*> names) {
  for (const char* n : names) {
    if (std::string(n) == name) return true;
  }
  return false;
}

const std::initializer_list<const char*> interactions{"standard", "riemann", "riemann-kc",
                                                      "riemann2"};

}  // namespace

//! Mean pressure of the shocked plate near the axis (r < 1 mm), between 0.2 and 0.6 mm ahead of
//! where the contact would be (u t after contact), as test_material_interface.cpp measures it.
double plate_pressure(const RzRun& run, double contact_time, double interface_velocity) {
  const double contact = interface_velocity * (run.time - contact_time);
  double sum = 0.0;
  int count = 0;
  for (std::size_t i = 0; i < run.p.size(); ++i) {
    if (run.p.material[i] == 1 && run.p.x[i][1] < 1.0 && run.p.x[i][0] > contact + 0.2 &&
        run.p.x[i][0] < contact + 0.6) {
      sum += run.pressure[i];
      ++count;
    }
  }
  return count > 0 ? sum / count : mg::nan;
}

// Measured (one OpenMP thread, g++ 12 Release): p (impedance match 139.2 GPa), ΔE, steps.
//   standard   +1.7 %   9.0e-6   70
//   riemann   -12.3 %   8.0e-6   70   (continuity through U*: ρ low behind the shock)
//   riemann-kc +2.2 %   8.8e-6   73   e < floor: -3.06 MJ/kg in a compressed steel ring
//   riemann2   -6.8 %   1.6e-5   85   e < floor: -0.021 MJ/kg at the plate's free rear corner
// The goal is the 5 % of test_material_interface.cpp; the misses are asserted as misses.
TEST_CASE("mg RZ: steel cylinder on a 6061-T6 plate, contact pressure") {
  const double v = 6.7;
  const RzCase c = impact(hvsph::Cylinder{6.0, 2.0}, hvsph::Plate{2.0, 3.0}, v, "steel", 0.2, 0.15);
  const hvsph::PlanarImpact exact =
      hvsph::planar_impact(material("steel"), material("al6061-t6"), v);
  const auto runs = run_all("steel/Al RZ 6.7", c, [&](const RzRun& run) {
    const double p = plate_pressure(run, c.contact, exact.interface_velocity);
    std::ostringstream m;
    m.precision(3);
    m << "p " << p << " (" << exact.pressure << ") " << 100 * (p / exact.pressure - 1) << " %";
    return m.str();
  });
  const mg::Budgets b{1e-13, 2e-5};
  const std::map<std::string, double> bound{
      {"standard", 0.05}, {"riemann", 0.154}, {"riemann-kc", 0.05}, {"riemann2", 0.085}};
  for (const char* name : interactions) {
    if (!check_run(runs, name, b, nullptr, !among(name, {"riemann-kc", "riemann2"}))) continue;
    const double error =
        plate_pressure(runs.at(name), c.contact, exact.interface_velocity) / exact.pressure - 1.0;
    CHECK(std::abs(error) <= bound.at(name));
    if (bound.at(name) > 0.05) CHECK(std::abs(error) > 0.05);  // the documented miss
  }
}

TEST_CASE("mg RZ: plates one and two particles thick, 9.6 mm sphere at 6.68 km/s") {
  const double v = 6.68, spacing = 0.4;
  for (const int layers : {1, 2}) {
    const RzCase c = impact(hvsph::Sphere{9.6}, hvsph::Plate{layers * spacing, 14.4}, v,
                            "al2024-t4", spacing, 3.0);
    const auto runs =
        run_all("plate " + std::to_string(layers) + " particle(s)", c, [&](const RzRun& run) {
          std::ostringstream m;
          m.precision(3);
          m << "projectile v̄ " << projectile_velocity(run.p) << " (V " << v << ")";
          return m.str();
        });
    CAPTURE(layers);
    // Measured ΔE ≤ 7.0e-6 (one particle), 1.3e-5 (two); the two-particle plate takes riemann-kc
    // (-3.2 MJ/kg, a compressed projectile ring) and riemann2 (-0.18, a plate ring at the rim)
    // below the energy floor (documented failures).
    const mg::Budgets b{1e-13, layers == 1 ? 8.8e-6 : 1.6e-5};
    for (const char* name : interactions) {
      const bool floor_holds = layers == 1 || !among(name, {"riemann-kc", "riemann2"});
      if (!check_run(runs, name, b, nullptr, floor_holds)) continue;
      // The plate takes momentum from the projectile but cannot stop it (its mass per area is
      // 1/25 (0.4 mm) and 1/12 (0.8 mm) of the sphere's on the axis): measured 6.05-6.37.
      const double u = projectile_velocity(runs.at(name).p);
      CHECK(u < v);
      CHECK(u > 0.8 * v);
    }
  }
}

namespace {

//! A 2024-T4 cylinder (Ø 4 × 2 mm, Δ = 0.2) on the lattice r = lΔ, l = 0 … 10, built by hand,
//! its axis row at r = axis_r (ring mass 2π r ρ Δ² on every row), 6.7 km/s on a 6061-T6 plate
//! (2 × 3 mm) half a spacing away; 0.3 µs after contact.
RzCase on_axis(double axis_r) {
  const double spacing = 0.2, v = 6.7;
  RzCase c =
      impact(hvsph::Cylinder{4.0, 2.0}, hvsph::Plate{2.0, 3.0}, v, "al2024-t4", spacing, 0.3);
  RingParticles p;
  const double rho = material("al2024-t4").rho0;
  for (int k = 0; k < 10; ++k) {
    const double z = -0.5 * spacing - (k + 0.5) * spacing;
    for (int l = 0; l <= 10; ++l) {
      const double r = l == 0 ? axis_r : l * spacing;
      // the axis row's ring mass with r = 0 would be 0; it gets the cell [0, Δ/2]'s π(Δ/2)² Δ ρ
      const double m = l == 0 && axis_r == 0.0
                           ? std::numbers::pi * 0.25 * spacing * spacing * spacing * rho
                           : Axisymmetric::ring_mass(rho, r, spacing * spacing);
      p.add({z, r}, {v, 0.0}, m, rho, 0.0, 0);
    }
  }
  for (std::size_t i = 0; i < c.particles.size(); ++i) {  // the plate of the impact scene
    if (c.particles.material[i] != 1) continue;
    p.add(c.particles.x[i], c.particles.v[i], c.particles.m[i], c.particles.rho[i],
          c.particles.e[i], 1);
  }
  c.particles = std::move(p);
  return c;
}

}  // namespace

// Measured (one OpenMP thread): a row at r = 0 is refused before any work (a ring of mass m
// there would have the planar mass m/(2π·0); Solver names the particle and its radius).
// Axisymmetric::pair_mass regularises each 1/r as 1/max(r, h/4), like the hoop terms: before
// that, the weights m_j (1/r_i + 1/r_j)/(4π) → ∞ stopped every interaction within 2-100 steps
// at r = 1e-6 Δ, and standard failed (ρ < 0) for r ≤ 0.05 Δ. Now (HVSPH_AXIS_PROBE=1 scans the
// row's radius) every interaction runs through from r = 0.01 Δ to 0.4 Δ; standard and riemann
// keep e above the floor from 0.05 Δ (at 0.01 Δ: -0.64 and -1.0 MJ/kg); riemann-kc goes below
// it everywhere (-5 to -24 MJ/kg), riemann2 below 0.2 Δ and at 0.3-0.4 Δ (-0.26 to -4.2). At
// r = 1e-6 Δ (ring mass 2π r ρ Δ² ≈ 0 with the planar mass ρΔ² of a full row) every interaction
// still fails, after 500-16000 steps (standard ρ < 0, the Riemann schemes a collapsing step).
TEST_CASE("mg RZ: a projectile with a row of particles on the axis") {
  const auto nothing = [](const RzRun&) { return std::string(); };
  const mg::Budgets none{0, 0};
  // Exactly at r = 0: refused at construction, naming the particle's radius.
  const auto exact_axis = run_all("on-axis r = 0", on_axis(0.0), nothing);
  for (const char* name : interactions) {
    check_run(exact_axis, name, none, "particles.x[0] radius r must be > 0");
  }
  // At r = 1e-6 Δ: every interaction stops with a SimulationFault (a diagnostic, no NaN).
  const auto near_axis = run_all("on-axis r = 1e-6 Δ", on_axis(1e-6 * 0.2), nothing);
  for (const char* name : interactions) {
    check_run(near_axis, name, none, "Solver: step");
    CHECK(near_axis.at(name).o.steps >
          120);  // it failed within 100 steps before pair_mass was regularised
  }
  if (std::getenv("HVSPH_AXIS_PROBE") != nullptr) {  // the scan of the comment above
    for (const double f : {0.01, 0.05, 0.1, 0.2, 0.3, 0.4}) {
      run_all("probe: axis row at r = " + std::to_string(f) + " Δ", on_axis(f * 0.2), nothing);
    }
  }
  // At r = 0.2 Δ: runs; no ring crosses the axis (reflected there), every field finite.
  const RzCase c = on_axis(0.2 * 0.2);
  const auto runs = run_all("on-axis r = 0.2 Δ", c, [](const RzRun& run) {
    double r_min = mg::inf;
    for (std::size_t i = 0; i < run.p.size(); ++i) r_min = std::min(r_min, run.p.x[i][1]);
    std::ostringstream m;
    m.precision(3);
    m << "min r at the end " << r_min << " mm, projectile v̄ " << projectile_velocity(run.p);
    return m.str();
  });
  const mg::Budgets b{1e-13, 6.6e-5};  // measured ΔE ≤ 5.3e-5
  for (const char* name : interactions) {
    check_run(runs, name, b, nullptr, !among(name, {"riemann-kc"}));
  }
}

TEST_CASE("mg RZ: debris clouds at 3 km/s (plugging) and 10 km/s, coarse") {
  for (const char* name : {"v3", "v10"}) {
    const hvsph::DebrisCloud& s = hvsph::debris_cloud_case(name).scene;
    const RzCase c = impact(s.shape(), hvsph::Plate{s.plate_thickness, s.resolved_plate_radius()},
                            s.velocity, s.projectile_material.c_str(), 0.8, s.t_end);
    const auto runs = run_all(std::string("debris ") + name, c, [&](const RzRun& run) {
      std::ostringstream m;
      m.precision(3);
      m << "projectile v̄ " << projectile_velocity(run.p) << " (V " << s.velocity << ")";
      return m.str();
    });
    CAPTURE(std::string(name));
    // Measured ΔE ≤ 1.6e-5 (v3), 2.4e-5 (v10); riemann-kc (-1.7, -5.6 MJ/kg in compressed
    // projectile rings) and riemann2 (-0.027, -0.0044 in plate rings) go below the energy floor.
    const mg::Budgets b{1e-13, std::string(name) == "v3" ? 1.9e-5 : 3e-5};
    for (const char* interaction : interactions) {
      if (!check_run(runs, interaction, b, nullptr,
                     !among(interaction, {"riemann-kc", "riemann2"})))
        continue;
      const double u = projectile_velocity(runs.at(interaction).p);
      CHECK(u < s.velocity);
      CHECK(u > 0.5 * s.velocity);
    }
  }
}

}  // namespace HVSPH_UNITY_ID

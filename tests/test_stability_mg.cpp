// ctest-labels: stability
// Mie-Grüneisen stress cases in 1D (issue 4's stress suite, last bullet), with every interaction
// of hvsph::plate_impact_schemes() (standard, riemann, riemann-kc, riemann2, and issue 18's
// riemann-sum, riemann-hybrid-nc, riemann-hybrid-cd), on the plate impact
// of scene/plate_impact.hpp (flyer 2 mm on target 4 mm, both faces free, h = 1.45 m/ρ):
//   - plate impact at 10 km/s, 6061-T6 on 6061-T6 and 2024-T4 on 6061-T6: plateau pressure,
//     particle velocity and target shock speed against the exact impedance match on the linear
//     Hugoniots (analysis/hugoniot.hpp, Meyers 1994 ch. 4), and the rear free-surface velocity
//     after breakout against the exact release along the isentrope (Zel'dovich & Raizer 1967
//     ch. I; ≈ 2 u_p, Walsh & Christian 1955);
//   - expansion into vacuum of a shocked plate at 1 km/s: the free surface against the exact
//     release, no particle below its tensile cut-off p_min, and spall (a gap in the target) where
//     the release from the flyer's rear and from the target's rear meet;
//   - steel on 6061-T6 at 6.7 km/s (acoustic impedance ratio ρ0 c0 2.6): the contact pressure
//   against the
//     two-material impedance match.
// For every (case, interaction) that runs through, after every step: every field finite, ρ > 0,
// c > 0, e above its floor (mg::energy_floor: -p_min²/(2 ρ0² c0²)), p ≥ p_min, the foremost
// flyer particle less than one spacing past the rearmost target particle; and at the end mass
// exact to 1e-14, and axial momentum and total energy within the case's bounds. Both outer faces
// are free and nothing is held, so the exact budgets are ΔP = ΔE = 0; the bounds are 1.25 × the
// worst measured over the interactions (the table below). Accuracy bounds: the project's goal
// for plate impacts (2 % at 1 and 6.7 km/s, test_plate_impact.cpp) where a run meets it; where
// it does not, the measured error is asserted within 1.25 × itself and the miss itself is
// asserted (|error| > 2 %), so that a change either way shows. A documented failure of the
// energy floor is asserted to be still there.
//
// Regenerate the table of docs/stability.md ("Mie-Grüneisen cases") with
//   OMP_NUM_THREADS=1 ctest --test-dir <build> -V -R test_stability_mg
// (one MESSAGE line per row, markdown). The runs use one OpenMP thread.
#include <doctest/doctest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <hvsph/analysis/hugoniot.hpp>
#include <hvsph/scene/plate_impact.hpp>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "mg_stability.hpp"

#include "unity_namespace.hpp"

namespace HVSPH_UNITY_ID {

namespace {

using hvsph::Line;
using hvsph::PlateImpact;

//! A plate run: the shared outcome and what the plate measurement gave.
struct PlateOutcome {
  mg::Outcome o;
  hvsph::PlateImpactResult r;
  //! Spall: the largest gap between neighbouring target particles at the end, over the median
  //! gap, and where it lies in the undisturbed target (Lagrangian, mm from the impact face).
  double spall_gap_ratio = mg::nan;
  double spall_at = mg::nan;
  double spall_expected = mg::nan;  //!< where the two release heads meet (see run_plate)
};

//! Runs a plate impact with interaction I as simulate_plate_impact does (its schedule and its
//! measurements: plate_impact.hpp's detail functions), watching every step (mg::watch); with
//! `spall_time_factor` > 0, continues to that multiple of the time the release heads meet and
//! measures the spall gap.
template <class I>
PlateOutcome run_plate(const PlateImpact& setup, double spall_time_factor = 0.0) {
  PlateOutcome out;
  mg::Outcome& o = out.o;
  hvsph::PlateImpactResult& r = out.r;
  const hvsph::SolverSettings settings =
      mg::with_collapse_limit(PlateImpact::recommended_settings());
  const hvsph::PlateImpactMeasurement measurement;
  r.exact = setup.exact();
  r.schedule = setup.schedule();
  r.t_end = r.schedule.t_end;
  r.flyer_particles = setup.flyer_particles();
  r.target_particles = setup.particles;
  const double dx = setup.spacing();
  const auto start = std::chrono::steady_clock::now();
  hvsph::Solver<Line, hvsph::CubicBSpline, I, hvsph::MieGruneisen> solver(
      setup.build(), setup.materials(), I{}, settings);
  o.particles = solver.particles().size();
  const auto before = solver.budget();
  double first_dt = 0.0;
  const auto step = [&](const auto& s, const hvsph::TimeStepInfo& info) {
    if (first_dt == 0.0) first_dt = info.dt;
    mg::watch(o, s, info, first_dt, dx, mg::inf, true);
  };
  std::vector<double> surface;
  const int face = measurement.free_surface_particles;
  const auto n_total = static_cast<std::uint32_t>(r.flyer_particles + r.target_particles);
  const auto first_tail =
      static_cast<std::uint32_t>(n_total - (face + hvsph::detail::rear_tail_extra));
  try {
    std::vector<double> times = r.schedule.front_times;
    times.push_back(r.schedule.plateau_time);
    std::sort(times.begin(), times.end());
    std::vector<hvsph::detail::LineProfile> fronts;
    std::optional<hvsph::detail::LineProfile> plateau;
    for (const double t : times) {
      solver.run_until(t, step);
      if (t == r.schedule.plateau_time && !plateau) plateau = hvsph::detail::line_profile(solver);
      if (std::find(r.schedule.front_times.begin(), r.schedule.front_times.end(), t) !=
          r.schedule.front_times.end()) {
        r.front_times.push_back(t);
        fronts.push_back(hvsph::detail::line_profile(solver));
      }
    }
    solver.run_until(r.schedule.free_surface_from, step);
    solver.run_until(r.t_end, [&](const auto& s, const hvsph::TimeStepInfo& info) {
      step(s, info);
      surface.push_back(hvsph::detail::rear_face(s.particles(), first_tail, face).velocity);
    });
    const hvsph::detail::Plateau pl = hvsph::detail::plateau_between_shocks(*plateau, measurement);
    r.plateau_pressure = pl.pressure;
    r.particle_velocity = pl.velocity;
    for (const auto& f : fronts) {
      r.front_positions.push_back(hvsph::detail::target_front(f, 0.5 * r.plateau_pressure));
    }
    r.shock_speed = hvsph::detail::least_squares_slope(r.front_times, r.front_positions);
    r.free_surface_velocity = hvsph::detail::median(surface);
    if (spall_time_factor > 0.0) {
      // The release heads (Lagrangian speed ρc/ρ0 of the shocked target) from the interface
      // (from t_i, the flyer's release arriving there) and from the rear face (from breakout
      // t_b) meet at x_m = ½ (L_t + a (t_b - t_i)), t_m = t_i + x_m/a; for a weak shock x_m → L_t
      // - L_f, the classic spall plane of a symmetric impact (Meyers 1994 ch. 16).
      const hvsph::PlateImpactSchedule& sc = r.schedule;
      const double a = r.exact.target.density * r.exact.target.sound_speed / setup.target.rho0;
      const double lt = setup.target_thickness;
      out.spall_expected = 0.5 * (lt + a * (sc.breakout - sc.release_at_interface));
      const double t_meet = sc.release_at_interface + out.spall_expected / a;
      solver.run_until(std::max(spall_time_factor * t_meet, solver.time()), step);
      // target particles in id order are the target from the impact face to the rear face
      std::vector<std::pair<std::uint32_t, double>> target;
      const auto& p = solver.particles();
      for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.material[i] == 1) target.emplace_back(p.id[i], p.x[i][0]);
      }
      std::sort(target.begin(), target.end());
      std::vector<double> gaps;
      for (std::size_t k = 0; k + 1 < target.size(); ++k) {
        gaps.push_back(target[k + 1].second - target[k].second);
      }
      const auto widest = std::max_element(gaps.begin(), gaps.end());
      const auto k = static_cast<double>(widest - gaps.begin());
      out.spall_gap_ratio = *widest / hvsph::detail::median(gaps);
      out.spall_at = (k + 1.0) * dx;  // between target particles k and k + 1: (k + ½ + ½) Δx
    }
  } catch (const std::exception& e) {
    o.faulted = true;
    o.fault = e.what();
  }
  o.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  o.steps = solver.steps();
  r.steps = o.steps;
  mg::fill_budgets(o, before, solver.budget());
  return out;
}

//! The run of the interaction called `name`, one of plate_impact_schemes() (their types:
//! hvsph::PlateImpactInteractions, hvsph/interaction/named.hpp).
PlateOutcome run_named(const std::string& name, const PlateImpact& setup,
                       double spall_time_factor) {
  return hvsph::with_interaction_named<hvsph::PlateImpactInteractions>(
      name, [&]<class I>(const hvsph::NamedInteraction<I>&) {
        return run_plate<I>(setup, spall_time_factor);
      });
}

//! Every run of a case, once (shared by the case's test cases).
const std::map<std::string, PlateOutcome>& runs_of(const std::string& name,
                                                   const PlateImpact& setup,
                                                   double spall_time_factor = 0.0) {
  static std::map<std::string, std::map<std::string, PlateOutcome>> cache;
  auto it = cache.find(name);
  if (it != cache.end()) return it->second;
  mg::one_thread();
  std::map<std::string, PlateOutcome> runs;
  for (const hvsph::PlateImpactScheme& scheme : hvsph::plate_impact_schemes()) {
    PlateOutcome po = run_named(scheme.name, setup, spall_time_factor);
    const hvsph::PlateImpactResult& r = po.r;
    std::ostringstream m;
    m.precision(3);
    m << "p " << r.plateau_pressure << " (" << r.exact.pressure << ") "
      << 100 * r.plateau_pressure_error() << " %, u_p " << 100 * r.particle_velocity_error()
      << " %, U_s " << 100 * r.shock_speed_error() << " %, u_fs " << r.free_surface_velocity << " ("
      << r.exact.free_surface_velocity << ", 2u_p " << r.exact.free_surface_velocity_doubling
      << ") " << 100 * r.free_surface_velocity_error() << " %";
    if (spall_time_factor > 0.0) {
      m << ", spall gap " << po.spall_gap_ratio << " × median at x = " << po.spall_at << " mm ("
        << po.spall_expected << ")";
    }
    MESSAGE(mg::row(name, scheme.name, po.o, m.str()));
    runs.emplace(scheme.name, std::move(po));
  }
  return cache.emplace(name, std::move(runs)).first->second;
}

PlateImpact plate(const char* flyer, const char* target, double velocity, int particles) {
  PlateImpact s;
  s.flyer = hvsph::find_material(flyer);
  s.target = hvsph::find_material(target);
  s.velocity = velocity;
  s.particles = particles;
  return s;
}

//! Bounds of one (case, interaction) on |error| (relative) of p, u_p, U_s and u_fs: the 2 %
//! goal where the run meets it; where it misses (a bound above `goal`), 1.25 × the measured
//! error, and the miss itself is asserted (|error| > goal), so a change either way is seen.
//! `floor_fails`: a documented failure of the energy floor (asserted: e below it somewhere).
struct Accuracy {
  double p = goal, u_p = goal, u_s = goal, u_fs = goal;
  bool floor_fails = false;
  static constexpr double goal = 0.02;
};

void check_error(const char* what, double error, double bound) {
  CAPTURE(std::string(what));
  CHECK(std::abs(error) <= bound);
  if (bound > Accuracy::goal) CHECK(std::abs(error) > Accuracy::goal);  // the documented miss
}

void check_plate(const std::map<std::string, PlateOutcome>& runs, const std::string& interaction,
                 const Accuracy& a, const mg::Budgets& b) {
  CAPTURE(interaction);
  const PlateOutcome& po = runs.at(interaction);
  if (!check_health(po.o, nullptr)) return;
  mg::check_mg(po.o, b, true, !a.floor_fails);
  check_error("p", po.r.plateau_pressure_error(), a.p);
  check_error("u_p", po.r.particle_velocity_error(), a.u_p);
  check_error("U_s", po.r.shock_speed_error(), a.u_s);
  check_error("u_fs", po.r.free_surface_velocity_error(), a.u_fs);
}

const PlateImpact al_al_10 = plate("al6061-t6", "al6061-t6", 10.0, 200);
const PlateImpact al2024_al_10 = plate("al2024-t4", "al6061-t6", 10.0, 200);
const PlateImpact steel_al = plate("steel", "al6061-t6", 6.7, 200);
const PlateImpact release_1 = plate("al6061-t6", "al6061-t6", 1.0, 200);

}  // namespace

TEST_CASE("mg 1D: the energy floor") {
  // the energy floor: ½ c0² μ_s², μ_s = p_min/(ρ0 c0²) (6061-T6: 3.6e-3 MJ/kg)
  CHECK(mg::energy_floor(hvsph::find_material("al6061-t6").eos()) ==
        doctest::Approx(-0.5 * 1.2 * 1.2 / (2.703 * 2.703 * 5.24 * 5.24)));
}

// Measured (one OpenMP thread, g++ 12 Release; errors in %, (measured - exact)/exact; ΔE =
// |ΔE|/E(0); ΔP is round-off, below 4e-15 everywhere; 200 target + 100 flyer particles):
//   case              interaction  p       u_p    U_s     u_fs   ΔE       steps  notes
//   Al/Al 10 km/s     standard     +1.16   0.00   +0.19   +0.32  6.5e-5   2006
//                     riemann      -7.88   0.00   -1.34   +0.97  1.8e-5   2020   p misses 2 %
//                     riemann-kc   +1.39   0.00   +0.22   +2.39  2.2e-5   2084   u_fs misses
//                     riemann2     -2.72   0.00   -0.39   -0.00  9.3e-5   2541   p misses
//   2024/6061 10      standard     +1.12  -0.02   +0.17   +0.30  6.3e-5   2037
//                     riemann      -7.75  +0.12   -1.26   +1.11  1.7e-5   2048   p misses
//                     riemann-kc   +1.32  -0.02   +0.21   +2.34  2.0e-5   2114   u_fs misses
//                     riemann2     -2.61  +0.04   -0.38   +0.04  8.8e-5   2567   p misses
//   steel/Al 6.7      standard     +0.92  -0.01   +0.17   +0.34  2.9e-5   2374
//                     riemann      -6.85  +0.05   -1.30   +0.79  7.1e-6   2301   p misses
//                     riemann-kc   +1.06  -0.02   +0.18   +2.05  9.9e-6   2384   u_fs; e < floor
//                     riemann2     -2.40  +0.01   -0.39   -0.35  4.4e-5   2808   p misses
//   release Al/Al 1   standard     -0.01   0.00   -0.05   +0.00  3.4e-5   3790   spall at 1.60
//                     riemann      -0.26   0.00   -0.15   -0.09  9.0e-6   3781   spall at 1.34
//                     riemann-kc   +0.02   0.00   +0.02   +0.05  1.8e-5   3811   1.52; e < floor
//                     riemann2     -0.15   0.00   -0.12   +0.31  1.1e-4   3864   spall at 1.72
// Issue 18's schemes (same runs):
//   Al/Al 10 km/s     riemann-sum       +0.01  0.00  -0.00  +2.32  2.8e-5   2264   u_fs misses
//                     riemann-hybrid-nc +0.01  0.00  -0.02  +1.33  3.1e-5   2259
//                     riemann-hybrid-cd +0.01  0.00  -0.02  +0.57  3.2e-5   2263
//   2024/6061 10      riemann-sum       +0.01  0.00  -0.02  +2.29  2.6e-5   2291   u_fs misses
//                     riemann-hybrid-nc +0.01  0.00  -0.02  +1.34  2.9e-5   2289
//                     riemann-hybrid-cd +0.01  0.00  -0.02  +0.57  3.0e-5   2292
//   steel/Al 6.7      riemann-sum       +0.01  0.00  -0.03  +1.81  1.3e-5   2542
//                     riemann-hybrid-nc +0.01  0.00  -0.04  +1.17  1.4e-5   2540
//                     riemann-hybrid-cd +0.01  0.00  -0.02  +0.48  1.5e-5   2546
//   release Al/Al 1   riemann-sum       +0.03   0.00  -0.08  +0.06  2.0e-5   3794   spall at 2.42
//                     riemann-hybrid-nc +0.02   0.00  -0.08  +0.05  1.8e-5   3789   spall at 1.82
//                     riemann-hybrid-cd -0.01   0.00  -0.07  +0.00  1.8e-5   3789   spall at 2.40
// The energy floor holds in every one of them.
// Energy bounds: 1.25 × the worst of each case; momentum: 1e-13 (round-off).
TEST_CASE("mg 1D: plate impact at 10 km/s, 6061-T6 on 6061-T6") {
  const auto& runs = runs_of("plate-10 Al/Al", al_al_10);
  const mg::Budgets b{1e-13, 1.17e-4};
  check_plate(runs, "standard", {}, b);
  // First order with the continuity through U* (seed eq. 11): ρ, and with it p, low behind a
  // strong shock (-4.8 % at 6.7 km/s, test_plate_impact.cpp; -7.9 % here).
  check_plate(runs, "riemann", {.p = 0.0985}, b);
  check_plate(runs, "riemann-kc", {.u_fs = 0.0299}, b);
  check_plate(runs, "riemann2", {.p = 0.034}, b);
  // Issue 18: p and U_s within 0.03 %; the free surface is fast where the flux dissipates in
  // expansion too (docs/physics.md §7): +2.3 % with the kernel sum at the surface, +1.3 % hybrid
  check_plate(runs, "riemann-sum", {.u_fs = 0.029}, b);
  check_plate(runs, "riemann-hybrid-nc", {}, b);
  check_plate(runs, "riemann-hybrid-cd", {}, b);
}

TEST_CASE("mg 1D: plate impact at 10 km/s, 2024-T4 on 6061-T6") {
  const auto& runs = runs_of("plate-10 Al2024/Al6061", al2024_al_10);
  const mg::Budgets b{1e-13, 1.1e-4};
  check_plate(runs, "standard", {}, b);
  check_plate(runs, "riemann", {.p = 0.0969}, b);
  check_plate(runs, "riemann-kc", {.u_fs = 0.0293}, b);
  check_plate(runs, "riemann2", {.p = 0.0326}, b);
  check_plate(runs, "riemann-sum", {.u_fs = 0.0287}, b);
  check_plate(runs, "riemann-hybrid-nc", {}, b);
  check_plate(runs, "riemann-hybrid-cd", {}, b);
}

TEST_CASE("mg 1D: steel on 6061-T6 at 6.7 km/s, contact pressure") {
  const auto& runs = runs_of("steel/Al 1D 6.7", steel_al);
  const mg::Budgets b{1e-13, 5.5e-5};
  check_plate(runs, "standard", {}, b);
  check_plate(runs, "riemann", {.p = 0.0856}, b);
  // Documented failure of the energy floor: the steel particle at the contact reaches e = -0.83
  // MJ/kg (ρ/ρ0 = 1.43, p = 95 GPa; t = 0.48 µs), the kinematic continuity's wall cooling.
  check_plate(runs, "riemann-kc", {.u_fs = 0.0256, .floor_fails = true}, b);
  check_plate(runs, "riemann2", {.p = 0.030}, b);
  // Issue 18: the floor kept, p within 0.01 %
  check_plate(runs, "riemann-sum", {}, b);
  check_plate(runs, "riemann-hybrid-nc", {}, b);
  check_plate(runs, "riemann-hybrid-cd", {}, b);
}

TEST_CASE("mg 1D: shocked plate released into vacuum at 1 km/s, spall") {
  const auto& runs = runs_of("release-1 Al/Al", release_1, 3.0);
  const mg::Budgets b{1e-13, 1.34e-4};
  for (const char* name : {"standard", "riemann", "riemann-kc", "riemann2", "riemann-sum",
                           "riemann-hybrid-nc", "riemann-hybrid-cd"}) {
    // Documented failure of the floor with riemann-kc: e = -0.072 MJ/kg in the spall plane (a
    // target particle at x = 1.82 mm in tension, p = -0.45 GPa, t = 1.78 µs).
    check_plate(runs, name, {.floor_fails = std::string(name) == "riemann-kc"}, b);
    const PlateOutcome& po = runs.at(name);
    if (po.o.faulted) continue;
    CAPTURE(std::string(name));
    // A gap more than 3 × the median neighbour distance opens in the target (measured 4.7-10)
    // within L_t/4 of where the release heads meet (measured 0.4-0.8 mm before it).
    CHECK(po.spall_gap_ratio > 3.0);
    CHECK(std::abs(po.spall_at - po.spall_expected) <= 0.25 * release_1.target_thickness);
  }
}

}  // namespace HVSPH_UNITY_ID

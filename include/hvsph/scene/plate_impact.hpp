//! \file plate_impact.hpp
//! One-dimensional planar plate impact: a flyer plate (material 0) at +V strikes a target plate
//! (material 1) at rest; both outer faces are free (vacuum, no boundary particles). The run is
//! measured against the exact impact of analysis/hugoniot.hpp: the plateau pressure and particle
//! velocity between the two shocks, the target shock speed, and the target's rear free-surface
//! velocity after the shock breaks out. Units mm, mg, µs (km/s, g/cm³, GPa, MJ/kg).
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "hvsph/analysis/conservation.hpp"
#include "hvsph/analysis/hugoniot.hpp"
#include "hvsph/detail/checks.hpp"
#include "hvsph/detail/named.hpp"
#include "hvsph/dimension/cartesian.hpp"
#include "hvsph/eos/mie_gruneisen.hpp"
#include "hvsph/interaction/named.hpp"
#include "hvsph/kernel/cubic_bspline.hpp"
#include "hvsph/material/library.hpp"
#include "hvsph/particles.hpp"
#include "hvsph/solver.hpp"

namespace hvsph {

//! When a plate-impact run samples what (µs), from the exact wave speeds. Lagrangian speeds:
//! a shock runs at U_s through the unshocked plate, a sound wave at (ρ/ρ0) c through shocked
//! material of density ρ and sound speed c.
struct PlateImpactSchedule {
  double flyer_shock_transit = 0.0;  //!< the flyer shock reaches the flyer's rear face
  double breakout = 0.0;             //!< the target shock reaches the target's rear face
  //! The flyer's release (reflected at its rear face) reaches the interface.
  double release_at_interface = 0.0;
  //! The release head reaches the target's rear face: an early estimate (it runs at the shocked
  //! state's sound speed all the way, though the rear of the target is already released).
  double release_arrival = 0.0;
  //! The release overtakes the target shock, if the target were long enough (infinity when the
  //! release is not faster than the shock); before breakout it erodes the plateau.
  double release_overtakes_shock = std::numeric_limits<double>::infinity();
  //! Distance between the release head and the shock when the shock breaks out, in mm of the
  //! undisturbed target (Lagrangian): the plateau the free surface has to settle on (0 when the
  //! release has caught the shock).
  double plateau_at_breakout = 0.0;
  double plateau_time = 0.0;        //!< profile for the plateau: 0.9 min(t1, breakout, overtaking)
  std::vector<double> front_times;  //!< profiles for the target shock front
  double free_surface_from = 0.0;   //!< free-surface velocity sampled from here to t_end
  double t_end = 0.0;
};

//! A flyer of `flyer_thickness` at `velocity` on a target of `target_thickness` at rest, both at
//! ρ0 with zero specific energy (p = 0). `particles` equal-spaced particles fill the target,
//! and the flyer has the same spacing (so masses follow the densities). The plates touch at
//! x = 0: the flyer fills [-flyer_thickness, 0], the target [0, target_thickness].
struct PlateImpact {
  Material flyer = find_material("al6061-t6");
  Material target = find_material("al6061-t6");
  double velocity = 1.0;          //!< km/s
  double flyer_thickness = 2.0;   //!< mm
  double target_thickness = 4.0;  //!< mm
  int particles = 400;            //!< in the target
  //! End time, µs; empty: automatic (PlateImpactSchedule::t_end, after breakout while the
  //! free-surface velocity holds its plateau).
  std::optional<double> t_end;

  //! Fewest particles across the flyer.
  static constexpr int min_flyer_particles = 10;

  //! Throws std::invalid_argument naming the first bad parameter.
  void validate() const {
    const char* where = "PlateImpact";
    detail::require_hugoniot_material(where, "flyer", flyer);
    detail::require_hugoniot_material(where, "target", target);
    detail::require(std::isfinite(velocity) && velocity > 0.0, where, "velocity", "finite and > 0",
                    velocity);
    detail::require_positive(where, "flyer_thickness", flyer_thickness);
    detail::require_positive(where, "target_thickness", target_thickness);
    detail::require(particles >= 20, where, "particles", ">= 20", particles);
    detail::require(
        flyer_particles() >= min_flyer_particles, where, "flyer_thickness",
        "at least " + std::to_string(min_flyer_particles) +
            " particle spacings (target_thickness/particles = " + detail::to_text(spacing()) + ")",
        flyer_thickness);
    if (t_end) detail::require_positive(where, "t_end", *t_end);
  }

  //! Particle spacing of both plates.
  double spacing() const { return target_thickness / particles; }
  //! Particles across the flyer: its thickness in spacings, rounded (at least 1).
  int flyer_particles() const {
    const double n = std::round(flyer_thickness / spacing());
    return n < 1.0 ? 1 : n > 1e8 ? 100000000 : static_cast<int>(n);
  }

  //! Solver settings of the plate runs: h = 1.45 (m/ρ), as for the shock tubes. On a uniform 1D
  //! lattice the cubic B-spline's discrete first moment -Σ_j Δx (x_j - x_i) W'(x_j - x_i), which
  //! scales both the continuity and the momentum sums, is 1.0224 at η = 1.2 and 0.9999 at
  //! η = 1.45: at the default η = 1.2 every wave, the shocks included, runs about 2 % fast.
  static SolverSettings recommended_settings() {
    SolverSettings s;
    s.eta = 1.45;
    return s;
  }

  //! The exact impact on the two linear Hugoniots.
  PlanarImpact exact() const { return planar_impact(flyer, target, velocity); }

  //! Materials 0 (flyer) and 1 (target) with their tensile cut-offs.
  std::vector<MieGruneisen> materials() const { return {flyer.eos(), target.eos()}; }

  //! The sampling times from the exact wave speeds (flyer as simulated: flyer_particles()
  //! spacings thick). Events: t1 = L_f/U_s,f (flyer shock at its rear face), t_b = L_t/U_s,t
  //! (breakout), t_i = t1 + L_f/(ρ c/ρ0)_f (release at the interface), t_r = t_i + L_t/(ρ c/ρ0)_t
  //! (release head at the target's rear face), t_c (release catches the target shock).
  //! Plateau at 0.9 min(t1, t_b, t_c); target front at 8 times over [0.3, 0.9] min(t_b, t_c);
  //! t_end = t_b + 0.6 (t_r - t_b) unless given; free surface sampled over the later half of
  //! [t_b, t_end].
  PlateImpactSchedule schedule() const {
    const PlanarImpact x = exact();
    const double l_f = flyer_particles() * spacing(), l_t = target_thickness;
    const double lagrangian_f = x.flyer.density * x.flyer.sound_speed / flyer.rho0;
    const double lagrangian_t = x.target.density * x.target.sound_speed / target.rho0;
    const double u_s = x.target.shock_speed_material;
    PlateImpactSchedule s;
    s.flyer_shock_transit = l_f / x.flyer.shock_speed_material;
    s.breakout = l_t / u_s;
    s.release_at_interface = s.flyer_shock_transit + l_f / lagrangian_f;
    s.release_arrival = s.release_at_interface + l_t / lagrangian_t;
    if (lagrangian_t > u_s) {
      s.release_overtakes_shock = lagrangian_t * s.release_at_interface / (lagrangian_t - u_s);
    }
    s.plateau_at_breakout = std::clamp(
        l_t - lagrangian_t * std::max(s.breakout - s.release_at_interface, 0.0), 0.0, l_t);
    const double shock_lives = std::min(s.breakout, s.release_overtakes_shock);
    s.plateau_time = 0.9 * std::min(s.flyer_shock_transit, shock_lives);
    constexpr int fronts = 8;
    for (int k = 0; k < fronts; ++k) {
      s.front_times.push_back(shock_lives * (0.3 + 0.6 * k / (fronts - 1)));
    }
    const double window =
        s.release_arrival > s.breakout ? s.release_arrival - s.breakout : 0.25 * s.breakout;
    s.t_end = t_end ? *t_end : s.breakout + 0.6 * window;
    s.free_surface_from = s.t_end > s.breakout ? s.breakout + 0.5 * (s.t_end - s.breakout)
                                               : std::numeric_limits<double>::infinity();
    return s;
  }

  //! Particles: the flyer (material 0, ids 0 .. flyer_particles()-1, from the interface out) at
  //! x = -(k + ½) Δx with velocity +V, then the target (material 1, the following ids, from the
  //! interface to the rear face) at x = (k + ½) Δx at rest; ρ = ρ0, e = 0, mass ρ0 Δx per unit
  //! area. No held particles: both outer faces are free.
  Particles<Line> build() const {
    validate();
    const double dx = spacing();
    Particles<Line> p;
    const int n_f = flyer_particles();
    for (int k = 0; k < n_f; ++k) {
      p.add(Line::Vector(-(k + 0.5) * dx), Line::Vector(velocity), flyer.rho0 * dx, flyer.rho0, 0.0,
            0);
    }
    for (int k = 0; k < particles; ++k) {
      p.add(Line::Vector((k + 0.5) * dx), Line::Vector(0.0), target.rho0 * dx, target.rho0, 0.0, 1);
    }
    return p;
  }
};

//! How the run is measured (defaults used by the example and the acceptance test).
struct PlateImpactMeasurement {
  int interface_particles = 4;  //!< plateau sample keeps this many particles off the interface
  double front_smoothing_lengths = 4;  //!< ... and this many smoothing lengths off each front
  int free_surface_particles = 3;      //!< free-surface velocity: mean of the last ones
};

//! Outcome of a plate-impact run; NaN where the schedule did not reach a measurement (t_end
//! too early) or nothing was left to sample.
struct PlateImpactResult {
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  double plateau_pressure = nan;       //!< GPa: median p between the shocks at plateau_time
  double particle_velocity = nan;      //!< km/s: median v there
  double shock_speed = nan;            //!< km/s: least-squares slope of the target front
  double free_surface_velocity = nan;  //!< km/s: median over time of the rear face's velocity
  double free_surface_spread = nan;    //!< standard deviation of those samples
  //! Rear particles that had left the target's rear face at t_end (skipped by the free-surface
  //! measurement; see detail::rear_face).
  std::size_t free_surface_detached = 0;
  PlanarImpact exact{};
  PlateImpactSchedule schedule;
  std::vector<double> front_times, front_positions;  //!< target front (p = ½ plateau) samples
  std::size_t plateau_samples = 0;                   //!< particles behind plateau_pressure
  std::size_t free_surface_samples = 0;              //!< time samples behind free_surface_velocity
  int flyer_particles = 0;
  int target_particles = 0;
  std::size_t steps = 0;
  double wall_seconds = 0.0;
  double energy_drift = 0.0;  //!< |E(t_end) - E(0)|/E(0) (no held particles: a closed system)
  double t_end = 0.0;

  //! (measured - exact)/exact of the four measured quantities.
  double plateau_pressure_error() const { return relative(plateau_pressure, exact.pressure); }
  double particle_velocity_error() const {
    return relative(particle_velocity, exact.interface_velocity);
  }
  double shock_speed_error() const { return relative(shock_speed, exact.target.shock_speed); }
  double free_surface_velocity_error() const {
    return relative(free_surface_velocity, exact.free_surface_velocity);
  }
  static double relative(double measured, double exact_value) {
    return (measured - exact_value) / exact_value;
  }
};

namespace detail {

//! One profile of a 1D run, ordered by x.
struct LineProfile {
  std::vector<double> x, p, v, h;
  std::vector<std::uint16_t> material;
  std::vector<std::size_t> index;  //!< the particle behind each entry
};

template <class S>
LineProfile line_profile(const S& solver) {
  const auto& particles = solver.particles();
  std::vector<std::size_t> order(particles.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](auto a, auto b) { return particles.x[a][0] < particles.x[b][0]; });
  LineProfile out;
  for (const std::size_t i : order) {
    out.x.push_back(particles.x[i][0]);
    out.p.push_back(solver.pressure(i));
    out.v.push_back(particles.v[i][0]);
    out.h.push_back(particles.h[i]);
    out.material.push_back(particles.material[i]);
    out.index.push_back(i);
  }
  return out;
}

//! Median of `values` (NaN when empty).
inline double median(std::vector<double> values) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  const std::size_t mid = values.size() / 2;
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(mid);
  std::nth_element(values.begin(), middle, values.end());
  const double upper = values[mid];
  if (values.size() % 2 == 1) return upper;
  return 0.5 * (upper + *std::max_element(values.begin(), middle));
}

//! Quantile q in [0, 1] of `values` (nearest rank; NaN when empty).
inline double quantile(std::vector<double> values, double q) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  // Rounds half up by truncation, as it always has (q >= 0); std::lround would differ where
  // the sum rounds up in floating point, so the check is silenced here rather than "fixed".
  // NOLINTNEXTLINE(bugprone-incorrect-roundings)
  const auto k = static_cast<std::size_t>(q * static_cast<double>(values.size() - 1) + 0.5);
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

//! Where p first reaches `level` coming from the rear (largest x) of the target: linear
//! interpolation between the crossing pair; NaN when p never reaches it.
inline double target_front(const LineProfile& f, double level) {
  for (std::size_t k = f.x.size(); k-- > 0;) {
    if (f.p[k] < level) continue;
    if (k + 1 == f.x.size()) return f.x[k];
    const double t = (level - f.p[k]) / (f.p[k + 1] - f.p[k]);
    return f.x[k] + t * (f.x[k + 1] - f.x[k]);
  }
  return std::numeric_limits<double>::quiet_NaN();
}

//! The same from the flyer's rear (smallest x).
inline double flyer_front(const LineProfile& f, double level) {
  for (std::size_t k = 0; k < f.x.size(); ++k) {
    if (f.p[k] < level) continue;
    if (k == 0) return f.x[k];
    const double t = (level - f.p[k]) / (f.p[k - 1] - f.p[k]);
    return f.x[k] + t * (f.x[k - 1] - f.x[k]);
  }
  return std::numeric_limits<double>::quiet_NaN();
}

//! The state between the two shocks: medians of p and v, and how many particles gave them.
struct Plateau {
  double pressure = std::numeric_limits<double>::quiet_NaN();
  double velocity = std::numeric_limits<double>::quiet_NaN();
  std::size_t samples = 0;
};

//! Plateau between the two shock fronts of a profile: the particles more than
//! `front_smoothing_lengths` · max h inside both fronts (where p crosses half the plateau) and
//! more than `interface_particles` from the flyer-target interface. The half level starts from
//! the 90th percentile of p and is refined twice from the plateau itself.
inline Plateau plateau_between_shocks(const LineProfile& f, const PlateImpactMeasurement& m) {
  Plateau out;
  const std::size_t n = f.x.size();
  std::size_t first_target = 0;  // first particle of material 1 along x
  while (first_target < n && f.material[first_target] == 0) ++first_target;
  const double h_max = *std::max_element(f.h.begin(), f.h.end());
  const double margin = m.front_smoothing_lengths * h_max;
  const auto skip = static_cast<std::size_t>(std::max(m.interface_particles, 0));
  double level = 0.5 * quantile(f.p, 0.9);
  for (int pass = 0; pass < 3 && level > 0.0; ++pass) {
    const double lo = flyer_front(f, level) + margin, hi = target_front(f, level) - margin;
    std::vector<double> p, v;
    for (std::size_t k = 0; k < n; ++k) {
      const bool near_interface = k + skip >= first_target && k < first_target + skip;
      if (near_interface || !(f.x[k] > lo && f.x[k] < hi)) continue;
      p.push_back(f.p[k]);
      v.push_back(f.v[k]);
    }
    if (p.empty()) return Plateau{};
    out = {median(p), median(v), p.size()};
    level = 0.5 * out.pressure;
  }
  return out;
}

//! Target particles beyond the rear face that rear_face() looks at.
inline constexpr int rear_tail_extra = 8;

//! The rear face of the target: mean velocity of its last `count` particles along x that are
//! still part of the plate, and how many rear particles have left it. Breakout kicks the
//! outermost particle or two ahead of the rest (a free-surface defect of SPH; hot material at
//! p ≈ 0 does not pull them back), and they drift off, so: among the target particles of
//! id ≥ first_id (the rear of the target; about count + rear_tail_extra of them), the plate is
//! split into groups where a gap reaches 1.5 times the median gap there, and rear groups of fewer
//! than `count` particles are skipped as ejecta.
struct RearFace {
  double velocity = std::numeric_limits<double>::quiet_NaN();
  std::size_t detached = 0;
};

template <class P>
RearFace rear_face(const P& particles, std::uint32_t first_id, int count) {
  std::vector<std::size_t> tail;
  for (std::size_t i = 0; i < particles.size(); ++i) {
    if (particles.id[i] >= first_id) tail.push_back(i);
  }
  std::sort(tail.begin(), tail.end(),
            [&](auto a, auto b) { return particles.x[a][0] > particles.x[b][0]; });
  const std::size_t n = tail.size(), need = static_cast<std::size_t>(std::max(count, 1));
  std::vector<double> gaps;  // gaps[k] between tail[k] and the next particle in, tail[k + 1]
  for (std::size_t k = 0; k + 1 < n; ++k) {
    gaps.push_back(particles.x[tail[k]][0] - particles.x[tail[k + 1]][0]);
  }
  const double break_gap = 1.5 * median(gaps);
  RearFace out;
  std::size_t start = 0;
  while (start < n) {
    std::size_t end = start + 1;
    while (end < n && gaps[end - 1] < break_gap) ++end;
    if (end - start >= need || end == n) break;
    out.detached += end - start;
    start = end;
  }
  double sum = 0.0;
  std::size_t used = 0;
  for (std::size_t k = start; k < n && used < need; ++k, ++used) sum += particles.v[tail[k]][0];
  if (used > 0) out.velocity = sum / static_cast<double>(used);
  return out;
}

//! Least-squares slope of y(t) (NaN for fewer than two finite points).
inline double least_squares_slope(const std::vector<double>& t, const std::vector<double>& y) {
  double st = 0, sy = 0, stt = 0, sty = 0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (!std::isfinite(y[k])) continue;
    st += t[k];
    sy += y[k];
    stt += t[k] * t[k];
    sty += t[k] * y[k];
    ++n;
  }
  if (n < 2) return std::numeric_limits<double>::quiet_NaN();
  const auto count = static_cast<double>(n);
  const double denominator = count * stt - st * st;
  return denominator > 0.0 ? (count * sty - st * sy) / denominator
                           : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace detail

//! Runs the plate impact with `Interaction` (1D, cubic B-spline, Mie-Grüneisen per material) and
//! measures it by the schedule: the profiles at the plateau and front times, then the mean
//! velocity of the target's last `free_surface_particles` still in the plate (detail::rear_face)
//! after every step of the free-surface window, whose median over time is the free-surface
//! velocity.
template <class Interaction, Kernel<Line> K = CubicBSpline>
PlateImpactResult simulate_plate_impact(
    const PlateImpact& setup, Interaction interaction = {},
    SolverSettings settings = PlateImpact::recommended_settings(),
    PlateImpactMeasurement measurement = {}) {
  setup.validate();
  settings.validate();
  const auto start = std::chrono::steady_clock::now();
  PlateImpactResult r;
  r.exact = setup.exact();
  r.schedule = setup.schedule();
  r.t_end = r.schedule.t_end;
  r.flyer_particles = setup.flyer_particles();
  r.target_particles = setup.particles;
  Solver<Line, K, Interaction, MieGruneisen> solver(setup.build(), setup.materials(), interaction,
                                                    settings);
  const Budget<Line> before = solver.budget();

  // Profiles at the plateau time and at the front times (those before t_end).
  std::vector<double> times = r.schedule.front_times;
  times.push_back(r.schedule.plateau_time);
  std::sort(times.begin(), times.end());
  std::vector<double> sampled_times;
  std::vector<detail::LineProfile> profiles;
  std::optional<detail::LineProfile> plateau_profile;
  for (const double t : times) {
    if (t > r.t_end) break;
    solver.run_until(t);
    if (t == r.schedule.plateau_time && !plateau_profile)
      plateau_profile = detail::line_profile(solver);
    if (std::find(r.schedule.front_times.begin(), r.schedule.front_times.end(), t) !=
        r.schedule.front_times.end()) {
      sampled_times.push_back(t);
      profiles.push_back(detail::line_profile(solver));
    }
  }

  // The free surface: mean velocity of the rear face, the last particles still in the plate.
  std::vector<double> surface;
  const int face = std::clamp(measurement.free_surface_particles, 1, r.target_particles);
  const auto n_total = static_cast<std::uint32_t>(r.flyer_particles + r.target_particles);
  const auto first_tail = static_cast<std::uint32_t>(
      n_total - std::min(r.target_particles, face + detail::rear_tail_extra));
  const auto sample_surface = [&](const auto& s, const TimeStepInfo&) {
    const detail::RearFace rear = detail::rear_face(s.particles(), first_tail, face);
    surface.push_back(rear.velocity);
    r.free_surface_detached = rear.detached;
  };
  if (r.schedule.free_surface_from < r.t_end) {
    solver.run_until(r.schedule.free_surface_from);
    solver.run_until(r.t_end, sample_surface);
  } else {
    solver.run_until(r.t_end);
  }

  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.steps = solver.steps();
  r.energy_drift = relative_change(before.total_energy(), solver.budget().total_energy());

  if (plateau_profile) {
    const detail::Plateau plateau = detail::plateau_between_shocks(*plateau_profile, measurement);
    r.plateau_pressure = plateau.pressure;
    r.particle_velocity = plateau.velocity;
    r.plateau_samples = plateau.samples;
  }
  if (std::isfinite(r.plateau_pressure) && r.plateau_pressure > 0.0) {
    for (std::size_t k = 0; k < profiles.size(); ++k) {
      r.front_times.push_back(sampled_times[k]);
      r.front_positions.push_back(detail::target_front(profiles[k], 0.5 * r.plateau_pressure));
    }
    r.shock_speed = detail::least_squares_slope(r.front_times, r.front_positions);
  }
  if (!surface.empty()) {
    r.free_surface_velocity = detail::median(surface);
    r.free_surface_samples = surface.size();
    const auto count = static_cast<double>(surface.size());
    double mean = 0.0, var = 0.0;
    for (const double u : surface) mean += u;
    mean /= count;
    for (const double u : surface) var += (u - mean) * (u - mean);
    r.free_surface_spread = std::sqrt(var / count);
  }
  return r;
}

//! The interactions the plate-impact example compiles, by their names of
//! hvsph/interaction/named.hpp.
using PlateImpactInteractions =
    InteractionList<Standard<>, Riemann, RiemannKinematic, Riemann2, RiemannSum,
                    RiemannHybridNoCohesion, RiemannHybridCompression>;

// Compiled once for the project's own programs and tests, as the shock tubes' runs
// (scene/shock_tube_run.hpp, HVSPH_COMPILED_SCHEME_RUNS).
#ifdef HVSPH_COMPILED_SCHEME_RUNS
extern template PlateImpactResult simulate_plate_impact(const PlateImpact&, Standard<>,
                                                        SolverSettings, PlateImpactMeasurement);
extern template PlateImpactResult simulate_plate_impact(const PlateImpact&, Riemann, SolverSettings,
                                                        PlateImpactMeasurement);
extern template PlateImpactResult simulate_plate_impact(const PlateImpact&, RiemannKinematic,
                                                        SolverSettings, PlateImpactMeasurement);
extern template PlateImpactResult simulate_plate_impact(const PlateImpact&, Riemann2,
                                                        SolverSettings, PlateImpactMeasurement);
extern template PlateImpactResult simulate_plate_impact(const PlateImpact&, RiemannSum,
                                                        SolverSettings, PlateImpactMeasurement);
extern template PlateImpactResult simulate_plate_impact(const PlateImpact&, RiemannHybridNoCohesion,
                                                        SolverSettings, PlateImpactMeasurement);
extern template PlateImpactResult simulate_plate_impact(const PlateImpact&,
                                                        RiemannHybridCompression, SolverSettings,
                                                        PlateImpactMeasurement);
#endif

//! A compiled interaction of the plate-impact runs under its run-time name (named.hpp: a name
//! picks a type once).
struct PlateImpactScheme {
  const char* name;
  const char* description;
  PlateImpactResult (*run)(const PlateImpact&, const SolverSettings&);
};

namespace detail {
struct RunPlateImpact {
  template <class Interaction>
  static PlateImpactResult of(const PlateImpact& setup, const SolverSettings& settings) {
    return simulate_plate_impact<Interaction>(setup, Interaction{}, settings);
  }
};
}  // namespace detail

//! Every interaction the plate-impact example can run (PlateImpactInteractions), or those of
//! another InteractionList. A template, so that only a translation unit that calls it compiles
//! the runs.
template <class Interactions = PlateImpactInteractions>
const std::vector<PlateImpactScheme>& plate_impact_schemes() {
  static const std::vector<PlateImpactScheme> schemes =
      scheme_table<PlateImpactScheme, detail::RunPlateImpact>(Interactions{});
  return schemes;
}

//! The scheme called `name`; throws std::invalid_argument listing the known names.
template <class Interactions = PlateImpactInteractions>
const PlateImpactScheme& plate_impact_scheme(const std::string& name) {
  return detail::find_named(plate_impact_schemes<Interactions>(), name, "interaction");
}

}  // namespace hvsph

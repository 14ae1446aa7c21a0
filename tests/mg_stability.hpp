#pragma once
// What the Mie-Grüneisen stress cases (test_stability_mg.cpp, 1D; test_stability_mg_rz.cpp, RZ)
// share: the outcome of a run, the energy floor, the per-step watch (stability_checks.hpp plus
// the interpenetration of the two materials), the budgets and the table row a run prints.
#include <doctest/doctest.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <hvsph/analysis/conservation.hpp>
#include <hvsph/dimension/axisymmetric.hpp>
#include <hvsph/dimension/cartesian.hpp>
#include <hvsph/eos/mie_gruneisen.hpp>
#include <hvsph/interaction/riemann_contact.hpp>
#include <hvsph/interaction/standard.hpp>
#include <hvsph/kernel/cubic_bspline.hpp>
#include <hvsph/material/library.hpp>
#include <hvsph/solver.hpp>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "stability_checks.hpp"

namespace mg {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

//! What one run gave (the fields check_health and observe_state use, and the budgets).
struct Outcome {
  bool faulted = false;
  std::string fault;
  bool all_finite = true;
  bool axis_crossed = false;
  double min_rho = inf, min_c = inf, min_e = inf, min_p = inf;
  //! Lowest e over the floor: min over particles and steps of e_i + e_floor(material_i) (≥ 0
  //! when every particle keeps e above its floor).
  double floor_margin = inf;
  //! Lowest p - p_min over particles and steps (≥ 0: no particle below its tensile cut-off).
  double cutoff_margin = inf;
  std::string floor_where;       //!< where and when floor_margin was reached
  double mass_change = 0.0;      //!< |ΔM|/M
  double momentum_change = 0.0;  //!< |ΔP_axial| / P_axial(0) (the flyer's or projectile's)
  double energy_change = 0.0;    //!< |ΔE|/E(0), E = kinetic + internal
  //! Deepest particle of material 0 past the nearest of material 1, in spacings, over steps
  //! (interpenetration; < 1 passes).
  double penetration = -inf;
  std::size_t particles = 0, steps = 0;
  double wall_seconds = 0.0;
  double min_dt_ratio = 1.0;  //!< smallest stable step over the first
};

//! The energy floor of a Mie-Grüneisen solid, MJ/kg: e ≥ -e_el with e_el = p_min²/(2 ρ0² c0²).
//! Physically e ≥ 0 here: every body starts at the reference state (ρ0, e = 0), the minimum of
//! the cold energy (p = -de/dV = 0 there), shocks only add entropy, and along an isentrope
//! de = (p/ρ²) dρ > 0 both in compression (p > 0) and in tension (p < 0, dρ < 0) (Meyers 1994,
//! Dynamic Behavior of Materials, ch. 4; Zel'dovich & Raizer 1967, ch. XI §1, the cold energy).
//! The linear branch p = ρ0 c0² μ + Γ0 ρ0 e that the EOS uses in expansion is not derived from
//! an energy function, and an SPH particle can swap energy with its neighbours in tension, so
//! the floor allows the elastic strain energy that tension can store before the cut-off: the
//! work ∫ p dV of the linear cold branch from ρ0 to the spall strain μ_s = p_min/(ρ0 c0²),
//! ½ c0² μ_s² = p_min²/(2 ρ0² c0²) (Al 6061: 3.6e-3 MJ/kg against ½ u_p² = 12.5 MJ/kg at 10 km/s).
inline double energy_floor(const hvsph::MieGruneisen& eos) {
  const double mu = eos.p_min / (eos.rho0 * eos.c0 * eos.c0);
  return -0.5 * eos.c0 * eos.c0 * mu * mu;
}

//! Deepest interpenetration, in spacings: 1D, the foremost material-0 particle past the
//! rearmost material-1 particle (both start apart, 0 flyer before 1 target along +x); RZ, the
//! same per radial row of width Δ (rows with r < rows_within only: the bodies' edges and the
//! ejecta of a debris cloud are left out; test_material_interface.cpp measures it that way).
template <class P>
double penetration_of(const P& p, double spacing, double rows_within) {
  std::map<long, std::pair<double, double>> rows;  // row: (max z of 0, min z of 1)
  constexpr int axial = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    long row = 0;
    if constexpr (P::Vector::RowsAtCompileTime == 2) {
      if (p.x[i][1] >= rows_within) continue;
      row = std::lround(p.x[i][1] / spacing - 0.5);
    }
    auto [it, fresh] = rows.try_emplace(row, -inf, inf);
    if (p.material[i] == 0)
      it->second.first = std::max(it->second.first, p.x[i][axial]);
    else
      it->second.second = std::min(it->second.second, p.x[i][axial]);
  }
  double worst = -inf;
  for (const auto& [row, z] : rows) {
    if (std::isfinite(z.first) && std::isfinite(z.second))
      worst = std::max(worst, z.first - z.second);
  }
  return worst / spacing;
}

//! Watches every step: the shared health (observe_state), the energy floor and the cut-off of
//! each particle's material, the interpenetration (while `watch_penetration`) and the time step.
template <class S>
void watch(Outcome& o, const S& s, const hvsph::TimeStepInfo& info, double first_dt, double spacing,
           double rows_within, bool watch_penetration) {
  observe_state(o, s);
  const auto& p = s.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const hvsph::MieGruneisen& eos = s.materials()[p.material[i]];
    const double margin = p.e[i] - energy_floor(eos);
    if (margin < o.floor_margin) {
      o.floor_margin = margin;
      std::ostringstream where;
      where.precision(3);
      where << "id " << p.id[i] << " (material " << p.material[i] << ") at x = ("
            << p.x[i].transpose() << "), t = " << s.time() << ", ρ/ρ0 " << p.rho[i] / eos.rho0
            << ", p " << s.pressure(i);
      o.floor_where = where.str();
    }
    o.cutoff_margin = std::min(o.cutoff_margin, s.pressure(i) - eos.p_min);
  }
  if (watch_penetration)
    o.penetration = std::max(o.penetration, penetration_of(p, spacing, rows_within));
  if (info.limit != hvsph::TimeStepLimit::end_time && first_dt > 0.0) {
    o.min_dt_ratio = std::min(o.min_dt_ratio, info.dt / first_dt);
  }
}

//! Budgets of a closed system (no held particles): mass, axial momentum and total energy.
template <class B>
void fill_budgets(Outcome& o, const B& before, const B& after) {
  o.mass_change = hvsph::relative_change(before.mass, after.mass);
  o.momentum_change = hvsph::relative_change(before.momentum[0], after.momentum[0]);
  o.energy_change = hvsph::relative_change(before.total_energy(), after.total_energy());
}

//! Settings of every run: the scene's, with a collapsing step (below 1e-3 of the first) failing
//! the run early rather than running on for minutes.
inline hvsph::SolverSettings with_collapse_limit(hvsph::SolverSettings s) {
  s.min_dt_fraction = 1e-3;
  return s;
}

inline void one_thread() {
#ifdef _OPENMP
  omp_set_num_threads(1);
#endif
}

//! The table row of a run (docs/stability.md, "Mie-Grüneisen cases"): case, interaction,
//! particles, the case's own measurement, budgets, steps, wall s, notes.
inline std::string row(const std::string& name, const std::string& interaction, const Outcome& o,
                       const std::string& measured) {
  std::ostringstream out;
  out << "| " << name << " | " << interaction << " | " << o.particles << " | ";
  if (o.faulted) {
    out << "**fails** | | " << o.steps << " | " << o.wall_seconds << " | " << o.fault << " |";
    return out.str();
  }
  out.precision(3);
  out << measured << " | " << o.mass_change << ", " << o.momentum_change << ", " << o.energy_change
      << " | " << o.steps << " | " << o.wall_seconds << " | min e " << o.min_e << " (margin "
      << o.floor_margin << ", " << o.floor_where << "), min p-p_min " << o.cutoff_margin
      << ", penetration " << o.penetration << " Δ, min dt/dt0 " << o.min_dt_ratio << " |";
  return out.str();
}

//! Asserts what every Mie-Grüneisen run that goes through must keep (beyond check_health):
//! e above its floor, p at or above the cut-off, no interpenetration beyond one spacing, and
//! the case's measured budgets; a documented failure of the floor or of the interpenetration
//! is asserted to be still there.
struct Budgets {
  double momentum, energy;  //!< bounds on |ΔP|/P and |ΔE|/E (1.25 × the worst measured)
};
inline void check_mg(const Outcome& o, const Budgets& b, bool penetration_holds = true,
                     bool floor_holds = true) {
  if (floor_holds) {
    CHECK(o.floor_margin >= 0.0);
  } else {
    CHECK(o.floor_margin < 0.0);  // a documented failure of the floor: still below it
  }
  CHECK(o.cutoff_margin >= -1e-12);
  if (penetration_holds) {
    CHECK(o.penetration < 1.0);
  } else {
    CHECK(o.penetration >= 1.0);  // a documented interpenetration
  }
  CHECK(o.momentum_change <= b.momentum);
  CHECK(o.energy_change <= b.energy);
}

}  // namespace mg

// ctest-labels: stability slow
// (`slow`: 30 s in Release but 416 s under the sanitizers, so the ci-asan workflow leaves it out)
// Noh's implosion and the Sedov-Taylor blast (issue 4's stress suite), at resolutions that run
// in seconds on one OpenMP thread, against their exact answers (docs/physics.md §4):
//   - Noh (1987): planar in 1D (two cold streams colliding at x = 0), cylindrical in RZ (a slab of
//     rings z ∈ [0, 1.6], r ∈ [0, 1], v_r = -1, measured in |z - 0.8| < 0.1, which the disturbance
//     from the slab's ends does not reach by t = 0.6), spherical in 3D (a coarse ball, v = -x/|x|);
//     γ = 5/3, ρ0 = 1, e0 = 1e-8, v0 = 1, t = 0.6: shock at r = 0.2, ρ = 4, 16, 64 behind it, e =
//     0.5. Each with Standard<MonaghanViscosity, ArtificialConductivity>,
//     Standard<MonaghanViscosity, NoHeatFlux> and Riemann. Measured: the post-shock density (median
//     over 0.05 < r < 0.15), the shock position (where the median density in bins of 0.01 (3D:
//     0.025) crosses half-way between the measured inside value and the exact value just ahead,
//     (ρ_post + ρ_out(r_s))/2), and the wall heating at the centre (mean ρ and e of the innermost
//     particles, against ρ_in and 0.5). RZ: the slab's two end layers are held at rest (a cold
//     wall; with free ends the shocked gas on the axis jets out of the ends and the run fails, kept
//     below).
//   - Sedov-Taylor in RZ: E = 1 in the rings within 2Δ of the origin of z ∈ [-L, L], r ∈ [0, L],
//     γ = 5/3, t = 0.1: R = 1.15167 (E t²/ρ0)^(1/5) = 0.45849; the shock radius measured as the
//     outer half-way crossing between the peak of the binned median density and ρ0.
//     Also in 3D, coarse (Δ = 0.08): a known miss of the 3 % goal, kept as a should_fail case.
// For every run that goes through: every x, v, ρ, e finite, ρ > 0 and c > 0 after every step,
// no ring at r < 0 (RZ), mass exact to 1e-14, and the total energy budget within the bound of
// its case. Every outer surface is free (but the held z ends of the RZ Noh slab) and meets cold
// gas at p ≈ 0 (Noh: p0 = 6.7e-9, Sedov: p0 = 6.7e-7), and no wave reaches it by the end time (the
// domains are sized for it: Noh's inflow from r = 1 is still 0.2 outside the shock at t = 0.6; the
// Sedov shock is at 0.46 of L = 0.6), so the exact budget is ΔE = 0. Bounds are the measured values
// (table below) with a margin; the values come from `ctest -L stability -V -R noh` (MESSAGE lines).
#include <doctest/doctest.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <hvsph/analysis/blast_profile.hpp>
#include <hvsph/analysis/conservation.hpp>
#include <hvsph/dimension/axisymmetric.hpp>
#include <hvsph/dimension/cartesian.hpp>
#include <hvsph/eos/ideal_gas.hpp>
#include <hvsph/interaction/riemann_contact.hpp>
#include <hvsph/interaction/standard.hpp>
#include <hvsph/kernel/cubic_bspline.hpp>
#include <hvsph/scene/noh.hpp>
#include <hvsph/scene/sedov.hpp>
#include <hvsph/solver.hpp>
#include <limits>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "stability_checks.hpp"
#include "support.hpp"

#include "unity_namespace.hpp"

namespace HVSPH_UNITY_ID {

namespace {

using hvsph::Axisymmetric;
using hvsph::Line;
using hvsph::Space;

template <class D, class I>
using GasSolver = hvsph::Solver<D, hvsph::CubicBSpline, I, hvsph::IdealGas>;

//! What one run gave.
struct Outcome {
  bool faulted = false;
  std::string fault;
  bool all_finite = true;
  bool axis_crossed = false;                                 // RZ: a ring at r < 0
  double min_rho = std::numeric_limits<double>::infinity();  // over free particles and steps
  double min_c = std::numeric_limits<double>::infinity();
  double mass_change = 0.0;    //!< |ΔM|/M
  double energy_change = 0.0;  //!< |ΔE|/E(0), E = kinetic + internal (exact: 0)
  double post_rho = 0.0;       //!< median ρ over the post-shock band
  double shock = 0.0;          //!< shock position / radius
  double wall_rho = 0.0;       //!< mean ρ of the innermost particles
  double wall_e = 0.0;         //!< mean e of the innermost particles
  double peak_rho = 0.0;       //!< Sedov: peak of the binned median density
  double peak_radius = 0.0;    //!< Sedov: the centre of the peak's bin
  double kinetic_share = 0.0;  //!< Sedov: kinetic energy / total energy at the end
  double inner_share = 0.0;    //!< Sedov: share of the total energy within R_exact/2
  std::size_t particles = 0, steps = 0;
  double wall_seconds = 0.0;
};

//! Runs the solver to t_end on one thread, checking every step (see the file comment).
template <class D, class I>
Outcome run_checked(hvsph::Particles<D> particles, const hvsph::IdealGas& eos, double t_end,
                    GasSolver<D, I>*& keep, std::unique_ptr<GasSolver<D, I>>& owner,
                    double eta = 0.0) {
  Outcome o;
  hvsph::SolverSettings settings;
  // 1D: the shock tubes' smoothing (η = 1.45, ShockTube::recommended_settings); else η = 1.2,
  // unless the caller asks for another.
  if constexpr (std::is_same_v<D, Line>) settings.eta = 1.45;
  if (eta > 0.0) settings.eta = eta;
  settings.min_dt_fraction = 1e-3;  // a collapsing step fails the run early
  const auto start = std::chrono::steady_clock::now();
  owner = std::make_unique<GasSolver<D, I>>(std::move(particles), std::vector{eos}, I{}, settings);
  keep = owner.get();
  GasSolver<D, I>& solver = *owner;
  const hvsph::Budget<D> before = solver.budget();
  try {
    solver.run_until(t_end,
                     [&](const auto& s, const hvsph::TimeStepInfo&) { observe_state(o, s); });
  } catch (const std::exception& e) {
    o.faulted = true;
    o.fault = e.what();
  }
  o.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  o.steps = solver.steps();
  o.particles = solver.particles().size();
  const hvsph::Budget<D> after = solver.budget();
  o.mass_change = hvsph::relative_change(before.mass, after.mass);
  o.energy_change = hvsph::relative_change(before.total_energy(), after.total_energy());
  return o;
}

//! Noh geometry: dimension d of the implosion and the lattice spacing of each.
template <class D>
constexpr int noh_dims() {
  if constexpr (std::is_same_v<D, Line>)
    return 1;
  else if constexpr (std::is_same_v<D, Axisymmetric>)
    return 2;
  else
    return 3;
}

//! Noh's set-up for geometry D at the resolution of this test.
template <class D>
hvsph::NohImplosion noh_setup(bool held_ends = true, double spacing = 0.0) {
  hvsph::NohImplosion noh;
  if constexpr (std::is_same_v<D, Line>) {
    noh.spacing = 0.005;  // 400 particles
  } else if constexpr (std::is_same_v<D, Axisymmetric>) {
    noh.spacing = spacing > 0.0 ? spacing : 0.04;  // 40 x 25 rings
    noh.held_end_layers = held_ends ? 2 : 0;
  } else {
    noh.spacing = 0.12;  // a ball of radius 0.85
    noh.extent = 0.85;
  }
  return noh;
}

template <class D, class I>
Outcome run_noh(bool held_ends = true, double spacing = 0.0) {
  const hvsph::NohImplosion noh = noh_setup<D>(held_ends, spacing);
  GasSolver<D, I>* solver = nullptr;
  std::unique_ptr<GasSolver<D, I>> owner;
  Outcome o = run_checked<D, I>(noh.template build<D>(), noh.eos(), noh.end_time, solver, owner);
  if (o.faulted) return o;
  const hvsph::NohMeasurement m = hvsph::measure_noh(noh, solver->particles());
  o.post_rho = m.post_shock_density;
  o.shock = m.shock_radius;
  o.wall_rho = m.wall_density;
  o.wall_e = m.wall_energy;
  return o;
}

template <class D, class I>
Outcome run_sedov(const hvsph::SedovBlast& sedov, double eta = 0.0, double bins_per_spacing = 2) {
  GasSolver<D, I>* solver = nullptr;
  std::unique_ptr<GasSolver<D, I>> owner;
  Outcome o =
      run_checked<D, I>(sedov.template build<D>(), sedov.eos(), sedov.end_time, solver, owner, eta);
  if (o.faulted) return o;
  const hvsph::SedovMeasurement m =
      hvsph::measure_sedov(sedov, solver->particles(), bins_per_spacing);
  o.kinetic_share = m.kinetic_share;
  o.inner_share = m.inner_share;
  o.peak_rho = m.peak_density;
  o.peak_radius = m.peak_radius;
  o.shock = m.shock_radius;
  return o;
}

void report(const char* name, const char* interaction, const Outcome& o, double post_exact,
            double shock_exact, double wall_exact_e) {
  if (o.faulted) {
    MESSAGE("| " << std::string(name) << " | " << std::string(interaction) << " | " << o.particles
                 << " | FAILED | | | | " << o.steps << " | " << o.wall_seconds << " | " << o.fault
                 << " |");
    return;
  }
  MESSAGE("| " << std::string(name) << " | " << std::string(interaction) << " | " << o.particles
               << " | ρ " << o.post_rho << " (" << post_exact << ") | r_s " << o.shock << " ("
               << shock_exact << ") | wall ρ " << o.wall_rho << ", e " << o.wall_e << " ("
               << wall_exact_e << ") | ΔM " << o.mass_change << ", ΔE " << o.energy_change << " | "
               << o.steps << " | " << o.wall_seconds << " | min ρ " << o.min_rho << ", min c "
               << o.min_c << ", peak ρ " << o.peak_rho << " |");
}

void one_thread() {
#ifdef _OPENMP
  omp_set_num_threads(1);
#endif
}

//! Bounds of one Noh run (from the measured table, with a margin).
struct NohBounds {
  double post_lo, post_hi;    //!< median post-shock ρ
  double shock_lo, shock_hi;  //!< shock position (NaN: not resolved, reported only)
  double wall_rho_lo;         //!< mean ρ of the innermost particles, at least
  double wall_e_hi;           //!< mean e of the innermost particles, at most
  double energy;              //!< |ΔE|/E(0), at most
};

//! Runs Noh in geometry D with interaction I (RZ: held ends unless free_ends) and checks the
//! bounds (check_health of stability_checks.hpp first), or, for a documented failure (fault !=
//! nullptr), that it still fails that way.
template <class D, class I>
void check_noh(const char* name, const char* interaction, const NohBounds& b,
               const char* fault = nullptr, bool free_ends = false) {
  one_thread();
  const hvsph::NohImplosion noh = noh_setup<D>(!free_ends);
  const Outcome o = run_noh<D, I>(!free_ends);
  report(name, interaction, o, noh.post_shock_density(noh_dims<D>()), noh.shock_radius(),
         noh.post_shock_energy());
  CAPTURE(std::string(name));
  CAPTURE(std::string(interaction));
  if (!check_health(o, fault)) return;
  CHECK(o.energy_change <= b.energy);
  CHECK(o.post_rho >= b.post_lo);
  CHECK(o.post_rho <= b.post_hi);
  if (!std::isnan(b.shock_lo)) {
    CHECK(o.shock >= b.shock_lo);
    CHECK(o.shock <= b.shock_hi);
  }
  CHECK(o.wall_rho >= b.wall_rho_lo);
  CHECK(o.wall_e <= b.wall_e_hi);
}

const char* const negative_rho = "non-positive or non-finite rho";
constexpr double not_resolved = std::numeric_limits<double>::quiet_NaN();

}  // namespace

// Measured (one OpenMP thread, g++ 12 Release, `ctest -L stability -V -R noh`, about 30 s for the
// file; exact: Noh 1987). ρ_post: median over 0.05 < r < 0.15; r_s: half-way crossing (file
// comment); wall: mean ρ and e of the innermost particles (exact ρ_post and 0.5); ΔE = |ΔE|/E(0);
// t = 0.6.
//   case       interaction      N     ρ_post (exact)  r_s (0.2)  wall ρ  wall e  ΔE      steps  s
//   planar 1D  standard         400   4.655 (4)       0.1887     3.912   0.601   7.9e-5  3566 0.61
//   planar 1D  standard-noheat  400   4.857 (4)       0.1834     2.723   1.114   8.0e-5  4028 0.64
//   planar 1D  riemann          400   2.240 (4)       0.2824     2.104   0.542   1.3e-4  3371 0.73
//   cyl RZ     standard         1000  13.71 (16)      0.2241     13.79   0.681   2.8e-2   268 0.94
//   cyl RZ     standard-noheat  1000  12.58 (16)      0.2320     5.161   2.824   1.3e-2   329 1.19
//   cyl RZ     riemann          1000  FAILS: ρ < 0 at t = 0.27 (z = 0.10, r = 0.27, at the wall)
//   cyl free   standard         1000  13.20 (16)      0.2254     12.76   0.686   1.5e-5   265 1.40
//              (failed, ρ < 0 at t = 0.54, a ring jetting out of the end, until the RZ pair mass
//              was regularised as 1/max(r, h/4))
//   sph 3D     standard         1472  13.59 (64)      (none)     13.97   0.986   1.2e-5    86 1.66
//   sph 3D     standard-noheat  1472  11.31 (64)      (0.278)    8.981   2.023   1.3e-5    94 1.63
//   sph 3D     riemann          1472  8.807 (64)      (none)     7.488   0.765   1.5e-4   118 1.97
// Issue 18's schemes (summation density, two-shock solver, compatible flux):
//   planar 1D  riemann-sum      400   4.000 (4)       0.2019     2.633   0.856   4.7e-6  4009 0.62
//   planar 1D  riemann2-sum     400   4.000 (4)       0.2014     3.361   0.476   1.6e-5  6461 1.42
//   cyl RZ     riemann-sum      1000  FAILS: time step collapses at t = 0.44 (r = 0.04, z = 0.27)
//   cyl RZ     riemann2-sum     1000  FAILS: v non-finite at t = 0.24 (a ring beside the held end)
//   cyl free   riemann-sum      1000  FAILS: e < 0 at t = 0.16 (a ring near the axis, z = 0.04)
//   sph 3D     riemann-sum      1472  11.32 (64)      0.2934     8.769   2.085   2.1e-5   107 0.87
// Planar: within 1 % of ρ = 4 and r_s = 0.2 (the goal), where the seed's scheme is at 2.24 and
// 0.282. RZ: the compatible flux's hoop terms are still those of the seed's flux (total energy
// exact, each ring's entropy not): the goals there (Noh ρ_post within 5 %) are missed.
// The RZ energy change is the work of the held end walls on the gas (their forces have no
// reaction); the Cartesian runs have no held particles and keep energy to the time integration.
// 3D at Δ = 0.12 does not resolve the spherical shock (ρ_post below the exact pre-shock 16 at
// r = 0.2, so the half-way level is never crossed, or, without heat flux, crossed at 0.28).
TEST_CASE("noh planar 1D") {
  check_noh<Line, hvsph::Standard<>>("noh-planar", "standard",
                                     {4.4, 4.9, 0.180, 0.198, 3.7, 0.65, 1e-4});
  check_noh<Line, hvsph::StandardNoHeatFlux>("noh-planar", "standard-noheat",
                                             {4.6, 5.1, 0.175, 0.193, 2.5, 1.2, 1e-4});
  // Riemann (acoustic contact on a gas with c0 = 1e-4): under-compressed, the shock 40 % ahead.
  check_noh<Line, hvsph::Riemann>("noh-planar", "riemann",
                                  {2.1, 2.4, 0.27, 0.295, 2.0, 0.6, 1.6e-4});
  // Issue 18: the goal, ρ_post and r_s within 1 %; wall and energy bounds from the table.
  check_noh<Line, hvsph::RiemannSum>("noh-planar", "riemann-sum",
                                     {3.96, 4.04, 0.198, 0.202, 2.4, 0.95, 1e-5});
  check_noh<Line, hvsph::Riemann2Sum>("noh-planar", "riemann2-sum",
                                      {3.96, 4.04, 0.198, 0.202, 3.1, 0.55, 4e-5});
  // Inutsuka's switch takes the wall's strong compression to first order: riemann-sum's heating
  check_noh<Line, hvsph::Riemann2SwitchedSum>("noh-planar", "riemann2s-sum",
                                              {3.96, 4.04, 0.198, 0.202, 2.4, 0.95, 4e-5});
  // Price's heat flux takes the wall heating down (wall ρ 3.52 and 3.93, e 0.572 and 0.510)
  check_noh<Line, hvsph::RiemannConductingSum>("noh-planar", "riemann-hf-sum",
                                               {3.96, 4.04, 0.198, 0.202, 3.3, 0.62, 1e-5});
  check_noh<Line, hvsph::Riemann2ConductingSum>("noh-planar", "riemann2-hf-sum",
                                                {3.96, 4.04, 0.198, 0.202, 3.7, 0.55, 4e-5});
  check_noh<Line, hvsph::RiemannHllcSum>("noh-planar", "riemann-hllc-sum",
                                         {3.96, 4.04, 0.198, 0.202, 2.4, 0.95, 1e-5});
  check_noh<Line, hvsph::RiemannExactSum>("noh-planar", "riemann-exact-sum",
                                          {3.96, 4.04, 0.198, 0.202, 2.4, 0.95, 1e-5});
}
//! ∫|ρ - ρ_exact| dx over 0.05 ≤ |x| ≤ 0.35 of planar Noh at t = 0.6 (mean of the two sides; a
//! particle's volume m/ρ as its dx), the measure of Spheral's Noh regression references.
template <class I>
double noh_planar_l1(double spacing) {
  hvsph::NohImplosion noh;
  noh.spacing = spacing;
  GasSolver<Line, I>* solver = nullptr;
  std::unique_ptr<GasSolver<Line, I>> owner;
  const Outcome o = run_checked<Line, I>(noh.build<Line>(), noh.eos(), noh.end_time, solver, owner);
  REQUIRE_MESSAGE(!o.faulted, o.fault);
  const hvsph::Particles<Line>& p = solver->particles();
  double sum = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double r = std::abs(p.x[i][0]);
    if (r < 0.05 || r > 0.35) continue;
    const double exact = r < noh.shock_radius() ? noh.post_shock_density(1) : noh.density;
    sum += std::abs(p.rho[i] - exact) * p.m[i] / p.rho[i];
  }
  return 0.5 * sum;
}

// Issue 18's goal at 100 particles per unit length (Δ = 0.01): ≤ 0.015, where Spheral's
// regression references are 0.048 (GSPH) and 0.054 (SPH). Measured: riemann 0.511,
// standard 0.113, riemann-sum 0.0148, riemann2-sum 0.0118 (0.0073 and 0.0058 at Δ = 0.005);
// with riemann-sum's two-shock solver swapped: HLLC 0.0157 (Davis's impedances, 1.5 times the
// Hugoniot's in the cold inflow: more dissipation), the exact solver 0.0143; Inutsuka's switch
// (riemann2s-sum) 0.0143; Price's heat flux 0.0165 (riemann-hf-sum: the shock smeared further)
// and 0.0098 (riemann2-hf-sum: the wall heating gone). HLLC and riemann-hf-sum, which miss it,
// are not held to the goal.
TEST_CASE("noh planar 1D: the density error integral of issue 18's schemes") {
  one_thread();
  const double sum = noh_planar_l1<hvsph::RiemannSum>(0.01);
  const double reconstructed = noh_planar_l1<hvsph::Riemann2Sum>(0.01);
  const double switched = noh_planar_l1<hvsph::Riemann2SwitchedSum>(0.01);
  const double conducting = noh_planar_l1<hvsph::RiemannConductingSum>(0.01);
  const double conducting2 = noh_planar_l1<hvsph::Riemann2ConductingSum>(0.01);
  const double hllc = noh_planar_l1<hvsph::RiemannHllcSum>(0.01);
  const double exact = noh_planar_l1<hvsph::RiemannExactSum>(0.01);
  MESSAGE("∫|ρ - ρ_exact| over [0.05, 0.35], Δ = 0.01: riemann-sum "
          << sum << ", riemann2-sum " << reconstructed << ", riemann2s-sum " << switched
          << ", riemann-hf-sum " << conducting << ", riemann2-hf-sum " << conducting2
          << ", riemann-hllc-sum " << hllc << ", riemann-exact-sum " << exact);
  CHECK(sum <= 0.015);
  CHECK(reconstructed <= 0.015);
  CHECK(switched <= 0.015);
  CHECK(conducting2 <= 0.015);
  CHECK(exact <= sum);  // the reference solver is the least dissipative first-order one
  CHECK(hllc >= sum);
}

TEST_CASE("noh cylindrical RZ") {
  check_noh<Axisymmetric, hvsph::Standard<>>("noh-cyl", "standard",
                                             {13.0, 14.4, 0.215, 0.235, 13.0, 0.75, 0.035});
  check_noh<Axisymmetric, hvsph::StandardNoHeatFlux>("noh-cyl", "standard-noheat",
                                                     {12.0, 13.2, 0.222, 0.242, 4.6, 3.1, 0.0165});
  // Documented failure: a ring in the cold inflow next to the held end goes to ρ < 0.
  check_noh<Axisymmetric, hvsph::Riemann>("noh-cyl", "riemann", {}, negative_rho);
  // Issue 18's gas schemes, with the compatible flux's variational hoop terms (docs/physics.md
  // §7): they run through, over-compressed at this resolution by the rings next to the axis. At
  // Δ = 0.02 (the RZ measurement case below): riemann-sum ρ 17.55, r_s 0.2088;
  // riemann-hllc-sum 16.88, 0.2118; riemann2-sum 15.75 (-1.6 %), 0.2136. With the seed flux's hoop
  // terms instead they failed, a ring beside the axis heating without bound.
  check_noh<Axisymmetric, hvsph::RiemannSum>("noh-cyl", "riemann-sum",
                                             {16.7, 18.1, 0.20, 0.22, 5.0, 2.3, 0.035});
  check_noh<Axisymmetric, hvsph::RiemannHllcSum>("noh-cyl", "riemann-hllc-sum",
                                                 {14.4, 15.8, 0.21, 0.23, 4.5, 2.6, 0.02});
  // The free-ended slab (it failed, a ring on the axis jetting out of the end, before the RZ
  // pair mass was regularised near the axis).
  check_noh<Axisymmetric, hvsph::Standard<>>(
      "noh-cyl-free-ends", "standard", {12.5, 13.9, 0.215, 0.235, 12.0, 0.75, 2e-5}, nullptr, true);
}
TEST_CASE("noh spherical 3D") {
  check_noh<Space, hvsph::Standard<>>("noh-sph", "standard",
                                      {12.9, 14.3, not_resolved, 0, 13.2, 1.08, 1.5e-5});
  check_noh<Space, hvsph::StandardNoHeatFlux>("noh-sph", "standard-noheat",
                                              {10.7, 11.9, not_resolved, 0, 8.5, 2.2, 1.6e-5});
  check_noh<Space, hvsph::Riemann>("noh-sph", "riemann",
                                   {8.3, 9.3, not_resolved, 0, 7.1, 0.84, 1.9e-4});
}

template <class I>
void check_sedov(const char* interaction, double shock_tolerance, double energy_bound,
                 const char* fault = nullptr) {
  one_thread();
  hvsph::SedovBlast sedov;
  sedov.extent = 0.6;  // 60 x 30 rings; R(0.1) + 4 spacings = 0.54
  const Outcome o = run_sedov<Axisymmetric, I>(sedov);
  report("sedov-rz", interaction, o, sedov.post_shock_density(), sedov.shock_radius(), 0);
  CAPTURE(std::string(interaction));
  if (!check_health(o, fault)) return;
  CHECK(o.energy_change <= energy_bound);
  CHECK(o.shock == doctest::Approx(sedov.shock_radius()).epsilon(shock_tolerance));
}

// Measured (as above; exact R = 0.45849 at t = 0.1, Sedov 1959, ξ0 = 1.15167):
//   interaction      N     R            peak ρ (exact 4)  ΔE      steps wall s
//   standard         1800  0.4645 (+1.3 %)  2.44          3.3e-4   266   1.58
//   standard-noheat  1800  FAILS: ρ < 0 at t = 0.075 (a hot ring jetting along the axis, v = 70)
//   riemann          1800  FAILS at t = 0.024 in the cold gas ahead of the shock (ρ < 0, or since
//                          the regularised RZ pair mass a non-finite v)
//   riemann-sum      1800  0.4663 (+1.7 %)  3.00          5.8e-4   407   1.7
//   riemann-hllc-sum 1800  0.4690 (+2.3 %)  2.90          5.4e-4   385   1.4  (RZ measurement case)
//   (before the compatible flux's variational hoop terms both failed by t = 0.06, a ring beside
//   the axis heating without bound; riemann2-sum ran with a spurious peak of 10.9 on the axis)
TEST_CASE("noh sedov RZ") {
  check_sedov<hvsph::Standard<>>("standard", 0.03, 4e-4);
  check_sedov<hvsph::StandardNoHeatFlux>("standard-noheat", 0.03, 1, negative_rho);
  check_sedov<hvsph::Riemann>("riemann", 0.03, 1, "non-finite");
  // Issue 18's goal, R within 3 % at Δ = 0.02 in RZ: riemann-sum +1.7 %.
  check_sedov<hvsph::RiemannSum>("riemann-sum", 0.03, 8e-4);
}

TEST_CASE("noh sedov: set-ups name bad parameters") {
  hvsph::NohImplosion noh;
  noh.spacing = -1;
  CHECK(contains(what_of([&] { noh.validate(); }), "NohImplosion: spacing must be > 0"));
  noh = {};
  noh.extent = 0.7;  // the inflow from r = 0.7 reaches the shock before t = 0.6
  CHECK(contains(what_of([&] { noh.validate(); }), "NohImplosion: extent must be >"));
  noh = {};
  noh.gamma = 1.0;
  CHECK(contains(what_of([&] { noh.build<Line>(); }), "NohImplosion: gamma must be > 1"));
  hvsph::SedovBlast sedov;
  sedov.gamma = 1.3;
  CHECK(contains(what_of([&] { sedov.validate(); }), "SedovBlast: gamma must be 5/3 or 1.4"));
  sedov = {};
  sedov.extent = 0.4;
  CHECK(contains(what_of([&] { sedov.validate(); }), "SedovBlast: extent must be >"));
  sedov = {};
  sedov.deposit_radius = 0.001;
  CHECK(contains(what_of([&] { sedov.validate(); }), "SedovBlast: deposit_radius must be >="));
  // exact answers
  CHECK(hvsph::NohImplosion{}.shock_radius() == doctest::Approx(0.2));
  CHECK(hvsph::NohImplosion{}.post_shock_density(3) == doctest::Approx(64.0));
  CHECK(hvsph::NohImplosion{}.pre_shock_density(2, 0.2, 0.6) == doctest::Approx(4.0));
  CHECK(hvsph::SedovBlast{}.shock_radius() == doctest::Approx(0.45849).epsilon(1e-4));
  // the deposit is exact: Σ m e = E + the ambient gas's
  sedov = {};
  const auto p = sedov.build<Axisymmetric>();
  double internal = 0.0, mass = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    internal += p.m[i] * p.e[i];
    if (p.x[i].norm() > sedov.deposit_radius) mass += p.m[i];
  }
  CHECK(internal == doctest::Approx(sedov.blast_energy + mass * sedov.ambient_energy));
  // through the kernel: Σ m e = E + the whole gas's ambient energy, the centre hottest (summed
  // in long double: 512000 terms in double lose 1e-11 of the sum)
  sedov.deposit_through_kernel = true;
  const auto q = sedov.build<Space>();
  long double kernel_internal = 0.0L, total_mass = 0.0L;
  double hottest = 0.0, hottest_r = 1.0;
  for (std::size_t i = 0; i < q.size(); ++i) {
    kernel_internal += static_cast<long double>(q.m[i]) * q.e[i];
    total_mass += q.m[i];
    if (q.e[i] > hottest) {
      hottest = q.e[i];
      hottest_r = q.x[i].norm();
    }
  }
  CHECK(static_cast<double>(kernel_internal) ==
        doctest::Approx(static_cast<double>(sedov.blast_energy + total_mass * sedov.ambient_energy))
            .epsilon(1e-13));
  CHECK(hottest_r < sedov.spacing);  // one of the eight particles next to the origin
  // SPH-EXA's Gaussian: the same sum, and never with the kernel deposit
  sedov.gaussian_width = 0.1;
  sedov.deposit_radius = 0.5;
  CHECK(contains(what_of([&] { sedov.validate(); }),
                 "SedovBlast: gaussian_width must be 0 with deposit_through_kernel"));
  sedov.deposit_through_kernel = false;
  const auto g = sedov.build<Space>();
  long double gaussian_internal = 0.0L;
  for (std::size_t i = 0; i < g.size(); ++i)
    gaussian_internal += static_cast<long double>(g.m[i]) * g.e[i];
  CHECK(static_cast<double>(gaussian_internal) ==
        doctest::Approx(static_cast<double>(sedov.blast_energy + total_mass * sedov.ambient_energy))
            .epsilon(1e-13));
}

namespace {

//! The 3D Sedov blast, coarse: a cube [-0.8, 0.8]³ at Δ = 0.08 (8000 particles), E in the 8
//! particles nearest the origin (|x| = 0.069 < deposit_radius 0.1); run once for both cases.
const hvsph::SedovBlast& sedov_3d_setup() {
  static const hvsph::SedovBlast sedov = [] {
    hvsph::SedovBlast s;
    s.spacing = 0.08;
    s.extent = 0.8;
    s.deposit_radius = 0.1;
    return s;
  }();
  return sedov;
}
const Outcome& sedov_3d() {
  static const Outcome o = [] {
    one_thread();
    return run_sedov<Space, hvsph::Standard<>>(sedov_3d_setup());
  }();
  return o;
}

}  // namespace

// Measured (as above): standard, 8000 particles, R = 0.5305 (+15.7 % of 0.45849), peak ρ 1.29,
// ΔE 3.6e-4, 34 steps, 3.5 s. At Δ = 0.05 (21952 particles, not run here: 18 s) R = 0.4879
// (+6.4 %), peak ρ 1.60: converging, but not within 3 % at a resolution this file can afford.
TEST_CASE("noh sedov 3D: runs, keeps mass and energy, shock where measured") {
  const hvsph::SedovBlast& sedov = sedov_3d_setup();
  const Outcome& o = sedov_3d();
  report("sedov-3d", "standard", o, sedov.post_shock_density(), sedov.shock_radius(), 0);
  REQUIRE_MESSAGE(!o.faulted, o.fault);
  CHECK(o.all_finite);
  CHECK(o.min_rho > 0.0);
  CHECK(o.min_c > 0.0);
  CHECK(o.mass_change <= 1e-14);
  CHECK(o.energy_change <= 4.5e-4);
  CHECK(o.shock >= 0.51);
  CHECK(o.shock <= 0.55);
}
// The goal, a known miss at this resolution (see above): kept, expected to fail.
TEST_CASE("noh sedov 3D: shock radius within 3 % (known miss at Δ = 0.08)" *
          doctest::should_fail()) {
  CHECK(sedov_3d().shock == doctest::Approx(sedov_3d_setup().shock_radius()).epsilon(0.03));
}

// Issue 18's Sedov goal and the figures of docs/validation.md behind it, a measurement of about
// 5 minutes, skipped in CI: run it with
//   build/release/tests/test_stability_noh_sedov --no-skip -tc="*measurement*" -s
// It prints standard and riemann-sum at Δ = 0.08, 0.05 and 0.034, the energy deposited uniformly
// and, at 0.05, through the kernel (SedovBlast::deposit_through_kernel, R_dep = 2.4 Δ). Measured
// (one thread): riemann-sum R +13.6, +3.3, +1.6 % (peak ρ 1.39, 2.01, 2.39); standard +15.7,
// +6.3, +3.4 % (1.29, 1.60, 1.92); through the kernel at 0.05: +3.5 % and +6.4 %.
TEST_CASE("noh sedov 3D: riemann-sum's shock radius within 3 % at Δ = 0.034 (measurement)" *
          doctest::skip()) {
  one_thread();
  const auto run = [](const char* name, auto interaction, double spacing, bool kernel) {
    hvsph::SedovBlast sedov;
    sedov.spacing = spacing;
    sedov.extent = 0.8;
    sedov.deposit_through_kernel = kernel;
    sedov.deposit_radius = kernel ? 2.4 * spacing : std::max(0.1, 1.25 * spacing);
    const Outcome o = run_sedov<Space, decltype(interaction)>(sedov);
    REQUIRE_MESSAGE(!o.faulted, o.fault);
    MESSAGE(std::string(name) << ", Δ = " << spacing << (kernel ? ", through the kernel" : "")
                              << ": R " << o.shock << " ("
                              << 100 * (o.shock / sedov.shock_radius() - 1) << " %), peak ρ "
                              << o.peak_rho << " at r = " << o.peak_radius << ", " << o.particles
                              << " particles, " << o.steps << " steps, " << o.wall_seconds << " s");
    return o.shock / sedov.shock_radius() - 1.0;
  };
  for (const double spacing : {0.08, 0.05}) {
    run("standard", hvsph::Standard<>{}, spacing, false);
    run("riemann-sum", hvsph::RiemannSum{}, spacing, false);
  }
  run("standard", hvsph::Standard<>{}, 0.05, true);
  run("riemann-sum", hvsph::RiemannSum{}, 0.05, true);
  run("standard", hvsph::Standard<>{}, 0.034, false);
  CHECK(std::abs(run("riemann-sum", hvsph::RiemannSum{}, 0.034, false)) <= 0.03);
}

// SPH-EXA's 3D Sedov test on its own lattice (issue 18's row): 50³ particles on [-0.5, 0.5]³,
// ρ0 = E = 1, γ = 5/3, e = 1e-8 + E exp(-|x|²/w²)/Σ, w = 0.1, t = 0.07 (R = 0.3966), η = 1.42
// (about 95 neighbours within 2h on the lattice, as SPH-EXA's 100-neighbour target). Measured:
// the density peak's position against R (bins of Δ/4), peak ρ / 4, the kinetic share of the
// energy (Sedov 1959's solution: 0.283) and the share within R/2 (5.9 %). A measurement of
// minutes, skipped in CI: run it with
//   build/release/tests/test_stability_noh_sedov --no-skip -tc="*SPH-EXA*" -s
TEST_CASE("noh sedov 3D on SPH-EXA's lattice (measurement)" * doctest::skip()) {
  one_thread();
  const hvsph::SedovBlast sedov = hvsph::SedovBlast::sphexa_lattice();
  const auto run = [&](const char* name, auto interaction) {
    const Outcome o = run_sedov<Space, decltype(interaction)>(sedov, 1.42, 4);
    REQUIRE_MESSAGE(!o.faulted, o.fault);
    CHECK(o.min_rho > 0.0);
    MESSAGE(std::string(name) << ": peak at r = " << o.peak_radius << " ("
                              << 100 * (o.peak_radius / sedov.shock_radius() - 1)
                              << " % of R), peak ρ / 4 = " << o.peak_rho / 4 << ", R (half-way) "
                              << o.shock << ", kinetic share " << o.kinetic_share << ", within R/2 "
                              << o.inner_share << ", ΔE " << o.energy_change << ", " << o.particles
                              << " particles, " << o.steps << " steps, " << o.wall_seconds << " s");
  };
  run("riemann-sum", hvsph::RiemannSum{});
  run("riemann2-sum", hvsph::Riemann2Sum{});
  run("riemann2s-sum", hvsph::Riemann2SwitchedSum{});
  run("riemann2-hf-sum", hvsph::Riemann2ConductingSum{});
  run("standard", hvsph::Standard<>{});
}

// The RZ figures of issue 18 that CI does not run (docs/validation.md, docs/stability.md): Noh at
// Δ = 0.02 (4000 rings) with the gas schemes and standard, Sedov with riemann-hllc-sum. About
// 1 min, skipped in CI: build/release/tests/test_stability_noh_sedov --no-skip
// -tc="*RZ*measurement*" -s
TEST_CASE("noh sedov RZ: Noh at Δ = 0.02 and Sedov with HLLC (measurement)" * doctest::skip()) {
  one_thread();
  const auto noh = [](const char* name, auto interaction) {
    const Outcome o = run_noh<Axisymmetric, decltype(interaction)>(true, 0.02);
    report("noh-cyl, Δ = 0.02", name, o, 16.0, 0.2, 0.5);
    CHECK_MESSAGE(!o.faulted, o.fault);
  };
  noh("riemann-sum", hvsph::RiemannSum{});
  noh("riemann-hllc-sum", hvsph::RiemannHllcSum{});
  noh("riemann2-sum", hvsph::Riemann2Sum{});
  noh("riemann2s-sum", hvsph::Riemann2SwitchedSum{});
  noh("riemann-hf-sum", hvsph::RiemannConductingSum{});
  noh("riemann2-hf-sum", hvsph::Riemann2ConductingSum{});
  noh("standard", hvsph::Standard<>{});
  hvsph::SedovBlast sedov;
  sedov.extent = 0.6;
  const Outcome o = run_sedov<Axisymmetric, hvsph::RiemannHllcSum>(sedov);
  report("sedov-rz", "riemann-hllc-sum", o, sedov.post_shock_density(), sedov.shock_radius(), 0);
  CHECK_MESSAGE(!o.faulted, o.fault);
}

}  // namespace HVSPH_UNITY_ID

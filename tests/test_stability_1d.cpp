// ctest-labels: stability
// 1D ideal-gas stress cases (issue 4, "hard cases stay numerically stable"): every interaction of
// hvsph::shock_tube_schemes() on Toro's 123 (near vacuum), the left blast (pressure ratio 1e5),
// the collision of the two blast waves (Toro test 5), LeBlanc, and two colliding cold streams
// (planar Noh, Mach 1033), each at a resolution that runs in about a second, against the exact
// Riemann solution (hvsph::ExactRiemann). For every (case, interaction) that runs through:
//   - every x, v, ρ, e finite and ρ > 0 after every step (the solver throws otherwise);
//   - e > 0 and c > 0 at every free particle after every step (the floor of the ideal gas is
//     e = 0; IdealGas gives p = 0 below it, so e ≤ 0 would be a silent failure);
//   - mass exact to 1e-14 (relative);
//   - momentum and total energy budgets against the flux through the held ends (below);
//   - L1(ρ) over the analysed domain [A, B] within 1.25 × the worst measured over interactions.
// Every case runs with both integrators (SolverSettings::integrator: SSP-RK2, and the leapfrog of
// one evaluation a step), against the same expectations but for one energy bound of the leapfrog.
// A run whose time step falls below 1 % of its first step is counted as failed (a collapsing time
// step: SolverSettings::min_dt_fraction = 1e-2 here, 1e-6 by default); the failing pairs are kept
// and assert the fault (see `expectations`).
//
// Budgets. The tube ends are 8 held layers at the initial states, moving at u_L and u_R, beyond a
// length of tube no signal crosses by t_end (ShockTube::build), so the free particles are a
// Lagrangian slab pushed by p_L at its left end and p_R at its right end. The exact budgets of
// such a slab are ΔP = (p_L - p_R) t and ΔE = (p_L u_L - p_R u_R) t (the work of the two ends);
// the held particles' own m v and m e stay constant. The test asserts
//   |ΔP - (p_L - p_R) t| / ((p_L + p_R) t + Σ m |v(0)|)   and   |ΔE - (p_L u_L - p_R u_R) t| /
//   E(0),
// sums over the whole tube. What is left is the discrete end force (the lattice sum standing for
// p·1 across a plane) and the time integration's energy error.
//
// Regenerate the table of docs/stability.md with `ctest -L stability -V` (MESSAGE lines). The
// runs use one OpenMP thread (check_case).
#include <doctest/doctest.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#include <hvsph/analysis/conservation.hpp>
#include <hvsph/analysis/exact_riemann.hpp>
#include <hvsph/analysis/l1_error.hpp>
#include <hvsph/interaction/named.hpp>
#include <hvsph/scene/shock_tube.hpp>
#include <hvsph/scene/shock_tube_run.hpp>
#include <hvsph/solver.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "support.hpp"

#include "unity_namespace.hpp"

namespace HVSPH_UNITY_ID {

namespace {

using hvsph::Line;
using hvsph::ShockTube;

//! What one run gave.
struct Outcome {
  bool faulted = false;
  std::string fault;  //!< what() of the exception that stopped the run
  double l1_rho = 0.0;
  double mass_change = 0.0;     //!< |ΔM| / M
  double momentum_error = 0.0;  //!< as in the file comment
  double energy_error = 0.0;    //!< as in the file comment
  double energy_drift = 0.0;    //!< |ΔE| / E(0) of the whole tube, without the end work
  double min_e = std::numeric_limits<double>::infinity();  //!< over free particles and steps
  double min_c = std::numeric_limits<double>::infinity();
  double min_dt_ratio = 1.0;  //!< smallest stable step over the first one
  bool all_finite = true;
  std::size_t steps = 0, particles_total = 0;
  double wall_seconds = 0.0;
};

constexpr double collapse_fraction = 1e-2;

template <class I>
Outcome run(const ShockTube& tube, hvsph::Integrator integrator) {
  Outcome o;
  hvsph::SolverSettings settings = ShockTube::recommended_settings();
  settings.min_dt_fraction = collapse_fraction;
  settings.integrator = integrator;
  const auto start = std::chrono::steady_clock::now();
  hvsph::Solver<Line, hvsph::CubicBSpline, I, hvsph::IdealGas> solver(
      tube.build(settings.eta), tube.materials(), I{}, settings);
  const hvsph::Budget<Line> before = solver.budget();
  double abs_momentum = 0.0;
  for (std::size_t i = 0; i < solver.particles().size(); ++i) {
    abs_momentum += solver.particles().m[i] * std::abs(solver.particles().v[i][0]);
  }
  double first_dt = 0.0;
  const auto inspect = [&](const auto& s) {
    const hvsph::Particles<Line>& p = s.particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
      o.all_finite = o.all_finite && std::isfinite(p.x[i][0]) && std::isfinite(p.v[i][0]) &&
                     std::isfinite(p.rho[i]) && std::isfinite(p.e[i]) && p.rho[i] > 0.0;
      if (p.held[i]) continue;
      o.min_e = std::min(o.min_e, p.e[i]);
      o.min_c = std::min(o.min_c, s.sound_speed(i));
    }
  };
  try {
    solver.run_until(tube.t_end, [&](const auto& s, const hvsph::TimeStepInfo& info) {
      if (info.limit != hvsph::TimeStepLimit::end_time) {
        if (first_dt == 0.0) first_dt = info.dt;
        o.min_dt_ratio = std::min(o.min_dt_ratio, info.dt / first_dt);
      }
      inspect(s);
    });
  } catch (const std::exception& e) {
    o.faulted = true;
    o.fault = e.what();
  }
  o.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  o.steps = solver.steps();
  const hvsph::Particles<Line>& p = solver.particles();
  o.particles_total = p.size();
  if (o.faulted) return o;

  const hvsph::Budget<Line> after = solver.budget();
  const double t = tube.t_end;
  const double pl = tube.left.p, pr = tube.right.p, ul = tube.left.u, ur = tube.right.u;
  o.mass_change = hvsph::relative_change(before.mass, after.mass);
  const double momentum_flux = (pl - pr) * t;
  o.momentum_error = std::abs(after.momentum[0] - before.momentum[0] - momentum_flux) /
                     ((pl + pr) * t + abs_momentum);
  const double work = (pl * ul - pr * ur) * t;
  o.energy_error =
      std::abs(after.total_energy() - before.total_energy() - work) / before.total_energy();
  o.energy_drift = hvsph::relative_change(before.total_energy(), after.total_energy());

  std::vector<double> x(p.size()), rho(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    x[i] = p.x[i][0];
    rho[i] = p.rho[i];
  }
  const hvsph::ExactRiemann exact = tube.exact();
  o.l1_rho = hvsph::l1_error(x, rho, tube.domain_lo, tube.domain_hi,
                             [&](double xi) { return exact.sample((xi - tube.x0) / t).rho; });
  return o;
}

//! The run of the interaction called `name`, one of hvsph::shock_tube_schemes() (their types:
//! hvsph::ShockTubeInteractions, hvsph/interaction/named.hpp).
Outcome run_named(const std::string& name, const ShockTube& tube, hvsph::Integrator integrator) {
  return hvsph::with_interaction_named<hvsph::ShockTubeInteractions>(
      name, [&]<class I>(const hvsph::NamedInteraction<I>&) { return run<I>(tube, integrator); });
}

//! What a (case, interaction) is expected to do: run through with L1(ρ) ≤ l1_rho, or fail with
//! an exception whose message contains `fault`, or (negative_e) run through with e < 0 somewhere,
//! the documented failure of the energy floor, every other check still applying.
struct Expectation {
  const char* case_name;
  const char* scheme;
  double l1_rho;      //!< bound (1.25 × the worst measured over the interactions that run)
  const char* fault;  //!< nullptr: runs through
  bool negative_e = false;
  //! |ΔE| bound of this interaction where it differs from the case's (0: the case's): 1.25 × its
  //! worst over both integrators
  double energy_bound = 0.0;
};

//! Resolution of each case (particles inside [A, B] at t = 0) and its budget bounds (1.25 × the
//! worst measured, at least 1e-13 for the round-off of the symmetric cases).
struct CaseSettings {
  const char* name;
  int particles;
  double momentum_bound, energy_bound;
  double leapfrog_energy_bound = 0.0;  //!< with Integrator::leapfrog, where it differs (0: same)
};
const std::vector<CaseSettings> case_settings{
    {"123", 200, 1e-13, 6.1e-6},
    {"blast-left", 100, 1.43e-4, 1.25e-6},
    {"blast-collision", 100, 8.1e-6, 1.14e-5},
    // Not a budget at this resolution: the low-density particles (spacing 30, 2h = 87 at N = 100)
    // reach the held layers at the far left end, whose pair forces have no reaction, so the ends
    // push with more than p_L. Energy still balances (the held layers are at rest: no work).
    {"leblanc", 100, 0.53, 1.71e-4},
    // The leapfrog's energy error here: 1.91e-4 (riemann; SSP-RK2's worst is 9.5e-5).
    {"strong-shock", 100, 1e-13, 1.19e-4, 2.39e-4},
};

// Measured with OMP_NUM_THREADS=1 (g++ 12, Release; 2 shared cores, so the wall times are noisy):
// L1(ρ) over [A, B], energy and momentum budget errors (file comment), steps, wall s.
//   case            interaction   N    L1 rho   energy    momentum  steps  wall
//   123             standard      200  0.0625   4.85e-6   1.1e-16    107   0.15
//   123             riemann       200  0.0848   4.85e-6   5.4e-17    104   0.08
//   123             riemann-kc    200  0.0547   4.84e-6   8.2e-17    104   0.08
//   123             riemann2      200  0.0564   4.85e-6   1.7e-16    112   0.10
//   123             riemann2-kc   200  0.0636   4.85e-6   2.7e-16    112   0.09
//   blast-left      standard      100  0.140    1.57e-7   1.15e-4    997   0.23
//   blast-left      riemann       100  0.221    1.00e-6   1.15e-4    803   0.18
//   blast-left      riemann-kc    100  0.292    2.03e-7   1.15e-4   3147   0.70
//   blast-left      riemann2      100  0.0908   3.27e-7   1.15e-4    956   0.39
//   blast-left      riemann2-kc   100  FAILS: time step below 1 % of the first at t = 0.0059
//   blast-collision standard      100  1.35     9.02e-6   6.44e-6   2153   0.84
//   blast-collision riemann       100  2.76     2.87e-6   6.44e-6   1616   0.56
//   blast-collision riemann-kc    100  2.75     9.02e-6   6.44e-6   3844   1.25
//   blast-collision riemann2      100  2.22     4.92e-6   6.44e-6   2142   1.35
//   blast-collision riemann2-kc   100  5.07     9.05e-6   6.44e-6   9147   4.73
//   leblanc         standard      100  0.239    1.36e-4   0.415     4015   2.75
//   leblanc         riemann       100  0.198    5.76e-5   0.419     3797   2.03
//   leblanc         riemann-kc    100  0.233    5.03e-5   0.421     3795   1.40
//   leblanc         riemann2      100  0.197    4.19e-6   0.417     3991   1.99
//   leblanc         riemann2-kc   100  0.237    2.31e-6   0.419     3992   2.00
//   strong-shock    standard      100  0.338    1.57e-6   2.2e-17   1805   0.26
//   strong-shock    riemann       100  0.896    9.49e-5   1.3e-16   1739   0.28
//   strong-shock    riemann-kc    100  FAILS: time step below 1 % of the first at t = 0.053
//   strong-shock    riemann2      100  0.709    4.26e-5   4.4e-17   2309   0.58  e < 0: min -1.2e-6
//   strong-shock    riemann2-kc   100  FAILS: time step below 1 % of the first at t = 0.024
//   Issue 18 (SSP-RK2; the leapfrog within 5 % of these L1):
//   123             riemann-sum   200  0.0302   1.16e-5   8.8e-17    104   0.02
//   123             riemann2-sum  200  0.0222   4.74e-6   3.7e-16    105   0.03
//   blast-left      riemann-sum   100  0.0863   1.52e-7   1.15e-4    941   0.10
//   blast-left      riemann2-sum  100  0.114    2.28e-7   1.15e-4   1514   0.24
//   blast-collision riemann-sum   100  0.260    9.00e-6   6.44e-6   2091   0.27
//   blast-collision riemann2-sum  100  0.194    8.26e-6   6.44e-6   3118   0.56
//   leblanc         riemann-sum   100  0.0423   3.95e-4   0.381     1393   0.21
//   leblanc         riemann2-sum  100  0.0515   6.02e-4   0.378     1362   0.30
//   strong-shock    riemann-sum   100  0.0428   3.15e-6   2.2e-17   1994   0.23
//   strong-shock    riemann2-sum  100  0.0554   1.16e-5   2.6e-16   3264   0.53
//   123             riemann-hllc-sum  0.0270 4.95e-6 1.7e-16 104  0.02 (leapfrog 3.41e-6)
//   123             riemann-exact-sum 0.0258 4.66e-6 5.3e-16 104  0.05 (leapfrog 4.31e-6)
//   blast-left      riemann-hllc-sum  0.0866 1.44e-7 1.15e-4 898  0.09
//   blast-left      riemann-exact-sum 0.0863 1.59e-7 1.15e-4 962  0.33
//   blast-collision riemann-hllc-sum  0.277  9.07e-6 6.44e-6 2005 0.23
//   blast-collision riemann-exact-sum 0.250  8.93e-6 6.44e-6 2136 0.84
//   leblanc         riemann-hllc-sum  0.0496 2.37e-4 0.382   1317 0.18 (leapfrog 9.35e-5)
//   leblanc         riemann-exact-sum 0.0594 5.72e-5 0.386   1356 1.01 (leapfrog 1.87e-4)
//   strong-shock    riemann-hllc-sum  0.0435 2.22e-6 6.6e-17 1904 0.20
//   strong-shock    riemann-exact-sum 0.0422 3.64e-6 8.8e-17 2062 0.72
//   123             riemann2s-sum 0.0222 4.74e-6 3.7e-16 105  0.03
//   blast-left      riemann2s-sum 0.115  2.30e-7 1.15e-4 962  0.15
//   blast-collision riemann2s-sum 0.253  3.22e-6 6.44e-6 2138 0.38
//   leblanc         riemann2s-sum 0.0514 4.91e-4 0.380   1373 0.30 (leapfrog 3.86e-4)
//   strong-shock    riemann2s-sum 0.0441 1.06e-5 1.3e-16 2094 0.34
//   123             riemann-hf-sum  0.0295 1.16e-5 1.6e-16 104  0.02
//   123             riemann2-hf-sum 0.0207 4.73e-6 4.1e-17 104  0.03
//   blast-left      riemann-hf-sum  0.120  1.78e-7 1.15e-4 841  0.09
//   blast-left      riemann2-hf-sum 0.117  2.81e-7 1.15e-4 1174 0.18
//   blast-collision riemann-hf-sum  0.358  9.03e-6 6.44e-6 2000 0.26
//   blast-collision riemann2-hf-sum 0.286  8.01e-6 6.44e-6 2644 0.49
//   leblanc         riemann-hf-sum  0.0413 5.29e-4 0.382   1458 0.23 (leapfrog 2.15e-4)
//   leblanc         riemann2-hf-sum 0.0486 7.86e-4 0.379   1426 0.32 (leapfrog 5.55e-4)
//   strong-shock    riemann-hf-sum  0.0545 2.72e-6 0       1838 0.21
//   strong-shock    riemann2-hf-sum 0.0613 1.33e-5 2.2e-17 2660 0.43
// The L1 bounds are 1.25 × the worst of each case over the interactions that run through.
constexpr const char* collapse = "time step collapsed below min_dt_fraction";
const std::vector<Expectation> expectations{
    {"123", "standard", 0.106, nullptr},
    {"123", "riemann", 0.106, nullptr},
    {"123", "riemann-kc", 0.106, nullptr},
    {"123", "riemann2", 0.106, nullptr},
    {"123", "riemann2-kc", 0.106, nullptr},
    {"blast-left", "standard", 0.366, nullptr},
    {"blast-left", "riemann", 0.366, nullptr},
    {"blast-left", "riemann-kc", 0.366, nullptr},
    {"blast-left", "riemann2", 0.366, nullptr},
    // Documented failure: with the continuity of seed eq. (4) and the reconstructed contact,
    // particles between the contact and the shock close up (ρ = 115 against ρ*R = 6 at the
    // fault); the step falls below 1 % of the first (with the default min_dt_fraction 1e-6 it
    // runs on: 17000 steps at N = 100, 55000 steps and L1 = 0.75 at N = 200).
    {"blast-left", "riemann2-kc", 0.0, collapse},
    {"blast-collision", "standard", 6.33, nullptr},
    {"blast-collision", "riemann", 6.33, nullptr},
    {"blast-collision", "riemann-kc", 6.33, nullptr},
    {"blast-collision", "riemann2", 6.33, nullptr},
    {"blast-collision", "riemann2-kc", 6.33, nullptr},
    {"leblanc", "standard", 0.299, nullptr},
    {"leblanc", "riemann", 0.299, nullptr},
    {"leblanc", "riemann-kc", 0.299, nullptr},
    {"leblanc", "riemann2", 0.299, nullptr},
    {"leblanc", "riemann2-kc", 0.299, nullptr},
    {"strong-shock", "standard", 1.12, nullptr},
    {"strong-shock", "riemann", 1.12, nullptr},
    // Documented failures: with kinematic continuity the two particles at the collision point
    // approach each other without bound (ρ → 1e6 with the default min_dt_fraction, Noh's wall
    // problem without the wall heating that would stop them).
    {"strong-shock", "riemann-kc", 0.0, collapse},
    // Documented failure of the floor: the reconstructed contact cools the cold gas (e = 1.5e-6)
    // just ahead of the shocks below e = 0 (min -1.2e-6; IdealGas then gives p = 0, c = 0).
    {"strong-shock", "riemann2", 1.12, nullptr, true},
    {"strong-shock", "riemann2-kc", 0.0, collapse},
    // Issue 18's schemes (summation density, two-shock solver, compatible flux): every case
    // runs, e > 0 throughout, with both integrators (table above).
    // the compatible flux is energy-exact pair by pair; what is left is SSP-RK2's error, larger
    // for it than for the others at 123 and LeBlanc (table above)
    {"123", "riemann-sum", 0.106, nullptr, false, 1.45e-5},
    {"123", "riemann2-sum", 0.106, nullptr},
    {"blast-left", "riemann-sum", 0.366, nullptr},
    {"blast-left", "riemann2-sum", 0.366, nullptr},
    {"blast-collision", "riemann-sum", 6.33, nullptr},
    {"blast-collision", "riemann2-sum", 6.33, nullptr},
    {"leblanc", "riemann-sum", 0.299, nullptr, false, 4.94e-4},
    {"leblanc", "riemann2-sum", 0.299, nullptr, false, 7.53e-4},
    {"strong-shock", "riemann-sum", 1.12, nullptr},
    {"strong-shock", "riemann2-sum", 1.12, nullptr},
    // riemann-sum with HLLC and with the exact ideal-gas solver in place of the two-shock one
    // (table above); the ci workflow runs them, the sanitizer workflow leaves them out
    {"123", "riemann-hllc-sum", 0.106, nullptr},
    {"123", "riemann-exact-sum", 0.106, nullptr},
    {"blast-left", "riemann-hllc-sum", 0.366, nullptr},
    {"blast-left", "riemann-exact-sum", 0.366, nullptr},
    {"blast-collision", "riemann-hllc-sum", 6.33, nullptr},
    {"blast-collision", "riemann-exact-sum", 6.33, nullptr},
    {"leblanc", "riemann-hllc-sum", 0.299, nullptr, false, 2.97e-4},
    {"leblanc", "riemann-exact-sum", 0.299, nullptr, false, 2.34e-4},
    {"strong-shock", "riemann-hllc-sum", 1.12, nullptr},
    {"strong-shock", "riemann-exact-sum", 1.12, nullptr},
    // riemann2-sum with Inutsuka's switch (table above); the ci workflow runs it
    {"123", "riemann2s-sum", 0.106, nullptr},
    {"blast-left", "riemann2s-sum", 0.366, nullptr},
    {"blast-collision", "riemann2s-sum", 6.33, nullptr},
    {"leblanc", "riemann2s-sum", 0.299, nullptr, false, 6.14e-4},
    {"strong-shock", "riemann2s-sum", 1.12, nullptr},
    // riemann-sum and riemann2-sum with Price's heat flux (table above); the ci workflow runs them
    {"123", "riemann-hf-sum", 0.106, nullptr, false, 1.45e-5},
    {"123", "riemann2-hf-sum", 0.106, nullptr},
    {"blast-left", "riemann-hf-sum", 0.366, nullptr},
    {"blast-left", "riemann2-hf-sum", 0.366, nullptr},
    {"blast-collision", "riemann-hf-sum", 6.33, nullptr},
    {"blast-collision", "riemann2-hf-sum", 6.33, nullptr},
    {"leblanc", "riemann-hf-sum", 0.299, nullptr, false, 6.61e-4},
    {"leblanc", "riemann2-hf-sum", 0.299, nullptr, false, 9.82e-4},
    {"strong-shock", "riemann-hf-sum", 1.12, nullptr},
    {"strong-shock", "riemann2-hf-sum", 1.12, nullptr},
};

const CaseSettings& settings_of(const std::string& case_name) {
  for (const CaseSettings& c : case_settings) {
    if (case_name == c.name) return c;
  }
  throw std::invalid_argument("no settings for case " + case_name);
}

//! Whether the ci workflow (g++ Release, every run) alone runs (scheme, integrator): under the
//! sanitizers (HVSPH_STRESS_SSP_RK2_ONLY, the ci-asan test preset of CMakePresets.json) the
//! leapfrog half, riemann-sum's solver variants, riemann2s-sum and the -hf-sum schemes are left
//! out; test_pair tests the variants' pair mathematics under the sanitizers.
bool left_to_ci(const std::string& scheme, hvsph::Integrator integrator) {
  if (std::getenv("HVSPH_STRESS_SSP_RK2_ONLY") == nullptr) return false;
  return integrator == hvsph::Integrator::leapfrog || scheme == "riemann-hllc-sum" ||
         scheme == "riemann-exact-sum" || scheme == "riemann2s-sum" || scheme.ends_with("-hf-sum");
}

void check_case(const std::string& case_name,
                hvsph::Integrator integrator = hvsph::Integrator::ssp_rk2) {
#ifdef _OPENMP
  // At most 400 particles: on CI's two cores threads cost more than they gain (12.7 s against
  // 8.7 s for LeBlanc on 2 and 1 threads), and results do not depend on the thread count.
  omp_set_num_threads(1);
#endif
  ShockTube tube = hvsph::shock_tube_case(case_name).tube;
  const CaseSettings& settings = settings_of(case_name);
  tube.particles = settings.particles;
  for (const hvsph::ShockTubeScheme& scheme : hvsph::shock_tube_schemes()) {
    const std::string name = scheme.name;
    if (left_to_ci(name, integrator)) continue;
    CAPTURE(case_name);
    CAPTURE(name);
    const auto expected =
        std::find_if(expectations.begin(), expectations.end(), [&](const auto& e) {
          return case_name == e.case_name && std::string(e.scheme) == scheme.name;
        });
    REQUIRE_MESSAGE(expected != expectations.end(), "(case, interaction) without an expectation");
    const Outcome o = run_named(name, tube, integrator);
    if (o.faulted) {
      MESSAGE("| " << case_name << " | " << name << " | "
                   << std::string(hvsph::to_string(integrator)) << " | " << tube.particles
                   << " | FAILED | | | " << o.steps << " | " << o.wall_seconds << " | " << o.fault
                   << " |");
    } else {
      MESSAGE("| " << case_name << " | " << name << " | "
                   << std::string(hvsph::to_string(integrator)) << " | " << tube.particles << " | "
                   << o.l1_rho << " | " << o.energy_error << " | " << o.momentum_error << " | "
                   << o.steps << " | " << o.wall_seconds << " | min e " << o.min_e
                   << ", min dt/dt0 " << o.min_dt_ratio << ", |dE|/E " << o.energy_drift << ", "
                   << o.particles_total << " particles |");
    }
    if (expected->fault != nullptr) {
      // A documented failure: keep the case, assert that it still fails the same way.
      CHECK(o.faulted);
      CHECK_MESSAGE(contains(o.fault, expected->fault), o.fault);
      continue;
    }
    REQUIRE_MESSAGE(!o.faulted, o.fault);
    CHECK(o.all_finite);
    if (expected->negative_e) {
      CHECK(o.min_e < 0.0);  // documented failure (see `expectations`)
    } else {
      CHECK(o.min_e > 0.0);
      CHECK(o.min_c > 0.0);
    }
    CHECK(o.mass_change <= 1e-14);
    CHECK(o.momentum_error <= settings.momentum_bound);
    const bool own_bound =
        integrator == hvsph::Integrator::leapfrog && settings.leapfrog_energy_bound > 0.0;
    const double case_bound = own_bound ? settings.leapfrog_energy_bound : settings.energy_bound;
    CHECK(o.energy_error <= (expected->energy_bound > 0.0 ? expected->energy_bound : case_bound));
    CHECK(o.l1_rho <= expected->l1_rho);
  }
}

}  // namespace

TEST_CASE("stability 1D: every expectation names a known case and interaction") {
  for (const Expectation& e : expectations) {
    CAPTURE(e.case_name);
    CHECK_NOTHROW(hvsph::shock_tube_case(e.case_name));
    CHECK_NOTHROW(hvsph::shock_tube_scheme(e.scheme));
  }
  CHECK(expectations.size() == case_settings.size() * hvsph::shock_tube_schemes().size());
}

TEST_CASE("stability 1D: Toro 123, near vacuum") { check_case("123"); }
TEST_CASE("stability 1D: left blast, pressure ratio 1e5") { check_case("blast-left"); }
TEST_CASE("stability 1D: collision of two blast waves (Toro test 5)") {
  check_case("blast-collision");
}
TEST_CASE("stability 1D: LeBlanc") { check_case("leblanc"); }
TEST_CASE("stability 1D: colliding cold flows, Mach 1033") { check_case("strong-shock"); }

// The same cases and expectations with the leapfrog (Integrator::leapfrog, one evaluation a step).
TEST_CASE("stability 1D, leapfrog: Toro 123, near vacuum") {
  check_case("123", hvsph::Integrator::leapfrog);
}
TEST_CASE("stability 1D, leapfrog: left blast, pressure ratio 1e5") {
  check_case("blast-left", hvsph::Integrator::leapfrog);
}
TEST_CASE("stability 1D, leapfrog: collision of two blast waves (Toro test 5)") {
  check_case("blast-collision", hvsph::Integrator::leapfrog);
}
TEST_CASE("stability 1D, leapfrog: LeBlanc") { check_case("leblanc", hvsph::Integrator::leapfrog); }
TEST_CASE("stability 1D, leapfrog: colliding cold flows, Mach 1033") {
  check_case("strong-shock", hvsph::Integrator::leapfrog);
}

}  // namespace HVSPH_UNITY_ID

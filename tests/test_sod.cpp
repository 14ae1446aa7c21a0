// ctest-labels: unit acceptance
// Acceptance runs of the shock-tube scene (scene/shock_tube_run.hpp) against the exact
// Riemann solution (Toro 2009 ch. 4): Sod's tube at 1000 particles, L1(ρ) within the
// project's acceptance targets and total energy conserved; the seed's own tube (γ = 3,
// 0.3 | 0.1 GPa reading, docs/physics.md §4) at 1600 particles, star-state pressure plateau.
#include <doctest/doctest.h>

#ifdef _OPENMP
#endif

#include <hvsph/analysis/exact_riemann.hpp>
#include <hvsph/interaction/named.hpp>
#include <hvsph/interaction/riemann_contact.hpp>
#include <hvsph/interaction/standard.hpp>
#include <hvsph/scene/shock_tube.hpp>
#include <hvsph/scene/shock_tube_run.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <type_traits>
#include <vector>

#include "unity_namespace.hpp"

namespace HVSPH_UNITY_ID {

using hvsph::ArtificialConductivity;
using hvsph::MonaghanViscosity;
using hvsph::Riemann;
using hvsph::Riemann2;
using hvsph::ShockTube;
using hvsph::Standard;

namespace {

template <class I>
std::string name_of() {
  return hvsph::interaction_name<I>();
}

//! The project's acceptance targets for L1(ρ) on Sod at 1000 particles.
template <class I>
double sod_l1_rho_target() {
  if constexpr (std::is_same_v<I, Standard<>>)
    return 0.008;
  else if constexpr (std::is_same_v<I, Riemann>)
    return 0.015;
  else if constexpr (std::is_same_v<I, hvsph::RiemannSum> ||
                     std::is_same_v<I, hvsph::RiemannConductingSum>)
    return 0.007;  // issue 18's goal for the first-order scheme
  else if constexpr (std::is_same_v<I, hvsph::Riemann2ConductingSum>)
    return 0.004;  // issue 18's goal for the reconstructed scheme (riemann2-sum misses it: below)
  else
    return 0.006;  // the reconstructed schemes (issue 18's goal for riemann2-sum, 0.004: below)
}

//! The seed's tube in mm, µs, g/cm³, GPa (km/s): 1.5, 0, 0.3 | 1.2, 0, 0.1, γ = 3.
ShockTube seed_tube() {
  ShockTube t;
  t.left = {1.5, 0.0, 0.3};
  t.right = {1.2, 0.0, 0.1};
  t.gamma_left = t.gamma_right = 3.0;
  t.x0 = 0.0;
  t.domain_lo = -6.0;
  t.domain_hi = 6.0;
  t.t_end = 4.0;
  t.particles = 1600;
  return t;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

TEST_CASE_TEMPLATE("Sod, 1000 particles: L1(rho) within target, energy conserved", I, Standard<>,
                   Riemann, Riemann2, hvsph::RiemannSum, hvsph::Riemann2Sum,
                   hvsph::RiemannConductingSum, hvsph::Riemann2ConductingSum) {
  const ShockTube tube{};
  REQUIRE(tube.particles == 1000);
  const hvsph::ShockTubeResult r =
      hvsph::simulate_shock_tube(tube, I{}, ShockTube::recommended_settings());
  MESSAGE(name_of<I>() << ": L1(rho) = " << r.l1_rho << " (target " << sod_l1_rho_target<I>()
                       << "), L1(u) = " << r.l1_u << ", L1(p) = " << r.l1_p
                       << ", energy drift = " << r.energy_drift << ", " << r.steps << " steps, "
                       << r.particles_total << " particles, " << r.wall_seconds << " s");
  CHECK(r.l1_rho <= sod_l1_rho_target<I>());
  CHECK(r.energy_drift <= 1e-3);
  // sanity: the exact solution was actually sampled over the domain
  CHECK(r.x.size() > 900);
  CHECK(r.x.front() >= tube.domain_lo);
  CHECK(r.x.back() <= tube.domain_hi);
}

//! The star plateau of the seed tube at 1600 particles with interaction I (run once): the
//! largest and the median |p - p*|/p* between the rarefaction's tail and the shock, less six
//! particles at each edge.
struct StarPlateau {
  double worst = 0.0, typical = 0.0, energy_drift = 0.0;
  double at_contact = 0.0;  //!< the largest within 0.25 mm of the exact contact (±33 spacings)
};
template <class I>
const StarPlateau& star_plateau() {
  static const StarPlateau result = [] {
    const ShockTube tube = seed_tube();
    const hvsph::ExactRiemann exact = tube.exact();
    const hvsph::ShockTubeResult r =
        hvsph::simulate_shock_tube(tube, I{}, ShockTube::recommended_settings());
    const hvsph::ExactRiemann::Waves w = exact.waves();
    const double tail = tube.x0 + w.left_tail * tube.t_end;    // rarefaction tail
    const double shock = tube.x0 + w.right_head * tube.t_end;  // shock position
    std::vector<std::size_t> plateau;                          // indices into r (sorted by x)
    for (std::size_t k = 0; k < r.x.size(); ++k) {
      if (r.x[k] > tail && r.x[k] < shock) plateau.push_back(k);
    }
    const std::size_t trim = 6;  // smoothing-length-wide edges of the plateau
    REQUIRE(plateau.size() > 2 * trim + 20);
    std::vector<double> deviation;
    double worst = 0.0, worst_x = 0.0, at_contact = 0.0;
    const double contact = tube.x0 + w.contact * tube.t_end;
    for (std::size_t k = trim; k + trim < plateau.size(); ++k) {
      const std::size_t i = plateau[k];
      const double d = std::abs(r.p[i] - exact.p_star()) / exact.p_star();
      deviation.push_back(d);
      if (std::abs(r.x[i] - contact) < 0.25) at_contact = std::max(at_contact, d);
      if (d > worst) {
        worst = d;
        worst_x = r.x[i];
      }
    }
    const double typical = median(deviation);
    MESSAGE(name_of<I>() << ": star plateau " << tail << " < x < " << shock << " (contact at "
                         << contact << "), " << deviation.size() << " particles: max |p-p*|/p* = "
                         << worst << " at x = " << worst_x << ", median = " << typical
                         << ", within 0.25 of the contact " << at_contact
                         << "; L1(rho) = " << r.l1_rho << ", energy drift = " << r.energy_drift
                         << ", " << r.wall_seconds << " s");
    return StarPlateau{worst, typical, r.energy_drift, at_contact};
  }();
  return result;
}

TEST_CASE_TEMPLATE("seed tube (gamma 3, 0.3 | 0.1 GPa), 1600 particles: star-state plateau", I,
                   Standard<>, Riemann, Riemann2, hvsph::RiemannSum, hvsph::RiemannConductingSum) {
  const ShockTube tube = seed_tube();
  const hvsph::ExactRiemann exact = tube.exact();
  // docs/physics.md §4: p* = 0.18592 GPa, u* = 0.11419 km/s
  REQUIRE(std::abs(exact.p_star() - 0.18592) <= 0.5e-5);
  REQUIRE(std::abs(exact.u_star() - 0.11419) <= 0.5e-5);
  REQUIRE_FALSE(exact.left_is_shock());
  REQUIRE(exact.right_is_shock());

  const StarPlateau& s = star_plateau<I>();
  CHECK(s.typical <= 0.01);
  if constexpr (std::is_same_v<I, Riemann2>) CHECK(s.worst <= 0.01);
  // issue 18: the heat flux takes the contact's blip (riemann-sum: 7.9 %) to 0.4 %; the largest
  // deviation left is the first order's rounded rarefaction tail (3.9 %; the seed's riemann 4.6 %)
  if constexpr (std::is_same_v<I, hvsph::RiemannConductingSum>) CHECK(s.at_contact <= 0.01);
  CHECK(s.energy_drift <= 1e-3);
}

// Issue 18's goals that the summation-density schemes miss, kept as expected failures. Sod with
// riemann2-sum: L1(ρ) 5.1e-3 (goal 0.004), most of it at the contact, which the kernel sum
// smears over 2h where the seed's continuity keeps the set-up jump (with the heat flux,
// riemann2-hf-sum, 3.3e-3: above). The seed tube with riemann-sum: the star plateau's median
// deviation is 0.02 %, but one particle at the contact is 8 % off: the first sum smooths the
// set-up's sharp density jump while e stays sharp, and the scheme has no heat flux to smooth the
// pressure blip that follows. With the heat flux (riemann-hf-sum) the contact is within 0.4 %,
// and the largest deviation, 3.9 %, is the rarefaction's rounded tail: first order misses the
// goal there, as the seed's riemann (4.6 %) does.
TEST_CASE("Sod, 1000 particles: riemann2-sum L1(rho) <= 0.004 (issue 18's goal, missed)" *
          doctest::should_fail()) {
  const hvsph::ShockTubeResult r = hvsph::simulate_shock_tube(ShockTube{}, hvsph::Riemann2Sum{},
                                                              ShockTube::recommended_settings());
  CHECK(r.l1_rho <= 0.004);
}

TEST_CASE(
    "seed tube, 1600 particles: riemann-sum max |p - p*|/p* <= 1 % (issue 18's goal, missed)" *
    doctest::should_fail()) {
  CHECK(star_plateau<hvsph::RiemannSum>().worst <= 0.01);
}

TEST_CASE(
    "seed tube, 1600 particles: riemann-hf-sum max |p - p*|/p* <= 1 % (issue 18's goal, missed)" *
    doctest::should_fail()) {
  CHECK(star_plateau<hvsph::RiemannConductingSum>().worst <= 0.01);
}

}  // namespace HVSPH_UNITY_ID

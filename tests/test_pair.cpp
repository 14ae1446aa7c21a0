// Tests for the pair interactions (interaction/standard.hpp, interaction/riemann_contact.hpp):
// pairwise conservation of momentum and total energy for every scheme, both rates of a pair in
// one evaluation (rates_of_pair) against two calls of rate(), the acoustic contact
// solution (seed eqs. 7-8), van Leer's limiter, the Monaghan viscosity and the artificial
// conductivity.
#include <doctest/doctest.h>

#include <hvsph/dimension/cartesian.hpp>
#include <hvsph/interaction/pair.hpp>
#include <hvsph/interaction/riemann_contact.hpp>
#include <hvsph/interaction/standard.hpp>
#include <hvsph/kernel/cubic_bspline.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "bit_identity.hpp"
#include "unity_namespace.hpp"

namespace HVSPH_UNITY_ID {

using hvsph::ArtificialConductivity;
using hvsph::CubicBSpline;
using hvsph::Line;
using hvsph::MonaghanViscosity;
using hvsph::NoHeatFlux;
using hvsph::NoViscosity;
using hvsph::PairGeometry;
using hvsph::PairRate;
using hvsph::Riemann;
using hvsph::Riemann2;
using hvsph::Riemann2Sum;
using hvsph::RiemannHybridNoCohesion;
using hvsph::RiemannSum;
using hvsph::Standard;
using hvsph::StandardNoDissipation;
using hvsph::StandardNoHeatFlux;
using hvsph::StandardNoViscosity;

static_assert(hvsph::PairInteraction<Standard<>, Line>);
static_assert(hvsph::PairInteraction<StandardNoDissipation, Line>);
static_assert(hvsph::PairInteraction<StandardNoHeatFlux, Line>);
static_assert(hvsph::PairInteraction<Riemann, Line>);
static_assert(hvsph::PairInteraction<Riemann2, Line>);

namespace {

using V = Line::Vector;

//! The geometry the solver builds for (a, b): axis from a to b, symmetrised kernel slope.
PairGeometry<Line> geometry(const V& xa, double ha, const V& xb, double hb) {
  PairGeometry<Line> g;
  const V dx = xb - xa;
  g.r = dx.norm();
  g.e_ij = dx / g.r;
  g.h_ij = 0.5 * (ha + hb);
  g.dwdr_i = CubicBSpline::gradient<1>(g.r / ha, ha);
  g.dwdr_j = CubicBSpline::gradient<1>(g.r / hb, hb);
  g.dwdr = 0.5 * (g.dwdr_i + g.dwdr_j);
  return g;
}

template <class I>
using StateOf = typename I::template State<Line>;

struct Particle {
  double x, v, m, rho, e, p, c, h;
  double grad_p = 0.0, grad_v = 0.0;
};

template <class I>
StateOf<I> state_of(const Particle& q) {
  StateOf<I> s;
  s.x = V(q.x);
  s.v = V(q.v);
  s.mass = q.m;
  s.rho = q.rho;
  s.inverse_rho = 1.0 / q.rho;
  s.e = q.e;
  s.p = q.p;
  s.c = q.c;
  s.shock_slope = 4.0 / 3.0;  // (γ + 1)/2 of γ = 5/3 (read by the two-shock solver only)
  s.gamma = 5.0 / 3.0;        // read by the exact gas solver only
  if constexpr (I::needs_gradients) {
    s.grad_p = V(q.grad_p);
    s.strain_rate(0, 0) = q.grad_v;
  }
  return s;
}

//! Pairs with unequal everything; approaching and receding, either ordering on the line,
//! both inside 1 h and between 1 h and 2 h.
std::vector<std::pair<Particle, Particle>> sample_pairs() {
  //                 x     v     m     rho   e     p     c     h     ∇p     ∇v
  const Particle a{0.00, 0.40, 0.70, 1.30, 2.10, 1.90, 1.40, 0.11, -3.0, 2.5};
  const Particle b{0.08, -0.25, 0.35, 0.60, 0.90, 0.35, 0.95, 0.16, 1.7, -0.8};
  std::vector<std::pair<Particle, Particle>> pairs;
  pairs.push_back({a, b});  // approaching: U_a > U_b along a→b
  Particle b_receding = b;
  b_receding.v = 0.9;  // U_b > U_a: receding
  pairs.push_back({a, b_receding});
  Particle b_left = b;
  b_left.x = -0.19;              // b to the left of a, between 1 and 2 smoothing lengths
  pairs.push_back({a, b_left});  // a moves right, away from b: receding
  b_left.v = 1.1;                // b catches up with a: approaching
  pairs.push_back({a, b_left});
  Particle c = a;  // same pressure, different e (a contact discontinuity)
  c.x = 0.05;
  c.e = 0.4;
  c.rho = 3.0;
  c.v = -0.6;
  c.grad_p = 11.0;  // steep, of opposite sign to the centred difference
  pairs.push_back({a, c});
  return pairs;
}

template <class I>
struct PairRates {
  PairRate<Line> ij, ji;
};

template <class I>
PairRates<I> rates_of(const I& interaction, const Particle& a, const Particle& b) {
  const StateOf<I> sa = state_of<I>(a), sb = state_of<I>(b);
  const PairGeometry<Line> gab = geometry(sa.x, a.h, sb.x, b.h);
  const PairGeometry<Line> gba = geometry(sb.x, b.h, sa.x, a.h);
  return {interaction.rate(sa, sb, gab), interaction.rate(sb, sa, gba)};
}

}  // namespace

TEST_CASE_TEMPLATE("pair conserves momentum and total energy to round-off", I, Standard<>,
                   StandardNoDissipation, StandardNoHeatFlux, Riemann, Riemann2, RiemannSum,
                   Riemann2Sum, hvsph::Riemann2SwitchedSum, hvsph::RiemannConductingSum,
                   hvsph::Riemann2ConductingSum, RiemannHybridNoCohesion,
                   hvsph::RiemannHybridCompression) {
  const I interaction{};
  int k = 0;
  for (const auto& [a, b] : sample_pairs()) {
    CAPTURE(k++);
    const PairRates<I> r = rates_of(interaction, a, b);
    // geometry of (j, i) is that of (i, j) with the axis reversed
    const PairGeometry<Line> gab = geometry(V(a.x), a.h, V(b.x), b.h);
    const PairGeometry<Line> gba = geometry(V(b.x), b.h, V(a.x), a.h);
    CHECK(gba.e_ij[0] == -gab.e_ij[0]);
    CHECK(gba.r == gab.r);
    CHECK(gba.dwdr == gab.dwdr);
    CHECK(gba.h_ij == gab.h_ij);
    REQUIRE(gab.dwdr < 0.0);

    const double pa = a.m * r.ij.dv[0], pb = b.m * r.ji.dv[0];
    // each momentum term is a product of ~6 factors: round-off ≲ 1e-15 of it; 1e-13 bar
    CHECK(std::abs(pa + pb) <= 1e-13 * (std::abs(pa) + std::abs(pb)));
    CHECK(std::abs(pa) > 0.0);  // the test is not vacuous

    const double ka = a.m * a.v * r.ij.dv[0], kb = b.m * b.v * r.ji.dv[0];
    const double ia = a.m * r.ij.de, ib = b.m * r.ji.de;
    const double scale = std::abs(ka) + std::abs(kb) + std::abs(ia) + std::abs(ib);
    CHECK(scale > 0.0);
    CHECK(std::abs(ka + kb + ia + ib) <= 1e-13 * scale);
  }
}

//! An interaction with `rate` only: rates_of_pair falls back on two calls.
struct RateOnly {
  static constexpr bool needs_gradients = false;
  template <class D>
  using State = hvsph::PairState<D>;
  Standard<> inner{};
  template <class D>
  PairRate<D> rate(const State<D>& i, const State<D>& j, const PairGeometry<D>& g) const {
    return inner.rate(i, j, g);
  }
  template <class D>
  double signal_velocity(const State<D>& i, const State<D>& j, const PairGeometry<D>& g) const {
    return inner.signal_velocity(i, j, g);
  }
};
static_assert(hvsph::PairInteraction<RateOnly, Line>);

template <class I>
constexpr bool is_riemann = false;
template <class... Policies>
constexpr bool is_riemann<hvsph::RiemannContact<Policies...>> = true;

//! |a - b| within `relative` of the larger magnitude (or both zero).
bool close(double a, double b, double relative) {
  return std::abs(a - b) <= relative * std::max(std::abs(a), std::abs(b));
}

TEST_CASE_TEMPLATE("rates_of_pair: both rates of one evaluation are rate(i, j) and rate(j, i)", I,
                   Standard<>, StandardNoDissipation, StandardNoHeatFlux, StandardNoViscosity,
                   Riemann, Riemann2, hvsph::RiemannKinematic, hvsph::RiemannNoCohesion,
                   hvsph::Riemann2NoCohesion, RiemannSum, Riemann2Sum, RiemannHybridNoCohesion,
                   hvsph::RiemannHybridCompression, RateOnly) {
  const I interaction{};
  int k = 0;
  for (const auto& [a, b] : sample_pairs()) {
    CAPTURE(k++);
    const StateOf<I> sa = state_of<I>(a), sb = state_of<I>(b);
    const PairGeometry<Line> gab = geometry(sa.x, a.h, sb.x, b.h);
    const hvsph::PairRates<Line> both = hvsph::rates_of_pair(interaction, sa, sb, gab);
    const PairRates<I> apart = rates_of(interaction, a, b);
    // i's half is rate(i, j) bit for bit (the RZ gather uses it); so is j's half for the
    // schemes whose pair terms are symmetric expressions, and for the fallback (where the build
    // contracts FMAs, to round-off)
    const auto same = [](const PairRate<Line>& x, const PairRate<Line>& y) {
      return same_up_to_contraction(x.drho, y.drho) && same_up_to_contraction(x.dv[0], y.dv[0]) &&
             same_up_to_contraction(x.de, y.de);
    };
    CHECK(same(both.i, apart.ij));
    if constexpr (is_riemann<I>) {
      // j's contact solution is i's with the sides swapped: -U*, p* up to a few ulps
      CHECK(close(both.j.drho, apart.ji.drho, 1e-13));
      CHECK(close(both.j.dv[0], apart.ji.dv[0], 1e-13));
      CHECK(close(both.j.de, apart.ji.de, 1e-13));
    } else {
      CHECK(same(both.j, apart.ji));
    }
    CHECK(std::abs(both.j.dv[0]) > 0.0);  // not vacuous
  }
}

TEST_CASE_TEMPLATE("Standard density rate: sign of the closing speed, pair-symmetric (seed eq. 4)",
                   I, Standard<>, StandardNoDissipation, StandardNoHeatFlux) {
  // Compression raises ρ: for an approaching pair dρ/dt > 0 on both sides, receding < 0;
  // and ρ_j dρ_i / (ρ_i m_j) = ρ_i dρ_j / (ρ_j m_i) (both equal the pair's divergence term).
  const I interaction{};
  const auto pairs = sample_pairs();
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const auto& [a, b] = pairs[k];
    CAPTURE(k);
    const PairRates<I> r = rates_of(interaction, a, b);
    const double sign_axis = b.x > a.x ? 1.0 : -1.0;
    const bool approaching = (a.v - b.v) * sign_axis > 0.0;
    CHECK((approaching ? r.ij.drho > 0.0 : r.ij.drho < 0.0));
    CHECK((approaching ? r.ji.drho > 0.0 : r.ji.drho < 0.0));
    const double da = r.ij.drho * b.rho / (a.rho * b.m);
    const double db = r.ji.drho * a.rho / (b.rho * a.m);
    CHECK(std::abs(da - db) <= 1e-13 * std::abs(da));
  }
}

TEST_CASE_TEMPLATE("Riemann density rate reduces to seed eq. (4) for equal p and Z", I, Riemann,
                   Riemann2) {
  // With p_i = p_j and Z_i = Z_j, U_i - U* = (U_i - U_j)/2, so seed eq. (11),
  // -2 ρ_i (m_j/ρ_j)(U_i - U*) W', equals the standard continuity term of eq. (4).
  // (Riemann2 with zero gradients: no reconstruction.)
  for (auto [a, b] : sample_pairs()) {
    b.p = a.p;
    b.c = a.rho * a.c / b.rho;  // equal impedance
    a.grad_p = a.grad_v = b.grad_p = b.grad_v = 0.0;
    const PairRates<I> r = rates_of(I{}, a, b);
    const PairRates<StandardNoDissipation> standard = rates_of(StandardNoDissipation{}, a, b);
    CHECK(std::abs(r.ij.drho - standard.ij.drho) <= 1e-14 * std::abs(standard.ij.drho));
    CHECK(std::abs(r.ji.drho - standard.ji.drho) <= 1e-14 * std::abs(standard.ji.drho));
  }
}

// ---------------------------------------------------------------------------------------------
// Acoustic contact solution (seed eqs. 7-8)
// ---------------------------------------------------------------------------------------------

TEST_CASE("acoustic_contact: equal states give the state itself") {
  for (const double u : {-1.3, 0.0, 0.7}) {
    for (const double p : {0.0, 0.4, 250.0}) {
      for (const double z : {1e-3, 1.0, 1.4e4}) {
        const hvsph::ContactSolution s = hvsph::acoustic_contact(u, p, z, u, p, z);
        CHECK(std::abs(s.u_star - u) <= 1e-15 * (1.0 + std::abs(u)));
        CHECK(std::abs(s.p_star - p) <= 1e-15 * (1.0 + std::abs(p)));
      }
    }
  }
}

TEST_CASE("acoustic_contact: equal impedances give averages minus the jump terms") {
  const double z = 2.3;
  const double ul = 0.8, ur = -0.3, pl = 1.7, pr = 0.4;
  const hvsph::ContactSolution s = hvsph::acoustic_contact(ul, pl, z, ur, pr, z);
  // U* = ½(U_l + U_r) - (p_r - p_l)/(2Z), p* = ½(p_l + p_r) - Z (U_r - U_l)/2
  CHECK(std::abs(s.u_star - (0.5 * (ul + ur) - (pr - pl) / (2.0 * z))) <= 1e-15);
  CHECK(std::abs(s.p_star - (0.5 * (pl + pr) - 0.5 * z * (ur - ul))) <= 1e-15 * 4.0);
}

TEST_CASE("acoustic_contact: satisfies both acoustic jump relations") {
  // Across the left wave p* - p_l = -Z_l (U* - U_l), across the right p* - p_r = Z_r (U* - U_r).
  const double ul = 0.3, pl = 2.0, zl = 1.7, ur = -0.9, pr = 0.2, zr = 0.45;
  const hvsph::ContactSolution s = hvsph::acoustic_contact(ul, pl, zl, ur, pr, zr);
  CHECK(std::abs((s.p_star - pl) + zl * (s.u_star - ul)) <= 1e-14 * 4.0);
  CHECK(std::abs((s.p_star - pr) - zr * (s.u_star - ur)) <= 1e-14 * 4.0);
}

TEST_CASE("acoustic_contact: swapping the sides and reversing the axis gives (-U*, p*)") {
  const double ul = 0.3, pl = 2.0, zl = 1.7, ur = -0.9, pr = 0.2, zr = 0.45;
  const hvsph::ContactSolution s = hvsph::acoustic_contact(ul, pl, zl, ur, pr, zr);
  const hvsph::ContactSolution t = hvsph::acoustic_contact(-ur, pr, zr, -ul, pl, zl);
  CHECK(std::abs(t.u_star + s.u_star) <= 1e-15 * 4.0);
  CHECK(std::abs(t.p_star - s.p_star) <= 1e-15 * 4.0);
}

TEST_CASE_TEMPLATE("RiemannContact::contact is symmetric under i <-> j", I, Riemann, Riemann2) {
  const I interaction{};
  for (const auto& [a, b] : sample_pairs()) {
    const StateOf<I> sa = state_of<I>(a), sb = state_of<I>(b);
    const hvsph::ContactSolution s =
        interaction.template contact<Line>(sa, sb, geometry(sa.x, a.h, sb.x, b.h));
    const hvsph::ContactSolution t =
        interaction.template contact<Line>(sb, sa, geometry(sb.x, b.h, sa.x, a.h));
    CHECK(std::abs(t.u_star + s.u_star) <= 1e-14 * (std::abs(s.u_star) + 1.0));
    CHECK(std::abs(t.p_star - s.p_star) <= 1e-14 * std::abs(s.p_star));
  }
}

TEST_CASE("Riemann2 with zero gradients equals first-order Riemann") {
  for (const auto& [a0, b0] : sample_pairs()) {
    Particle a = a0, b = b0;
    a.grad_p = a.grad_v = b.grad_p = b.grad_v = 0.0;
    const PairRates<Riemann> r1 = rates_of(Riemann{}, a, b);
    const PairRates<Riemann2> r2 = rates_of(Riemann2{}, a, b);
    CHECK(same_up_to_contraction(r1.ij.dv[0], r2.ij.dv[0]));
    CHECK(same_up_to_contraction(r1.ij.de, r2.ij.de));
    CHECK(same_up_to_contraction(r1.ij.drho, r2.ij.drho));
  }
}

TEST_CASE("Riemann2: a linear field with exact gradients reconstructs one midpoint state") {
  // p and U linear along the axis with slope matching the pair difference: both sides
  // extrapolate to the same midpoint value, so with equal impedances the contact is exactly
  // that value (no dissipation), unlike first order.
  Particle a{0.0, 0.5, 1.0, 1.0, 1.0, 2.0, 1.0, 0.1};
  Particle b{0.08, 0.1, 1.0, 1.0, 1.0, 1.2, 1.0, 0.1};
  a.grad_p = b.grad_p = (b.p - a.p) / (b.x - a.x);
  a.grad_v = b.grad_v = (b.v - a.v) / (b.x - a.x);
  const Riemann2 second{};
  const StateOf<Riemann2> sa = state_of<Riemann2>(a), sb = state_of<Riemann2>(b);
  const hvsph::ContactSolution s = second.contact<Line>(sa, sb, geometry(sa.x, a.h, sb.x, b.h));
  CHECK(std::abs(s.p_star - 0.5 * (a.p + b.p)) <= 1e-14);
  CHECK(std::abs(s.u_star - 0.5 * (a.v + b.v)) <= 1e-14);
  // first order adds Z(U_l - U_r)/2 = 0.2 to p* for this approaching pair
  const Riemann first{};
  const StateOf<Riemann> fa = state_of<Riemann>(a), fb = state_of<Riemann>(b);
  const hvsph::ContactSolution f = first.contact<Line>(fa, fb, geometry(fa.x, a.h, fb.x, b.h));
  CHECK(std::abs(f.p_star - (0.5 * (a.p + b.p) + 0.5 * (a.v - b.v))) <= 1e-14);
}

TEST_CASE("Inutsuka's switch: first order where 3 (U_i - U_j) > min(c), reconstructed below") {
  // the linear field above: reconstruction removes the first-order dissipation exactly, so the
  // two contact pressures tell which order the switch chose
  Particle a{0.0, 0.5, 1.0, 1.0, 1.0, 2.0, 1.0, 0.1};
  Particle b{0.08, 0.1, 1.0, 1.0, 1.0, 1.2, 1.0, 0.1};
  a.grad_p = b.grad_p = (b.p - a.p) / (b.x - a.x);
  a.grad_v = b.grad_v = (b.v - a.v) / (b.x - a.x);
  const auto p_star = [&](const auto& interaction) {
    using I = std::remove_cvref_t<decltype(interaction)>;
    const StateOf<I> sa = state_of<I>(a), sb = state_of<I>(b);
    return interaction.template contact<Line>(sa, sb, geometry(sa.x, a.h, sb.x, b.h)).p_star;
  };
  // closing at 0.4: 3 × 0.4 = 1.2 > min(c) = 1, so first order
  CHECK(hvsph::strong_compression(a.v - b.v, a.c, b.c));
  CHECK(p_star(hvsph::Riemann2SwitchedSum{}) == p_star(hvsph::RiemannSum{}));
  CHECK(p_star(hvsph::Riemann2SwitchedSum{}) != p_star(hvsph::Riemann2Sum{}));
  // a hotter pair (c = 1.5 on the slower side): 1.2 < 1.5, so reconstructed
  a.c = b.c = 1.5;
  CHECK_FALSE(hvsph::strong_compression(a.v - b.v, a.c, b.c));
  CHECK(p_star(hvsph::Riemann2SwitchedSum{}) == p_star(hvsph::Riemann2Sum{}));
  // receding pairs are never switched, however fast
  CHECK_FALSE(hvsph::strong_compression(-10.0, 1.0, 1.0));
}

// ---------------------------------------------------------------------------------------------
// van Leer limiter
// ---------------------------------------------------------------------------------------------

TEST_CASE("van_leer_limit: zero at extrema, bounded by 2 min, symmetric, odd") {
  const std::vector<double> values{-7.0, -1.0, -0.3, -1e-9, 0.0, 1e-9, 0.25, 1.0, 3.0, 1e6};
  for (const double a : values) {
    for (const double b : values) {
      CAPTURE(a);
      CAPTURE(b);
      const double l = hvsph::van_leer_limit(a, b);
      if (a * b <= 0.0) {
        CHECK(l == 0.0);
        continue;
      }
      CHECK(l * a > 0.0);  // same sign as both
      CHECK(std::abs(l) <= 2.0 * std::min(std::abs(a), std::abs(b)) * (1.0 + 1e-15));
      CHECK(std::abs(l) <= std::max(std::abs(a), std::abs(b)) * (1.0 + 1e-15));
      CHECK(l == hvsph::van_leer_limit(b, a));
      CHECK(hvsph::van_leer_limit(-a, -b) == -l);
    }
    if (a != 0.0) CHECK(std::abs(hvsph::van_leer_limit(a, a) - a) <= 1e-15 * std::abs(a));
  }
}

// ---------------------------------------------------------------------------------------------
// Monaghan viscosity and artificial conductivity
// ---------------------------------------------------------------------------------------------

TEST_CASE("MonaghanViscosity: zero for receding pairs, positive for approaching, symmetric") {
  const MonaghanViscosity visc{};
  CHECK(visc.alpha == 1.0);
  CHECK(visc.beta == 2.0);
  const auto pairs = sample_pairs();
  int approaching_seen = 0, receding_seen = 0;
  for (const auto& [a, b] : pairs) {
    const auto sa = state_of<StandardNoHeatFlux>(a), sb = state_of<StandardNoHeatFlux>(b);
    const PairGeometry<Line> gab = geometry(sa.x, a.h, sb.x, b.h);
    const PairGeometry<Line> gba = geometry(sb.x, b.h, sa.x, a.h);
    const double closing = (sa.v - sb.v).dot(gab.e_ij);
    const double pi_ab = visc.pi<Line>(sa, sb, gab), pi_ba = visc.pi<Line>(sb, sa, gba);
    if (closing > 0.0) {
      CHECK(pi_ab > 0.0);
      ++approaching_seen;
    } else {
      CHECK(pi_ab == 0.0);
      ++receding_seen;
    }
    CHECK(std::abs(pi_ab - pi_ba) <= 1e-15 * std::abs(pi_ab));
  }
  CHECK(approaching_seen > 0);
  CHECK(receding_seen > 0);
  // equal velocities: no viscosity
  Particle a = pairs[0].first, b = pairs[0].second;
  b.v = a.v;
  CHECK(visc.pi<Line>(state_of<StandardNoHeatFlux>(a), state_of<StandardNoHeatFlux>(b),
                      geometry(V(a.x), a.h, V(b.x), b.h)) == 0.0);
  // grows with the approach speed
  b.v = a.v - 0.1;
  const double slow =
      visc.pi<Line>(state_of<StandardNoHeatFlux>(a), state_of<StandardNoHeatFlux>(b),
                    geometry(V(a.x), a.h, V(b.x), b.h));
  b.v = a.v - 1.0;
  const double fast =
      visc.pi<Line>(state_of<StandardNoHeatFlux>(a), state_of<StandardNoHeatFlux>(b),
                    geometry(V(a.x), a.h, V(b.x), b.h));
  CHECK(slow > 0.0);
  CHECK(fast > slow);
}

TEST_CASE("MonaghanViscosity: viscous pair heats (Σ m de > 0) while conserving energy") {
  // Standard with viscosity minus standard without: the extra internal energy on an
  // approaching pair is positive (dissipation), and is matched by lost kinetic energy.
  const auto pairs = sample_pairs();
  const auto& [a, b] = pairs[0];
  const PairRates<StandardNoHeatFlux> with = rates_of(StandardNoHeatFlux{}, a, b);
  const PairRates<StandardNoDissipation> without = rates_of(StandardNoDissipation{}, a, b);
  const double heat = a.m * (with.ij.de - without.ij.de) + b.m * (with.ji.de - without.ji.de);
  const double work = a.m * a.v * (with.ij.dv[0] - without.ij.dv[0]) +
                      b.m * b.v * (with.ji.dv[0] - without.ji.dv[0]);
  CHECK(heat > 0.0);
  CHECK(std::abs(heat + work) <= 1e-13 * heat);
}

TEST_CASE("ArtificialConductivity: antisymmetric energy exchange from hot to cold") {
  const ArtificialConductivity cond{};
  for (const auto& [a0, b0] : sample_pairs()) {
    Particle a = a0, b = b0;
    const auto sa = state_of<Standard<>>(a), sb = state_of<Standard<>>(b);
    const PairGeometry<Line> gab = geometry(sa.x, a.h, sb.x, b.h);
    const PairGeometry<Line> gba = geometry(sb.x, b.h, sa.x, a.h);
    const double qa = a.m * cond.energy_rate<Line>(sa, sb, gab);
    const double qb = b.m * cond.energy_rate<Line>(sb, sa, gba);
    CHECK(std::abs(qa + qb) <= 1e-15 * (std::abs(qa) + std::abs(qb)));
    if (a.p != b.p && a.e != b.e) {
      // heat leaves the particle with the larger e
      CHECK(((a.e > b.e) ? qa < 0.0 : qa > 0.0));
    } else {
      CHECK(qa == 0.0);  // v_sig^u = sqrt(|Δp|/ρ̄) = 0: a pressure-equilibrium contact stays put
    }
  }
  // equal e: nothing flows
  Particle a = sample_pairs()[0].first, b = sample_pairs()[0].second;
  b.e = a.e;
  CHECK(cond.energy_rate<Line>(state_of<Standard<>>(a), state_of<Standard<>>(b),
                               geometry(V(a.x), a.h, V(b.x), b.h)) == 0.0);
}

TEST_CASE("signal velocity: c_i + c_j, plus 3 × approach speed (Monaghan 1997)") {
  const auto pairs = sample_pairs();
  for (const auto& [a, b] : pairs) {
    const auto sa = state_of<Riemann>(a), sb = state_of<Riemann>(b);
    const PairGeometry<Line> gab = geometry(sa.x, a.h, sb.x, b.h);
    const PairGeometry<Line> gba = geometry(sb.x, b.h, sa.x, a.h);
    const double closing = (sa.v - sb.v).dot(gab.e_ij);
    const double expected = a.c + b.c + 3.0 * std::max(closing, 0.0);
    CHECK(std::abs(Riemann{}.signal_velocity<Line>(sa, sb, gab) - expected) <= 1e-15 * expected);
    CHECK(std::abs(Riemann{}.signal_velocity<Line>(sb, sa, gba) - expected) <= 1e-15 * expected);
  }
}

TEST_CASE("viscosity and conductivity constructors reject bad parameters") {
  const auto message = [](auto&& make) {
    try {
      make();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("<no exception>");
  };
  CHECK(message([] {
          MonaghanViscosity v(-1.0, 2.0);
          (void)v;
        }).find("alpha") != std::string::npos);
  CHECK(message([] {
          MonaghanViscosity v(1.0, -2.0);
          (void)v;
        }).find("beta") != std::string::npos);
  CHECK(message([] {
          MonaghanViscosity v(1.0, 2.0, 0.0);
          (void)v;
        }).find("epsilon") != std::string::npos);
  CHECK(message([] {
          ArtificialConductivity c(-0.1);
          (void)c;
        }).find("alpha_u") != std::string::npos);
}

TEST_CASE("PairState: a state whose 1/ρ was not set makes the rates NaN, not silently wrong") {
  hvsph::PairState<Line> a = state_of<Standard<>>({0.0, 0.4, 0.7, 1.3, 2.1, 1.9, 1.4, 0.11});
  const hvsph::PairState<Line> b =
      state_of<Standard<>>({0.08, -0.25, 0.35, 0.6, 0.9, 0.35, 0.95, 0.16});
  const PairGeometry<Line> g = geometry(a.x, 0.11, b.x, 0.16);
  CHECK(std::isfinite(Standard<>{}.rate(a, b, g).dv[0]));
  a.inverse_rho = hvsph::PairState<Line>{}.inverse_rho;  // as a state built by hand without it
  CHECK(std::isnan(a.inverse_rho));
  CHECK(std::isnan(Standard<>{}.rate(a, b, g).dv[0]));
  CHECK(std::isnan(hvsph::Riemann{}.rate(a, b, g).dv[0]));
}

// ---------------------------------------------------------------------------------------------
// Issue 18: the compatible energy flux, the two-shock contact solver, the density updates
// ---------------------------------------------------------------------------------------------

TEST_CASE_TEMPLATE("compatible flux: each particle's entropy production per pair is >= 0", I,
                   RiemannSum, Riemann2Sum, hvsph::Riemann2SwitchedSum, RiemannHybridNoCohesion,
                   hvsph::RiemannHybridCompression, hvsph::RiemannHllcSum, hvsph::RiemannExactSum) {
  // T ds_i/dt = de_i/dt - (p_i/ρ_i²) dρ_i/dt with the mass-weighted continuity of i's own kernel,
  // dρ_i/dt = -m_j W'(r, h_i)(U_i - U_j) (docs/physics.md §7): what the pair gives each side
  // beyond the reversible work is ½ m_j p_d (1/ρ_i² + 1/ρ_j²)(v_i - v_j)·∇W ≥ 0.
  const I interaction{};
  int k = 0, dissipating = 0;
  for (auto [a, b] : sample_pairs()) {
    CAPTURE(k++);
    for (const bool steep : {false, true}) {
      if (steep) {  // reconstructed jumps that turn the velocity difference round (the guard)
        a.grad_v = 40.0;
        b.grad_v = 40.0;
      }
      const StateOf<I> sa = state_of<I>(a), sb = state_of<I>(b);
      const PairGeometry<Line> g = geometry(sa.x, a.h, sb.x, b.h);
      const hvsph::PairRates<Line> r = hvsph::rates_of_pair(interaction, sa, sb, g);
      const double closing = (a.v - b.v) * g.e_ij[0];
      const double drho_a = -b.m * g.dwdr_i * closing, drho_b = -a.m * g.dwdr_j * closing;
      if constexpr (I::DensityUpdate::hybrid) {
        CHECK(r.i.drho == doctest::Approx(drho_a).epsilon(1e-14));  // the rate it integrates
        CHECK(r.j.drho == doctest::Approx(drho_b).epsilon(1e-14));
      }
      const double entropy_a = r.i.de - a.p / (a.rho * a.rho) * drho_a;
      const double entropy_b = r.j.de - b.p / (b.rho * b.rho) * drho_b;
      const double scale = std::abs(r.i.de) + std::abs(r.j.de);
      CHECK(entropy_a >= -1e-13 * scale);
      CHECK(entropy_b >= -1e-13 * scale);
      dissipating += entropy_a > 1e-6 * scale;
    }
  }
  CHECK(dissipating >= 3);  // not vacuous: the approaching pairs with a velocity jump dissipate
}

TEST_CASE("conducting flux: the heat flux of Price 2008 on top of riemann-sum's rates") {
  // the pair's rates less riemann-sum's are Price's eq. 28 exactly: heat from the hotter particle
  // to the colder, as m_i de_i + m_j de_j = 0, and nothing where the pressures are equal
  const hvsph::RiemannConductingSum conducting{};
  const hvsph::RiemannSum plain{};
  for (auto [a, b] : sample_pairs()) {
    const StateOf<hvsph::RiemannSum> sa = state_of<hvsph::RiemannSum>(a),
                                     sb = state_of<hvsph::RiemannSum>(b);
    const PairGeometry<Line> g = geometry(sa.x, a.h, sb.x, b.h);
    const hvsph::PairRates<Line> hot = conducting.pair_rates(sa, sb, g);
    const hvsph::PairRates<Line> cold = plain.pair_rates(sa, sb, g);
    CHECK(hot.i.dv[0] == cold.i.dv[0]);  // momentum untouched
    const double heat_i = a.m * (hot.i.de - cold.i.de), heat_j = b.m * (hot.j.de - cold.j.de);
    CHECK(std::abs(heat_i + heat_j) <= 1e-14 * std::abs(heat_i));
    const double v_sig = std::sqrt(std::abs(a.p - b.p) * 2.0 / (a.rho + b.rho));
    const double expected = b.m * v_sig * (a.e - b.e) * 2.0 / (a.rho + b.rho) * g.dwdr;
    CHECK(std::abs(hot.i.de - cold.i.de - expected) <= 1e-13 * std::abs(expected));
    if (a.p != b.p) {
      CHECK((heat_i < 0.0) == (a.e > b.e));  // the hotter one loses heat
    } else {
      CHECK(heat_i == 0.0);
    }
  }
}

TEST_CASE("TwoShockSolver: cold gas colliding at ±u gives the strong-shock state exactly") {
  // Planar Noh: ρ = 1, p = 0, c = 0, u = ±1, γ = 5/3: U* = 0 by symmetry, and the Hugoniot
  // impedance ρ(γ + 1)/2 |U* - u| gives p* = ρ (γ + 1)/2 u² = 4/3, the exact post-shock pressure
  // (docs/physics.md §4); the acoustic solver, with Z = ρc = 0, gives p* = 0.
  const double slope = 0.5 * (5.0 / 3.0 + 1.0);
  const hvsph::ContactSide left{1.0, 0.0, 1.0, 0.0, slope}, right{-1.0, 0.0, 1.0, 0.0, slope};
  const hvsph::ContactSolve s = hvsph::TwoShockSolver::solve(left, right);
  CHECK(s.solution.u_star == 0.0);
  CHECK(s.solution.p_star == doctest::Approx(4.0 / 3.0).epsilon(1e-14));
  CHECK(s.jump_pressure == doctest::Approx(4.0 / 3.0).epsilon(1e-14));
  // a weak pair: the two-shock impedances differ from ρc by A|U* - U| ≪ c
  const hvsph::ContactSide l{0.01, 1.0, 1.0, 1.2, slope}, r{-0.01, 1.0, 1.0, 1.2, slope};
  const hvsph::ContactSolve weak = hvsph::TwoShockSolver::solve(l, r);
  const hvsph::ContactSolve acoustic = hvsph::AcousticSolver::solve(l, r);
  CHECK(weak.solution.p_star == doctest::Approx(acoustic.solution.p_star).epsilon(1e-4));
  CHECK(weak.solution.p_star > acoustic.solution.p_star);  // stiffer than acoustic in compression
  // the acoustic solver is the seed's eqs. (7)-(8)
  const hvsph::ContactSolution seed = hvsph::acoustic_contact(0.3, 2.0, 1.5, -0.2, 1.0, 0.7);
  const hvsph::ContactSolve same =
      hvsph::AcousticSolver::solve({0.3, 2.0, 1.5, 1.0}, {-0.2, 1.0, 0.7, 1.0});
  CHECK(same.solution.u_star == seed.u_star);
  CHECK(same.solution.p_star == seed.p_star);
  CHECK(same.jump_pressure ==
        doctest::Approx(seed.p_star - (0.7 * 2.0 + 1.5 * 1.0) / 2.2).epsilon(1e-14));
}

TEST_CASE("HllcSolver: the acoustic solve with Davis's impedances; cold gas at ±u") {
  // Toro 2009 §10.4: p* = p_L + ρ_L (S_L - u_L)(S* - u_L) with S* of the same waves, which is
  // the acoustic solution for Z_L = ρ_L (u_L - S_L), Z_R = ρ_R (S_R - u_R)
  const hvsph::ContactSide l{0.3, 2.0, 1.5, 1.1}, r{-0.2, 1.0, 0.7, 0.9};
  const double s_l = std::min(0.3 - 1.1, -0.2 - 0.9), s_r = std::max(0.3 + 1.1, -0.2 + 0.9);
  const hvsph::ContactSolve s = hvsph::HllcSolver::solve(l, r);
  const double p_l = 2.0 + 1.5 * (s_l - 0.3) * (s.solution.u_star - 0.3);  // from the left
  const double p_r = 1.0 + 0.7 * (s_r + 0.2) * (s.solution.u_star + 0.2);  // from the right
  CHECK(s.solution.p_star == doctest::Approx(p_l).epsilon(1e-14));
  CHECK(s.solution.p_star == doctest::Approx(p_r).epsilon(1e-14));
  // Toro's S* (eq. of §10.4.2) for the same waves
  const double s_star = (1.0 - 2.0 + 1.5 * 0.3 * (s_l - 0.3) - 0.7 * -0.2 * (s_r + 0.2)) /
                        (1.5 * (s_l - 0.3) - 0.7 * (s_r + 0.2));
  CHECK(s.solution.u_star == doctest::Approx(s_star).epsilon(1e-14));
  // cold gas colliding at ±1: Z = ρ Δu = 2 each side, p* = 2 (the Hugoniot's 4/3 times 1.5)
  const hvsph::ContactSolve cold =
      hvsph::HllcSolver::solve({1.0, 0.0, 1.0, 0.0}, {-1.0, 0.0, 1.0, 0.0});
  CHECK(cold.solution.u_star == 0.0);
  CHECK(cold.solution.p_star == doctest::Approx(2.0).epsilon(1e-14));
  CHECK(cold.jump_pressure == doctest::Approx(2.0).epsilon(1e-14));
  // at rest and cold: no division by zero
  const hvsph::ContactSolve rest =
      hvsph::HllcSolver::solve({0.0, 0.0, 1.0, 0.0}, {0.0, 0.0, 1.0, 0.0});
  CHECK(rest.solution.p_star == 0.0);
}

TEST_CASE("ExactGasSolver: the exact star state of ExactRiemann, the jump pressure from rest") {
  // Sod's states (Toro 2009 test 1): p* = 0.30313, u* = 0.92745
  const double g = 1.4;
  const hvsph::ContactSide l{0.0, 1.0, 1.0, std::sqrt(1.4), 0.0, g};
  const hvsph::ContactSide r{0.0, 0.1, 0.125, std::sqrt(1.4 * 0.1 / 0.125), 0.0, g};
  const hvsph::ContactSolve s = hvsph::ExactGasSolver::solve(l, r);
  const hvsph::ExactRiemann exact({1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, g);
  CHECK(s.solution.p_star == exact.p_star());
  CHECK(s.solution.u_star == exact.u_star());
  CHECK(s.solution.p_star == doctest::Approx(0.30313).epsilon(1e-4));
  CHECK(s.jump_pressure == 0.0);  // no velocity jump
  // cold gas colliding at ±1 (p = 0 taken as the smallest normal double): the strong shock's
  // p* = ρ (γ + 1)/2 u² = 4/3 for γ = 5/3
  const hvsph::ContactSide cl{1.0, 0.0, 1.0, 0.0, 0.0, 5.0 / 3.0},
      cr{-1.0, 0.0, 1.0, 0.0, 0.0, 5.0 / 3.0};
  const hvsph::ContactSolve cold = hvsph::ExactGasSolver::solve(cl, cr);
  CHECK(cold.solution.p_star == doctest::Approx(4.0 / 3.0).epsilon(1e-12));
  CHECK(std::abs(cold.solution.u_star) <= 1e-12);
  CHECK(cold.jump_pressure == doctest::Approx(4.0 / 3.0).epsilon(1e-12));
  // separating fast enough for a vacuum: p* = 0, the jump pressure -p of the states at rest
  const hvsph::ContactSide vl{-5.0, 0.4, 1.0, std::sqrt(1.4 * 0.4), 0.0, g};
  const hvsph::ContactSide vr{5.0, 0.4, 1.0, std::sqrt(1.4 * 0.4), 0.0, g};
  const hvsph::ContactSolve vac = hvsph::ExactGasSolver::solve(vl, vr);
  CHECK(vac.solution.p_star == 0.0);
  CHECK(vac.solution.u_star == doctest::Approx(0.0).epsilon(1e-14));
  CHECK(vac.jump_pressure == doctest::Approx(-0.4).epsilon(1e-12));
}

}  // namespace HVSPH_UNITY_ID

// Tests for hvsph::ExactRiemann (Toro 2009, chapter 4, two-gamma generalisation).
#include <doctest/doctest.h>

#include <hvsph/analysis/exact_riemann.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "unity_namespace.hpp"

namespace HVSPH_UNITY_ID {

using hvsph::ExactRiemann;
using hvsph::GasState;

namespace {

//! |a - b| <= rel * |b|
bool rel_close(double a, double b, double rel) { return std::abs(a - b) <= rel * std::abs(b); }

//! |a - b| <= rel * scale
bool close_scaled(double a, double b, double rel, double scale) {
  return std::abs(a - b) <= rel * scale;
}

void check_star(const ExactRiemann& s, double p, double u, double rl, double rr, double rel) {
  CHECK_FALSE(s.vacuum());
  CHECK(rel_close(s.p_star(), p, rel));
  if (u == 0.0) {
    CHECK(std::abs(s.u_star()) <= 1e-12);
  } else {
    CHECK(rel_close(s.u_star(), u, rel));
  }
  CHECK(rel_close(s.rho_star_left(), rl, rel));
  CHECK(rel_close(s.rho_star_right(), rr, rel));
}

std::string what_of_throw(GasState l, GasState r, double gl, double gr) {
  try {
    ExactRiemann s(l, r, gl, gr);
    (void)s;
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "<no exception>";
}

//! Checks the jump conditions of the left wave: Rankine-Hugoniot for a shock
//! (mass and momentum flux in the shock frame), isentrope and Riemann
//! invariant for a rarefaction.
void check_left_wave(const ExactRiemann& s) {
  const GasState L = s.left_state();
  const double g = s.gamma_left();
  const double ps = s.p_star(), us = s.u_star(), rs = s.rho_star_left();
  if (s.left_is_shock()) {
    const ExactRiemann::Waves w = s.waves();
    CHECK(w.left_head == w.left_tail);
    const double S = w.left_head;
    const double m_pre = L.rho * (L.u - S), m_post = rs * (us - S);
    CHECK(rel_close(m_post, m_pre, 1e-10));
    const double mom_pre = L.rho * (L.u - S) * (L.u - S) + L.p;
    const double mom_post = rs * (us - S) * (us - S) + ps;
    CHECK(rel_close(mom_post, mom_pre, 1e-10));
    // energy flux, for completeness
    const double e_pre = (L.u - S) * (0.5 * L.rho * (L.u - S) * (L.u - S) + g / (g - 1) * L.p);
    const double e_post = (us - S) * (0.5 * rs * (us - S) * (us - S) + g / (g - 1) * ps);
    CHECK(rel_close(e_post, e_pre, 1e-10));
  } else {
    CHECK(rel_close(ps / std::pow(rs, g), L.p / std::pow(L.rho, g), 1e-10));
    const double a = std::sqrt(g * L.p / L.rho), as = std::sqrt(g * ps / rs);
    const double J = L.u + 2 * a / (g - 1);
    CHECK(close_scaled(us + 2 * as / (g - 1), J, 1e-10, std::abs(J) + a));
  }
}

void check_right_wave(const ExactRiemann& s) {
  const GasState R = s.right_state();
  const double g = s.gamma_right();
  const double ps = s.p_star(), us = s.u_star(), rs = s.rho_star_right();
  if (s.right_is_shock()) {
    const ExactRiemann::Waves w = s.waves();
    CHECK(w.right_head == w.right_tail);
    const double S = w.right_head;
    const double m_pre = R.rho * (R.u - S), m_post = rs * (us - S);
    CHECK(rel_close(m_post, m_pre, 1e-10));
    const double mom_pre = R.rho * (R.u - S) * (R.u - S) + R.p;
    const double mom_post = rs * (us - S) * (us - S) + ps;
    CHECK(rel_close(mom_post, mom_pre, 1e-10));
    const double e_pre = (R.u - S) * (0.5 * R.rho * (R.u - S) * (R.u - S) + g / (g - 1) * R.p);
    const double e_post = (us - S) * (0.5 * rs * (us - S) * (us - S) + g / (g - 1) * ps);
    CHECK(rel_close(e_post, e_pre, 1e-10));
  } else {
    CHECK(rel_close(ps / std::pow(rs, g), R.p / std::pow(R.rho, g), 1e-10));
    const double a = std::sqrt(g * R.p / R.rho), as = std::sqrt(g * ps / rs);
    const double J = R.u - 2 * a / (g - 1);
    CHECK(close_scaled(us - 2 * as / (g - 1), J, 1e-10, std::abs(J) + a));
  }
}

bool states_close(const GasState& a, const GasState& b, double rel, double uscale) {
  return rel_close(a.rho, b.rho, rel) && close_scaled(a.u, b.u, rel, uscale) &&
         rel_close(a.p, b.p, rel);
}

//! Sampling is continuous across rarefaction fans and reproduces the
//! initial states far outside.
void check_sampling(const ExactRiemann& s) {
  const GasState L = s.left_state(), R = s.right_state();
  const ExactRiemann::Waves w = s.waves();
  const double span = std::max(std::abs(w.left_head), std::abs(w.right_head)) + 1.0;
  const double uscale = std::abs(L.u) + std::abs(R.u) + w.right_head - w.left_head;
  const GasState far_l = s.sample(w.left_head - 10 * span);
  const GasState far_r = s.sample(w.right_head + 10 * span);
  CHECK(far_l.rho == L.rho);
  CHECK(far_l.u == L.u);
  CHECK(far_l.p == L.p);
  CHECK(far_r.rho == R.rho);
  CHECK(far_r.u == R.u);
  CHECK(far_r.p == R.p);

  const double eps = 1e-9 * span;
  const GasState star_l{s.rho_star_left(), s.u_star(), s.p_star()};
  const GasState star_r{s.rho_star_right(), s.u_star(), s.p_star()};
  if (!s.left_is_shock()) {
    CHECK(states_close(s.sample(w.left_head + eps), L, 1e-7, uscale));
    if (!s.vacuum()) CHECK(states_close(s.sample(w.left_tail - eps), star_l, 1e-7, uscale));
    // fan is monotone: density decreases, velocity increases through it
    GasState prev = s.sample(w.left_head);
    for (int i = 1; i <= 50; ++i) {
      const GasState cur = s.sample(w.left_head + (w.left_tail - w.left_head) * i / 50.0);
      CHECK(cur.rho <= prev.rho);
      CHECK(cur.u >= prev.u);
      prev = cur;
    }
  }
  if (!s.right_is_shock()) {
    CHECK(states_close(s.sample(w.right_head - eps), R, 1e-7, uscale));
    if (!s.vacuum()) CHECK(states_close(s.sample(w.right_tail + eps), star_r, 1e-7, uscale));
    GasState prev = s.sample(w.right_head);
    for (int i = 1; i <= 50; ++i) {
      const GasState cur = s.sample(w.right_head + (w.right_tail - w.right_head) * i / 50.0);
      CHECK(cur.rho <= prev.rho);
      CHECK(cur.u <= prev.u);
      prev = cur;
    }
  }
  if (!s.vacuum()) {
    const double dl = w.left_tail + 0.5 * (w.contact - w.left_tail);
    const double dr = w.contact + 0.5 * (w.right_tail - w.contact);
    CHECK(states_close(s.sample(dl), star_l, 1e-14, uscale));
    CHECK(states_close(s.sample(dr), star_r, 1e-14, uscale));
  }
  // wave ordering
  CHECK(w.left_head <= w.left_tail);
  CHECK(w.left_tail <= w.contact);
  CHECK(w.contact <= w.right_tail);
  CHECK(w.right_tail <= w.right_head);
}

}  // namespace

TEST_CASE("ExactRiemann: Toro (2009) Table 4.2/4.3 star states, gamma = 1.4") {
  SUBCASE("Test 1 (Sod)") {
    const ExactRiemann s({1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, 1.4);
    check_star(s, 0.30313, 0.92745, 0.42632, 0.26557, 5e-5);
    CHECK_FALSE(s.left_is_shock());
    CHECK(s.right_is_shock());
  }
  SUBCASE("Test 2 (123 problem)") {
    const ExactRiemann s({1.0, -2.0, 0.4}, {1.0, 2.0, 0.4}, 1.4);
    check_star(s, 0.00189, 0.0, 0.02185, 0.02185, 3e-3);  // p* printed to 3 digits
    CHECK(rel_close(s.rho_star_left(), 0.02185, 5e-4));
  }
  SUBCASE("Test 3") {
    const ExactRiemann s({1.0, 0.0, 1000.0}, {1.0, 0.0, 0.01}, 1.4);
    check_star(s, 460.894, 19.5975, 0.57506, 5.99924, 5e-5);
  }
  SUBCASE("Test 4") {
    const ExactRiemann s({1.0, 0.0, 0.01}, {1.0, 0.0, 100.0}, 1.4);
    check_star(s, 46.0950, -6.19633, 5.99242, 0.57511, 5e-5);
  }
  SUBCASE("Test 5") {
    const ExactRiemann s({5.99924, 19.5975, 460.894}, {5.99242, -6.19633, 46.0950}, 1.4);
    check_star(s, 1691.64, 8.68975, 14.2823, 31.0426, 5e-5);
    CHECK(s.left_is_shock());
    CHECK(s.right_is_shock());
  }
}

TEST_CASE("ExactRiemann: seed paper shock tube, gamma = 3 (mm-mg-us units)") {
  SUBCASE("3 | 1 GPa") {
    const ExactRiemann s({1.5, 0.0, 3.0}, {1.2, 0.0, 1.0}, 3.0);
    check_star(s, 1.8592, 0.3611, 1.27888, 1.46717, 5e-5);
    check_left_wave(s);
    check_right_wave(s);
    check_sampling(s);
  }
  SUBCASE("0.3 | 0.1 GPa") {
    const ExactRiemann s({1.5, 0.0, 0.3}, {1.2, 0.0, 0.1}, 3.0);
    check_star(s, 0.18592, 0.11419, 1.27888, 1.46717, 5e-5);
  }
  SUBCASE("internal energy uses p/((gamma-1) rho)") {
    const ExactRiemann s({1.5, 0.0, 3.0}, {1.2, 0.0, 1.0}, 3.0);
    CHECK(rel_close(s.internal_energy(-100.0), 3.0 / (2.0 * 1.5), 1e-15));
    CHECK(rel_close(s.internal_energy(100.0), 1.0 / (2.0 * 1.2), 1e-15));
  }
}

TEST_CASE("ExactRiemann: two gammas satisfy the jump conditions") {
  struct Case {
    const char* name;
    GasState l, r;
    double gl, gr;
  };
  const std::vector<Case> cases = {
      {"Sod 1.4 | 5/3 (rarefaction | shock)", {1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, 1.4, 5.0 / 3.0},
      {"reverse Sod 5/3 | 1.4 (shock | rarefaction)",
       {0.125, 0.0, 0.1},
       {1.0, 0.0, 1.0},
       5.0 / 3.0,
       1.4},
      {"strong 1.4 | 3 (rarefaction | shock)", {1.0, 0.0, 1000.0}, {1.0, 0.0, 0.01}, 1.4, 3.0},
      {"two shocks 1.4 | 5/3",
       {5.99924, 19.5975, 460.894},
       {5.99242, -6.19633, 46.0950},
       1.4,
       5.0 / 3.0},
      {"two rarefactions 1.4 | 5/3", {1.0, -2.0, 0.4}, {1.0, 2.0, 0.4}, 1.4, 5.0 / 3.0},
      {"moving contact 1.2 | 1.67", {1.0, 0.75, 1.0}, {0.125, 0.0, 0.1}, 1.2, 1.67},
  };
  for (const Case& c : cases) {
    CAPTURE(c.name);
    const ExactRiemann s(c.l, c.r, c.gl, c.gr);
    CHECK_FALSE(s.vacuum());
    CHECK(s.p_star() > 0.0);
    CHECK(s.iterations() > 0);
    check_left_wave(s);
    check_right_wave(s);
    check_sampling(s);
    // internal energy: gamma of the side of the contact the point lies on
    const ExactRiemann::Waves w = s.waves();
    const double xl = 0.5 * (w.left_tail + w.contact), xr = 0.5 * (w.contact + w.right_tail);
    CHECK(rel_close(s.internal_energy(xl), s.p_star() / ((c.gl - 1) * s.rho_star_left()), 1e-14));
    CHECK(rel_close(s.internal_energy(xr), s.p_star() / ((c.gr - 1) * s.rho_star_right()), 1e-14));
  }
  SUBCASE("the shock/rarefaction configuration is as labelled") {
    const ExactRiemann s({1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, 1.4, 5.0 / 3.0);
    CHECK_FALSE(s.left_is_shock());
    CHECK(s.right_is_shock());
  }
}

TEST_CASE("ExactRiemann: vacuum generation (Toro 2009 §4.6)") {
  const ExactRiemann s({1.0, -4.0, 0.4}, {1.0, 4.0, 0.4}, 1.4);
  CHECK(s.vacuum());
  CHECK(s.p_star() == 0.0);
  const GasState v = s.sample(0.0);
  CHECK(v.rho == 0.0);
  CHECK(v.p == 0.0);
  CHECK(s.internal_energy(0.0) == 0.0);
  const ExactRiemann::Waves w = s.waves();
  const double a = std::sqrt(1.4 * 0.4 / 1.0);
  CHECK(rel_close(w.left_tail, -4.0 + 2.0 * a / 0.4, 1e-14));
  CHECK(rel_close(w.right_tail, 4.0 - 2.0 * a / 0.4, 1e-14));
  CHECK(w.left_tail < 0.0);
  CHECK(w.right_tail > 0.0);
  // the fans decay to zero density at the vacuum fronts
  CHECK(s.sample(w.left_tail - 1e-12).rho < 1e-10);
  CHECK(s.sample(w.right_tail + 1e-12).rho < 1e-10);
  check_sampling(s);

  SUBCASE("two gammas") {
    const ExactRiemann s2({1.0, -4.0, 0.4}, {1.0, 4.0, 0.4}, 1.4, 5.0 / 3.0);
    CHECK(s2.vacuum());
    CHECK(s2.sample(s2.waves().contact).rho == 0.0);
    check_sampling(s2);
  }
  SUBCASE("just below the pressure positivity limit no vacuum forms") {
    const double du_crit = 2.0 * 2.0 * a / 0.4;
    const double u = 0.49 * du_crit;
    const ExactRiemann s3({1.0, -u, 0.4}, {1.0, u, 0.4}, 1.4);
    CHECK_FALSE(s3.vacuum());
    CHECK(s3.p_star() > 0.0);
    CHECK(s3.p_star() < 0.4);
  }
  SUBCASE("near-vacuum with two gammas converges to a tiny positive p_star") {
    const double b = std::sqrt(5.0 / 3.0 * 0.4);
    const double du_crit = 2.0 * a / 0.4 + 2.0 * b / (2.0 / 3.0);
    const double u = 0.5 * 0.999 * du_crit;
    const ExactRiemann s4({1.0, -u, 0.4}, {1.0, u, 0.4}, 1.4, 5.0 / 3.0);
    CHECK_FALSE(s4.vacuum());
    CHECK(s4.p_star() > 0.0);
    CHECK(s4.p_star() < 1e-15);
    check_left_wave(s4);
    check_right_wave(s4);
  }
}

TEST_CASE("ExactRiemann: mirror problem gives the mirrored solution") {
  const GasState l{1.0, 0.3, 1.0}, r{0.125, -0.2, 0.1};
  const double gl = 1.4, gr = 5.0 / 3.0;
  const ExactRiemann s(l, r, gl, gr);
  const ExactRiemann m({r.rho, -r.u, r.p}, {l.rho, -l.u, l.p}, gr, gl);
  CHECK(rel_close(m.p_star(), s.p_star(), 1e-12));
  CHECK(rel_close(m.u_star(), -s.u_star(), 1e-12));
  CHECK(rel_close(m.rho_star_left(), s.rho_star_right(), 1e-12));
  CHECK(rel_close(m.rho_star_right(), s.rho_star_left(), 1e-12));
  const ExactRiemann::Waves ws = s.waves(), wm = m.waves();
  CHECK(rel_close(wm.left_head, -ws.right_head, 1e-12));
  CHECK(rel_close(wm.left_tail, -ws.right_tail, 1e-12));
  CHECK(rel_close(wm.right_tail, -ws.left_tail, 1e-12));
  CHECK(rel_close(wm.right_head, -ws.left_head, 1e-12));
  for (int i = -40; i <= 40; ++i) {
    const double xi = 0.05 * i + 0.0123;  // avoid sampling exactly on a discontinuity
    const GasState a = s.sample(xi), b = m.sample(-xi);
    CAPTURE(xi);
    CHECK(rel_close(b.rho, a.rho, 1e-11));
    CHECK(std::abs(b.u + a.u) <= 1e-11 * (std::abs(a.u) + 1.0));
    CHECK(rel_close(b.p, a.p, 1e-11));
    CHECK(rel_close(m.internal_energy(-xi), s.internal_energy(xi), 1e-11));
  }
}

TEST_CASE("ExactRiemann: bad input throws with the parameter name") {
  const GasState ok{1.0, 0.0, 1.0};
  const double nan = std::nan("");
  const double inf = std::numeric_limits<double>::infinity();
  CHECK(what_of_throw({-1.0, 0.0, 1.0}, ok, 1.4, 1.4) ==
        "ExactRiemann: left.rho must be > 0, got -1");
  CHECK(what_of_throw(ok, {0.0, 0.0, 1.0}, 1.4, 1.4).find("right.rho") != std::string::npos);
  CHECK(what_of_throw({1.0, 0.0, -2.0}, ok, 1.4, 1.4).find("left.p") != std::string::npos);
  CHECK(what_of_throw(ok, {1.0, 0.0, 0.0}, 1.4, 1.4).find("right.p") != std::string::npos);
  CHECK(what_of_throw({1.0, nan, 1.0}, ok, 1.4, 1.4).find("left.u") != std::string::npos);
  CHECK(what_of_throw(ok, {1.0, inf, 1.0}, 1.4, 1.4).find("right.u") != std::string::npos);
  CHECK(what_of_throw(ok, {inf, 0.0, 1.0}, 1.4, 1.4).find("right.rho") != std::string::npos);
  CHECK(what_of_throw(ok, ok, 1.0, 1.4).find("gamma_left") != std::string::npos);
  CHECK(what_of_throw(ok, ok, 1.4, 0.5).find("gamma_right") != std::string::npos);
  CHECK(what_of_throw(ok, ok, 1.4, nan).find("gamma_right") != std::string::npos);
  CHECK(what_of_throw(ok, ok, 1.4, 0.5).find("0.5") != std::string::npos);
  CHECK_THROWS_AS(ExactRiemann(ok, ok, 1.0), std::invalid_argument);
  CHECK_NOTHROW(ExactRiemann(ok, ok, 1.4));
}

TEST_CASE("ExactRiemann: trivial and one-sided problems") {
  SUBCASE("uniform state") {
    const ExactRiemann s({1.0, 0.5, 1.0}, {1.0, 0.5, 1.0}, 1.4);
    CHECK(rel_close(s.p_star(), 1.0, 1e-12));
    CHECK(rel_close(s.u_star(), 0.5, 1e-12));
    CHECK(rel_close(s.rho_star_left(), 1.0, 1e-12));
  }
  SUBCASE("pure contact with two gammas") {
    const ExactRiemann s({1.0, 0.2, 1.0}, {0.1, 0.2, 1.0}, 1.4, 3.0);
    CHECK(rel_close(s.p_star(), 1.0, 1e-12));
    CHECK(rel_close(s.u_star(), 0.2, 1e-12));
    CHECK(rel_close(s.rho_star_left(), 1.0, 1e-12));
    CHECK(rel_close(s.rho_star_right(), 0.1, 1e-12));
    CHECK(rel_close(s.internal_energy(0.1), 1.0 / 0.4, 1e-12));
    CHECK(rel_close(s.internal_energy(0.3), 1.0 / (2.0 * 0.1), 1e-12));
  }
  SUBCASE("extreme pressure ratio converges") {
    const ExactRiemann s({1.0, 0.0, 1e6}, {1.0, 0.0, 1e-6}, 1.4, 5.0 / 3.0);
    CHECK(s.iterations() < ExactRiemann::max_iterations);
    check_left_wave(s);
    check_right_wave(s);
  }
}

}  // namespace HVSPH_UNITY_ID

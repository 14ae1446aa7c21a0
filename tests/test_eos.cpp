// Tests for the equations of state: hvsph::IdealGas (Toro 2009 eq. 1.9, 3.6) and
// hvsph::MieGruneisen (seed eq. 18 on the linear U_s = c0 + s u_p Hugoniot; docs/physics.md §1-2).
// Units of the Mie-Grüneisen cases: g/cm³, km/s, GPa, MJ/kg (a consistent set: ρ c² in GPa).
#include <doctest/doctest.h>

#include "support.hpp"

#include <hvsph/concepts.hpp>
#include <hvsph/eos/ideal_gas.hpp>
#include <hvsph/eos/mie_gruneisen.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "unity_namespace.hpp"

namespace HVSPH_UNITY_ID {

using hvsph::IdealGas;
using hvsph::MieGruneisen;

static_assert(hvsph::EquationOfState<IdealGas>);
static_assert(hvsph::EquationOfState<MieGruneisen>);

namespace {

// Al 6061-T6 (Steinberg 1996; docs/physics.md §2).
constexpr double rho0 = 2.703, c0 = 5.24, s_al = 1.40, gamma0 = 1.97;

MieGruneisen al6061(double p_min = -std::numeric_limits<double>::infinity()) {
  return MieGruneisen(rho0, c0, s_al, gamma0, p_min);
}

bool rel_close(double a, double b, double rel) { return std::abs(a - b) <= rel * std::abs(b); }

//! c² from central differences of p: (∂p/∂ρ)_e + p/ρ² (∂p/∂e)_ρ (docs/physics.md §1). Steps are
//! relative, δρ = 1e-5 ρ and δe = 1e-5 (|e| + e_scale); for a smooth p the truncation is
//! O(δ²) ≈ 1e-10 relative and the round-off ε·p/δ ≈ 1e-11 relative to ρ c².
template <class Eos>
double fd_sound_speed_squared(const Eos& eos, double rho, double e, double e_scale) {
  const double drho = 1e-5 * rho;
  const double de = 1e-5 * (std::abs(e) + e_scale);
  const double dp_drho =
      (eos.state(rho + drho, e).pressure - eos.state(rho - drho, e).pressure) / (2.0 * drho);
  const double dp_de =
      (eos.state(rho, e + de).pressure - eos.state(rho, e - de).pressure) / (2.0 * de);
  const double p = eos.state(rho, e).pressure;
  return dp_drho + p / (rho * rho) * dp_de;
}

//! (∂p/∂ρ)_e as the library sees it, recovered from its c²: c² - p Γ0 ρ0/ρ² (docs/physics.md §1).
double library_dp_drho(const MieGruneisen& eos, double rho, double e) {
  const hvsph::EosState st = eos.state(rho, e);
  return st.sound_speed * st.sound_speed - st.pressure * eos.gamma0 * eos.rho0 / (rho * rho);
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Ideal gas
// ---------------------------------------------------------------------------------------------

TEST_CASE("IdealGas: p = (gamma-1) rho e and c^2 = gamma p / rho") {
  for (const double gamma : {1.001, 1.4, 5.0 / 3.0, 3.0}) {
    const IdealGas gas(gamma);
    for (const double rho : {1e-3, 0.125, 1.0, 7.9}) {
      for (const double e : {1e-6, 0.25, 2.5, 1e4}) {
        CAPTURE(gamma);
        CAPTURE(rho);
        CAPTURE(e);
        const hvsph::EosState st = gas.state(rho, e);
        CHECK(rel_close(st.pressure, (gamma - 1.0) * rho * e, 1e-14));
        CHECK(rel_close(st.sound_speed * st.sound_speed, gamma * st.pressure / rho, 1e-13));
        CHECK(rel_close(gas.internal_energy(rho, st.pressure), e, 1e-14));
      }
    }
  }
}

TEST_CASE("IdealGas: c^2 agrees with finite differences of p(rho, e)") {
  for (const double gamma : {1.4, 5.0 / 3.0, 3.0}) {
    const IdealGas gas(gamma);
    for (const double rho : {0.125, 1.0, 4.0}) {
      for (const double e : {0.1, 2.5, 300.0}) {
        CAPTURE(gamma);
        CAPTURE(rho);
        CAPTURE(e);
        const double c = gas.state(rho, e).sound_speed;
        // p is bilinear in (ρ, e): central differences are exact up to round-off ~1e-11.
        CHECK(rel_close(fd_sound_speed_squared(gas, rho, e, 0.0), c * c, 1e-8));
      }
    }
  }
}

TEST_CASE("IdealGas: default is gamma 1.4; negative e is floored to p = 0, c = 0") {
  const IdealGas gas;
  CHECK(gas.gamma == 1.4);
  const hvsph::EosState st = gas.state(1.0, -0.5);
  CHECK(st.pressure == 0.0);
  CHECK(st.sound_speed == 0.0);
}

TEST_CASE("IdealGas: gamma <= 1 or not finite is rejected, naming gamma and the value") {
  const std::vector<std::pair<double, std::string>> bad{{1.0, "1"}, {0.5, "0.5"}, {-2.0, "-2"}};
  for (const auto& [bad_gamma, text] : bad) {
    const double gamma = bad_gamma;  // a copy: clang 14 cannot capture structured bindings
    const std::string what = what_of([&] {
      IdealGas g(gamma);
      (void)g;
    });
    CAPTURE(what);
    CHECK(contains(what, "IdealGas: gamma must"));
    CHECK(contains(what, "got " + text));
  }
  const std::string what_nan = what_of([] {
    IdealGas g(std::numeric_limits<double>::quiet_NaN());
    (void)g;
  });
  CHECK(contains(what_nan, "gamma"));
  CHECK(contains(what_nan, "nan"));
  const std::string what_inf = what_of([] {
    IdealGas g(std::numeric_limits<double>::infinity());
    (void)g;
  });
  CHECK(contains(what_inf, "gamma"));
  CHECK(contains(what_inf, "inf"));
  CHECK_NOTHROW(IdealGas(1.0000001));
}

// ---------------------------------------------------------------------------------------------
// Mie-Grüneisen
// ---------------------------------------------------------------------------------------------

TEST_CASE("MieGruneisen: on the Hugoniot p = rho0 U_s u_p (Rankine-Hugoniot states)") {
  const MieGruneisen eos = al6061();
  for (const double u_p : {0.5, 1.0, 3.0, 5.0}) {
    const double u_s = c0 + s_al * u_p;
    const double rho = rho0 * u_s / (u_s - u_p);  // mass jump
    const double e = 0.5 * u_p * u_p;             // energy jump from rest at e = 0
    CAPTURE(u_p);
    REQUIRE(1.0 - rho0 / rho < eos.eta_max());  // still on the true Hugoniot, not the tangent
    CHECK(rel_close(eos.state(rho, e).pressure, rho0 * u_s * u_p, 1e-10));
    CHECK(rel_close(eos.hugoniot_energy(rho), e, 1e-10));
  }
}

TEST_CASE("MieGruneisen: symmetric 6061-T6 impact at 1 km/s (docs/physics.md §2)") {
  const MieGruneisen eos = al6061();
  const double v_impact = 1.0;
  const double u_p = 0.5 * v_impact;
  const double u_s = c0 + s_al * u_p;
  const double rho = rho0 * u_s / (u_s - u_p);
  const double p = eos.state(rho, 0.5 * u_p * u_p).pressure;
  MESSAGE("6061-T6 at 1 km/s: p = " << p << " GPa, U_s = " << u_s << " km/s, rho = " << rho
                                    << " g/cm3");
  // to the printed digits: 8.03, 5.94, 2.951 (half a unit of the last digit)
  CHECK(std::abs(p - 8.03) <= 0.005);
  CHECK(std::abs(u_s - 5.94) <= 0.005);
  CHECK(std::abs(rho - 2.951) <= 0.0005);
}

TEST_CASE("MieGruneisen: sound speed agrees with finite differences of p, both branches") {
  const MieGruneisen eos = al6061();
  // compression (η up to 0.43, below η_max = 0.643), beyond η_max (tangent continuation,
  // ρ = 4 and 5 ρ0: η = 0.75, 0.8), and expansion (ρ < ρ0); none within δρ of a joint.
  const std::vector<double> ratios{0.8, 0.9, 0.95, 0.999, 1.001, 1.05, 1.3, 1.75, 4.0, 5.0};
  for (const double ratio : ratios) {
    for (const double e : {0.0, 0.3, 2.0, 12.5}) {
      const double rho = ratio * rho0;
      CAPTURE(ratio);
      CAPTURE(e);
      const double c = eos.state(rho, e).sound_speed;
      REQUIRE(c * c > 1e-4 * c0 * c0);  // not on the c² floor
      // FD error ≈ 1e-10 relative (see fd_sound_speed_squared); 1e-6 is a wide margin.
      CHECK(rel_close(fd_sound_speed_squared(eos, rho, e, 1.0), c * c, 1e-6));
    }
  }
}

TEST_CASE("MieGruneisen: c^2 is floored at (0.01 c0)^2 in deep tension") {
  // At ρ = 0.6 ρ0, e = 0: p = -0.4 ρ0 c0² and c² = c0² + p Γ0 ρ0/ρ² < 0 (documented floor).
  const MieGruneisen eos = al6061();
  const double rho = 0.6 * rho0;
  const double p = -0.4 * rho0 * c0 * c0;
  REQUIRE(c0 * c0 + p * gamma0 * rho0 / (rho * rho) < 0.0);
  const hvsph::EosState st = eos.state(rho, 0.0);
  CHECK(rel_close(st.sound_speed, 0.01 * c0, 1e-14));
  CHECK(rel_close(st.pressure, p, 1e-13));
}

TEST_CASE("MieGruneisen: p and dp/drho are continuous at rho = rho0") {
  const MieGruneisen eos = al6061();
  for (const double e : {0.0, 0.7, 5.0}) {
    CAPTURE(e);
    const double eps = 1e-10;
    const double below = rho0 * (1.0 - eps), above = rho0 * (1.0 + eps);
    const double p_below = eos.state(below, e).pressure, p_above = eos.state(above, e).pressure;
    // Δρ = 2ε ρ0 and dp/dρ ≈ c0² there, so |Δp| ≈ 2ε ρ0 c0²: a jump would exceed twice that.
    CHECK(std::abs(p_above - p_below) <= 4.0 * eps * rho0 * c0 * c0 + 1e-14);
    // p(ρ0, e) = Γ0 ρ0 e on both branches (η = μ = 0)
    CHECK(std::abs(eos.state(rho0, e).pressure - gamma0 * rho0 * e) <= 1e-13 * (1.0 + e));
    // slope: the library's (∂p/∂ρ)_e on each side tends to c0²; the jump across ρ0 must be
    // O(ε) (d²p/dρ² is bounded: ~8 s c0²/ρ0 here), so 1e-7 relative is loose.
    const double slope_below = library_dp_drho(eos, below, e);
    const double slope_above = library_dp_drho(eos, above, e);
    CHECK(rel_close(slope_below, c0 * c0, 1e-7));
    CHECK(rel_close(slope_above, c0 * c0, 1e-7));
    // one-sided differences from each side: first order, error ≈ ½ p'' δ ≈ 2e-5 relative for
    // δ = 1e-6 ρ0; check they agree to 1e-4.
    const double d = 1e-6 * rho0;
    const double fd_left = (eos.state(rho0, e).pressure - eos.state(rho0 - d, e).pressure) / d;
    const double fd_right = (eos.state(rho0 + d, e).pressure - eos.state(rho0, e).pressure) / d;
    CHECK(rel_close(fd_left, fd_right, 1e-4));
    CHECK(rel_close(fd_right, c0 * c0, 1e-4));
    // sound speed continuous too
    CHECK(rel_close(eos.state(below, e).sound_speed, eos.state(above, e).sound_speed, 1e-8));
  }
}

TEST_CASE("MieGruneisen: p(rho) finite and increasing up to and past 0.9/s (no pole)") {
  const MieGruneisen eos = al6061();
  const double rho_pole = rho0 / (1.0 - 1.0 / s_al);  // where the raw Hugoniot has its pole
  const double rho_eta_max = rho0 / (1.0 - eos.eta_max());
  CHECK(rho_pole < 5.0 * rho0);
  for (const double e : {0.0, 1.0, 20.0}) {
    double previous = -std::numeric_limits<double>::infinity();
    const int n = 5000;
    for (int k = 0; k <= n; ++k) {
      const double rho = rho0 * (0.5 + 4.5 * k / n);  // 0.5 ρ0 … 5 ρ0
      const hvsph::EosState st = eos.state(rho, e);
      CAPTURE(rho);
      CAPTURE(e);
      CHECK(std::isfinite(st.pressure));
      CHECK(std::isfinite(st.sound_speed));
      CHECK(st.sound_speed > 0.0);
      CHECK(st.pressure > previous);
      previous = st.pressure;
    }
    for (const double rho : {rho_eta_max, rho_pole, 10.0 * rho0, 100.0 * rho0}) {
      const hvsph::EosState st = eos.state(rho, e);
      CAPTURE(rho);
      CHECK(std::isfinite(st.pressure));
      CHECK(std::isfinite(st.sound_speed));
    }
  }
  // Past η_max the Hugoniot p_H(η) is continued along its tangent: slope continuous at the
  // joint (to O(1e-9) relative: dp_H/dη is smooth below it), constant and p_H linear beyond.
  const double em = eos.eta_max();
  const auto [p_at, slope_at] = eos.hugoniot(em);
  const double slope_below = eos.hugoniot(em * (1.0 - 1e-9)).second;
  const auto [p1, s1] = eos.hugoniot(em + 0.05);
  const double p2 = eos.hugoniot(em + 0.10).first;
  const auto [p3, s3] = eos.hugoniot(em + 0.15);
  CHECK(rel_close(slope_below, slope_at, 1e-7));
  CHECK(s1 == slope_at);
  CHECK(s3 == slope_at);
  CHECK(std::abs(p1 + p3 - 2.0 * p2) <= 1e-12 * p2);
  CHECK(rel_close(p2, p_at + 0.10 * slope_at, 1e-12));
  // and p_H itself is continuous at η_max
  CHECK(rel_close(eos.hugoniot(em * (1.0 - 1e-12)).first, p_at, 1e-9));
}

TEST_CASE("MieGruneisen: tensile cut-off p >= p_min; sound speed unaffected") {
  const double p_min = -1.2;  // GPa, typical hydrodynamic tensile limit (docs/physics.md §2)
  const MieGruneisen cut = al6061(p_min);
  const MieGruneisen raw = al6061();
  int clamped = 0;
  for (int k = 0; k <= 400; ++k) {
    const double rho = rho0 * (0.7 + 0.6 * k / 400.0);
    for (const double e : {0.0, 0.1, 1.0}) {
      const hvsph::EosState a = cut.state(rho, e), b = raw.state(rho, e);
      CAPTURE(rho);
      CAPTURE(e);
      CHECK(a.pressure >= p_min);
      if (b.pressure < p_min) {
        CHECK(a.pressure == p_min);
        ++clamped;
      } else {
        CHECK(a.pressure == b.pressure);
      }
      CHECK(a.sound_speed == b.sound_speed);
    }
  }
  CHECK(clamped > 0);  // the range did reach the cut-off
}

TEST_CASE("MieGruneisen: expansion branch p = rho0 c0^2 mu + Gamma0 rho0 e is linear") {
  const MieGruneisen eos = al6061();
  for (const double e : {0.0, 0.4, 3.0}) {
    CAPTURE(e);
    // zero second differences in ρ and in e (to round-off, relative to ρ0 c0² ≈ 74 GPa)
    const double scale = rho0 * c0 * c0;
    for (const double rho : {0.5 * rho0, 0.7 * rho0, 0.9 * rho0}) {
      const double d = 0.04 * rho0;
      const double second = eos.state(rho - d, e).pressure + eos.state(rho + d, e).pressure -
                            2.0 * eos.state(rho, e).pressure;
      CHECK(std::abs(second) <= 1e-13 * scale);
      const double de = 0.3;
      const double second_e = eos.state(rho, e - de).pressure + eos.state(rho, e + de).pressure -
                              2.0 * eos.state(rho, e).pressure;
      CHECK(std::abs(second_e) <= 1e-13 * scale);
      // slopes: (∂p/∂ρ)_e = c0², (∂p/∂e)_ρ = Γ0 ρ0
      const double slope =
          (eos.state(rho + d, e).pressure - eos.state(rho - d, e).pressure) / (2.0 * d);
      CHECK(rel_close(slope, c0 * c0, 1e-12));
      const double slope_e =
          (eos.state(rho, e + de).pressure - eos.state(rho, e - de).pressure) / (2.0 * de);
      CHECK(rel_close(slope_e, gamma0 * rho0, 1e-12));
      CHECK(std::abs(eos.state(rho, e).pressure -
                     (rho0 * c0 * c0 * (rho / rho0 - 1.0) + gamma0 * rho0 * e)) <= 1e-13 * scale);
    }
  }
}

TEST_CASE("MieGruneisen: compression branch is p_H + Gamma0 rho0 (e - e_H)") {
  const MieGruneisen eos = al6061();
  for (const double ratio : {1.01, 1.2, 1.6}) {
    const double rho = ratio * rho0;
    const double eta = 1.0 - rho0 / rho;
    const double p_h = rho0 * c0 * c0 * eta / ((1.0 - s_al * eta) * (1.0 - s_al * eta));
    const double e_h = 0.5 * p_h * eta / rho0;
    for (const double e : {0.0, e_h, 4.0}) {
      CAPTURE(ratio);
      CAPTURE(e);
      CHECK(rel_close(eos.state(rho, e).pressure, p_h + gamma0 * rho0 * (e - e_h), 1e-12));
    }
  }
}

TEST_CASE("MieGruneisen: constructor rejects bad parameters, naming each") {
  const auto make = [](double r0, double c, double s, double g, double pm) {
    return [=] {
      MieGruneisen eos(r0, c, s, g, pm);
      (void)eos;
    };
  };
  const double ninf = -std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Case {
    std::string what;
    std::string name;
    std::string value;
  };
  const std::vector<Case> cases{
      {what_of(make(0.0, c0, s_al, gamma0, ninf)), "rho0", "0"},
      {what_of(make(-2.5, c0, s_al, gamma0, ninf)), "rho0", "-2.5"},
      {what_of(make(nan, c0, s_al, gamma0, ninf)), "rho0", "nan"},
      {what_of(make(rho0, 0.0, s_al, gamma0, ninf)), "c0", "0"},
      {what_of(make(rho0, -5.0, s_al, gamma0, ninf)), "c0", "-5"},
      {what_of(make(rho0, c0, 0.0, gamma0, ninf)), "s", "0"},
      {what_of(make(rho0, c0, -1.5, gamma0, ninf)), "s", "-1.5"},
      {what_of(make(rho0, c0, s_al, -0.25, ninf)), "gamma0", "-0.25"},
      {what_of(make(rho0, c0, s_al, nan, ninf)), "gamma0", "nan"},
      {what_of(make(rho0, c0, s_al, gamma0, 0.5)), "p_min", "0.5"},
      {what_of(make(rho0, c0, s_al, gamma0, nan)), "p_min", "nan"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.what);
    // "MieGruneisen: <name> must be <rule>, got <value>": name as a whole word before " must"
    CHECK(contains(c.what, "MieGruneisen: " + c.name + " must"));
    CHECK(contains(c.what, "got " + c.value));
  }
  CHECK_NOTHROW(MieGruneisen(rho0, c0, s_al, 0.0, 0.0));
  CHECK_NOTHROW(MieGruneisen(rho0, c0, s_al, gamma0, -1.0));
}

}  // namespace HVSPH_UNITY_ID

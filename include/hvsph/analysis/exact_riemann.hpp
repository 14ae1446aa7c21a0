//! \file exact_riemann.hpp
//! Exact Riemann solver for the 1D Euler equations of ideal gases.
//!
//! Follows E. F. Toro, "Riemann Solvers and Numerical Methods for Fluid
//! Dynamics", 3rd ed., Springer (2009), chapter 4, generalised to a different
//! ratio of specific heats on each side of the initial discontinuity: each
//! pressure function f_K, wave speed and fan formula uses the gamma of its own
//! side K. Vacuum generation (Toro §4.6) is handled.
#pragma once

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>

namespace hvsph {

//! Primitive state of a 1D ideal gas.
struct GasState {
  double rho;  //!< mass density
  double u;    //!< velocity
  double p;    //!< pressure
};

//! Newton's stopping criterion for p*: the relative change of one iteration.
inline constexpr double exact_riemann_tolerance = 1e-12;

//! The star region of a Riemann problem of two ideal gases: p*, U*, whether a vacuum opens
//! (then p = 0 and u the midpoint of the vacuum), the Newton iterations taken and whether they
//! converged to exact_riemann_tolerance.
struct ExactStar {
  double p = 0.0;
  double u = 0.0;
  bool vacuum = false;
  int iterations = 0;
  bool converged = false;
};

namespace detail {

struct PressureFunctionValue {
  double f;
  double df;
};

//! Pressure function f_K(p) and its derivative for the gas state s.
inline PressureFunctionValue pressure_function(double p, const GasState& s, double g, double a) {
  if (p > s.p) {
    // Toro (2009) eq. (4.8): A_K = 2/((g+1) rho_K), B_K = (g-1)/(g+1) p_K
    const double A = 2.0 / ((g + 1.0) * s.rho);
    const double B = (g - 1.0) / (g + 1.0) * s.p;
    const double q = std::sqrt(A / (p + B));
    // Toro (2009) eqs. (4.6)/(4.7), shock branch: f_K = (p - p_K) sqrt(A_K/(p + B_K))
    const double f = (p - s.p) * q;
    // Toro (2009) eq. (4.37), shock branch: f'_K = sqrt(A_K/(B_K+p)) [1 - (p-p_K)/(2(B_K+p))]
    const double df = q * (1.0 - 0.5 * (p - s.p) / (B + p));
    return {f, df};
  }
  const double ratio = p / s.p;
  // Toro (2009) eqs. (4.6)/(4.7), rarefaction branch:
  // f_K = 2 a_K/(g-1) [(p/p_K)^((g-1)/(2g)) - 1]
  const double f = 2.0 * a / (g - 1.0) * (std::pow(ratio, (g - 1.0) / (2.0 * g)) - 1.0);
  // Toro (2009) eq. (4.37), rarefaction branch: f'_K = (p/p_K)^(-(g+1)/(2g)) / (rho_K a_K)
  const double df = std::pow(ratio, -(g + 1.0) / (2.0 * g)) / (s.rho * a);
  return {f, df};
}

//! Initial guess for p_star, Toro (2009) §4.3.2 (adaptive choice as in Toro's routine GUESSP,
//! also §9.5.1): PVRS when the pressure ratio is small and the PVRS value lies between the data,
//! two-rarefaction when it lies below, two-shock otherwise. With gamma_l != gamma_r the
//! two-rarefaction formula has no closed form; the mean gamma is used (it only seeds Newton's
//! method).
inline double initial_guess(const GasState& left, const GasState& right, double gamma_l,
                            double gamma_r, double a_l, double a_r) {
  const double du = right.u - left.u;
  const double p_min = std::min(left.p, right.p);
  const double p_max = std::max(left.p, right.p);
  // Toro (2009) eq. (4.47): p_PV = 1/2 (pL+pR) - 1/8 (uR-uL)(rhoL+rhoR)(aL+aR)
  const double p_pv = 0.5 * (left.p + right.p) - 0.125 * du * (left.rho + right.rho) * (a_l + a_r);
  const double tiny = std::numeric_limits<double>::min();
  if (p_max / p_min <= 2.0 && p_pv >= p_min && p_pv <= p_max) return p_pv;
  if (p_pv < p_min) {
    const double g = 0.5 * (gamma_l + gamma_r);
    const double z = (g - 1.0) / (2.0 * g);
    // Toro (2009) eq. (4.46): p_TR = [(aL + aR - (g-1)/2 (uR-uL)) /
    //                                 (aL/pL^z + aR/pR^z)]^(1/z), z = (g-1)/(2g)
    const double num = a_l + a_r - 0.5 * (g - 1.0) * du;
    const double den = a_l / std::pow(left.p, z) + a_r / std::pow(right.p, z);
    const double p_tr = std::pow(std::max(num, 0.0) / den, 1.0 / z);
    return std::max(p_tr, tiny);
  }
  // Toro (2009) eq. (4.48): two-shock guess
  // p_TS = (gL pL + gR pR - (uR-uL)) / (gL + gR), g_K = sqrt(A_K/(p0 + B_K)), p0 = max(0, p_PV)
  const double p0 = std::max(0.0, p_pv);
  const auto gk = [p0](const GasState& s, double g) {
    const double A = 2.0 / ((g + 1.0) * s.rho);
    const double B = (g - 1.0) / (g + 1.0) * s.p;
    return std::sqrt(A / (p0 + B));
  };
  const double gl = gk(left, gamma_l);
  const double gr = gk(right, gamma_r);
  const double p_ts = (gl * left.p + gr * right.p - du) / (gl + gr);
  return std::max(p_ts, tiny);
}

}  // namespace detail

//! p* and U* of two ideal gases (Toro 2009 §4.3), unchecked: ρ > 0, p > 0 and γ > 1 are the
//! caller's (ExactRiemann checks them; a pair's contact solver passes particle states).
inline ExactStar exact_star_state(const GasState& left, const GasState& right, double gamma_l,
                                  double gamma_r, int max_iterations = 200) {
  const double a_l = std::sqrt(gamma_l * left.p / left.rho);
  const double a_r = std::sqrt(gamma_r * right.p / right.rho);
  const double du = right.u - left.u;
  ExactStar star;
  // Toro (2009) eq. (4.40), pressure positivity condition, per-side gamma:
  // (du)_crit = 2 aL/(gL-1) + 2 aR/(gR-1) > uR - uL; otherwise a vacuum forms (§4.6)
  const double du_crit = 2.0 * a_l / (gamma_l - 1.0) + 2.0 * a_r / (gamma_r - 1.0);
  if (du_crit <= du) {
    star.vacuum = true;
    star.converged = true;
    // Toro (2009) §4.6.3: the vacuum lies between S*L = uL + 2 aL/(gL-1), S*R = uR - 2 aR/(gR-1)
    const double s_star_l = left.u + 2.0 * a_l / (gamma_l - 1.0);
    const double s_star_r = right.u - 2.0 * a_r / (gamma_r - 1.0);
    star.u = 0.5 * (s_star_l + s_star_r);
    return star;
  }
  // Toro (2009) §4.3.2: Newton-Raphson iteration on f(p) = fL + fR + du = 0, eq. (4.5)
  double p = detail::initial_guess(left, right, gamma_l, gamma_r, a_l, a_r);
  for (int k = 1; k <= max_iterations; ++k) {
    const auto fl = detail::pressure_function(p, left, gamma_l, a_l);
    const auto fr = detail::pressure_function(p, right, gamma_r, a_r);
    // Toro (2009) eq. (4.44): p_k = p_{k-1} - f(p_{k-1}) / f'(p_{k-1})
    double p_new = p - (fl.f + fr.f + du) / (fl.df + fr.df);
    if (!std::isfinite(p_new)) break;
    // f is increasing and concave, so an overshoot below zero means the root lies in (0, p):
    // restart from a much smaller pressure, from where Newton converges monotonically from
    // below (Toro clamps to a small TOL instead).
    if (p_new <= 0.0) p_new = 1e-2 * p;
    // Toro (2009) eq. (4.45): CHA = |p_k - p_{k-1}| / (1/2 (p_k + p_{k-1})) < TOL
    const double cha = std::abs(p_new - p) / (0.5 * (p_new + p));
    p = p_new;
    star.iterations = k;
    if (cha < exact_riemann_tolerance) {
      star.converged = true;
      break;
    }
  }
  star.p = p;
  const auto fl = detail::pressure_function(p, left, gamma_l, a_l);
  const auto fr = detail::pressure_function(p, right, gamma_r, a_r);
  // Toro (2009) eq. (4.9): u* = 1/2 (uL + uR) + 1/2 [fR(p*) - fL(p*)]
  star.u = 0.5 * (left.u + right.u) + 0.5 * (fr.f - fl.f);
  return star;
}

//! Exact solution of a Riemann problem of two ideal gases.
//!
//! The left gas (x < x0 at t = 0) has ratio of specific heats gamma_left,
//! the right gas gamma_right. The solution is self-similar in xi = (x-x0)/t.
class ExactRiemann {
 public:
  //! Wave speeds of the solution. For a shock, head == tail == shock speed;
  //! for a rarefaction, head is the outer (characteristic u-+c of the initial
  //! state) and tail the inner edge of the fan. With a vacuum the tails are
  //! the vacuum fronts and contact is the midpoint of the vacuum region.
  struct Waves {
    double left_head;
    double left_tail;
    double contact;
    double right_tail;
    double right_head;
  };

  //! Throws std::invalid_argument naming the parameter and its value when
  //! rho <= 0, p <= 0, gamma <= 1 or any input is not finite.
  //! Throws std::runtime_error if the Newton iteration does not converge.
  ExactRiemann(GasState left, GasState right, double gamma_left, double gamma_right)
      : left_(left), right_(right), gamma_l_(gamma_left), gamma_r_(gamma_right) {
    check_positive("left.rho", left.rho);
    check_finite("left.u", left.u);
    check_positive("left.p", left.p);
    check_positive("right.rho", right.rho);
    check_finite("right.u", right.u);
    check_positive("right.p", right.p);
    check_gamma("gamma_left", gamma_left);
    check_gamma("gamma_right", gamma_right);
    solve();
  }

  //! Same gas on both sides.
  ExactRiemann(GasState left, GasState right, double gamma)
      : ExactRiemann(left, right, gamma, gamma) {}

  //! Pressure in the star region (0 with a vacuum).
  double p_star() const { return p_star_; }
  //! Velocity of the contact (midpoint of the vacuum region with a vacuum).
  double u_star() const { return u_star_; }
  //! Density between the left wave and the contact (0 with a vacuum).
  double rho_star_left() const { return rho_star_l_; }
  //! Density between the contact and the right wave (0 with a vacuum).
  double rho_star_right() const { return rho_star_r_; }
  //! True when a vacuum forms between the waves (two rarefactions into vacuum).
  bool vacuum() const { return vacuum_; }
  //! True when the left (right) nonlinear wave is a shock.
  bool left_is_shock() const { return !vacuum_ && p_star_ > left_.p; }
  bool right_is_shock() const { return !vacuum_ && p_star_ > right_.p; }

  double gamma_left() const { return gamma_l_; }
  double gamma_right() const { return gamma_r_; }
  GasState left_state() const { return left_; }
  GasState right_state() const { return right_; }

  //! Wave speeds (head/tail of rarefactions, shock speeds, contact).
  Waves waves() const { return waves_; }

  //! State at similarity coordinate xi = (x - x0)/t (Toro §4.5, sampling).
  //! Inside a vacuum returns {rho = 0, u = 0, p = 0}.
  GasState sample(double xi) const {
    if (vacuum_) {
      if (xi <= waves_.left_tail) return sample_left_outer(xi);
      if (xi >= waves_.right_tail) return sample_right_outer(xi);
      return GasState{0.0, 0.0, 0.0};
    }
    // Toro (2009) §4.5: the contact separates the left and right samples.
    if (xi <= u_star_) {
      if (xi >= waves_.left_tail) return GasState{rho_star_l_, u_star_, p_star_};
      return sample_left_outer(xi);
    }
    if (xi <= waves_.right_tail) return GasState{rho_star_r_, u_star_, p_star_};
    return sample_right_outer(xi);
  }

  //! Specific internal energy p/((gamma-1) rho) of the sampled state, with the
  //! gamma of the side the point lies on (left of the contact -> gamma_left);
  //! 0 in vacuum.
  double internal_energy(double xi) const {
    const GasState s = sample(xi);
    if (!(s.rho > 0.0)) return 0.0;
    const double g = (xi <= waves_.contact) ? gamma_l_ : gamma_r_;
    return s.p / ((g - 1.0) * s.rho);
  }

  //! Number of Newton iterations used for p_star (0 with a vacuum).
  int iterations() const { return iterations_; }

  static constexpr double tolerance = exact_riemann_tolerance;
  static constexpr int max_iterations = 200;

 private:
  GasState left_, right_;
  double gamma_l_, gamma_r_;
  double a_l_ = 0.0, a_r_ = 0.0;  // sound speeds
  double p_star_ = 0.0, u_star_ = 0.0;
  double rho_star_l_ = 0.0, rho_star_r_ = 0.0;
  bool vacuum_ = false;
  int iterations_ = 0;
  Waves waves_{};

  // ---- input validation -------------------------------------------------
  static std::string format_double(double v) {
    std::array<char, 64> buf{};
    const auto res = std::to_chars(buf.data(), buf.data() + buf.size(), v);
    return std::string(buf.data(), res.ptr);
  }
  [[noreturn]] static void fail(std::string_view name, std::string_view what, double v) {
    throw std::invalid_argument("ExactRiemann: " + std::string(name) + " must be " +
                                std::string(what) + ", got " + format_double(v));
  }
  static void check_finite(std::string_view name, double v) {
    if (!std::isfinite(v)) fail(name, "finite", v);
  }
  static void check_positive(std::string_view name, double v) {
    if (!std::isfinite(v)) fail(name, "finite", v);
    if (!(v > 0.0)) fail(name, "> 0", v);
  }
  static void check_gamma(std::string_view name, double v) {
    if (!std::isfinite(v)) fail(name, "finite", v);
    if (!(v > 1.0)) fail(name, "> 1", v);
  }

  void solve() {
    a_l_ = std::sqrt(gamma_l_ * left_.p / left_.rho);
    a_r_ = std::sqrt(gamma_r_ * right_.p / right_.rho);
    const ExactStar star = exact_star_state(left_, right_, gamma_l_, gamma_r_, max_iterations);
    u_star_ = star.u;
    iterations_ = star.iterations;
    if (star.vacuum) {
      vacuum_ = true;
      // Toro (2009) §4.6.3: front speeds of the rarefactions into vacuum,
      // S*L = uL + 2 aL/(gL-1), S*R = uR - 2 aR/(gR-1); heads S_HL = uL - aL, S_HR = uR + aR
      const double s_star_l = left_.u + 2.0 * a_l_ / (gamma_l_ - 1.0);
      const double s_star_r = right_.u - 2.0 * a_r_ / (gamma_r_ - 1.0);
      waves_ = Waves{left_.u - a_l_, s_star_l, u_star_, s_star_r, right_.u + a_r_};
      return;
    }
    if (!star.converged) {
      throw std::runtime_error("ExactRiemann: Newton iteration for p_star did not converge in " +
                               std::to_string(max_iterations) + " iterations");
    }
    p_star_ = star.p;

    waves_.contact = u_star_;
    // ---- left wave ----
    {
      const double g = gamma_l_;
      const double r = p_star_ / left_.p;
      if (p_star_ > left_.p) {
        const double gm = (g - 1.0) / (g + 1.0);
        // Toro (2009) eq. (4.50): rho*L = rhoL [(p*/pL + (g-1)/(g+1)) / ((g-1)/(g+1) p*/pL + 1)]
        rho_star_l_ = left_.rho * (r + gm) / (gm * r + 1.0);
        // Toro (2009) eq. (4.52): SL = uL - aL sqrt((g+1)/(2g) p*/pL + (g-1)/(2g))
        const double s =
            left_.u - a_l_ * std::sqrt((g + 1.0) / (2.0 * g) * r + (g - 1.0) / (2.0 * g));
        waves_.left_head = s;
        waves_.left_tail = s;
      } else {
        // Toro (2009) eq. (4.53): rho*L = rhoL (p*/pL)^(1/g)
        rho_star_l_ = left_.rho * std::pow(r, 1.0 / g);
        // Toro (2009) eq. (4.54): a*L = aL (p*/pL)^((g-1)/(2g))
        const double a_star = a_l_ * std::pow(r, (g - 1.0) / (2.0 * g));
        // Toro (2009) eq. (4.55): S_HL = uL - aL, S_TL = u* - a*L
        waves_.left_head = left_.u - a_l_;
        waves_.left_tail = u_star_ - a_star;
      }
    }
    // ---- right wave ----
    {
      const double g = gamma_r_;
      const double r = p_star_ / right_.p;
      if (p_star_ > right_.p) {
        const double gm = (g - 1.0) / (g + 1.0);
        // Toro (2009) eq. (4.57): rho*R = rhoR [(p*/pR + (g-1)/(g+1)) / ((g-1)/(g+1) p*/pR + 1)]
        rho_star_r_ = right_.rho * (r + gm) / (gm * r + 1.0);
        // Toro (2009) eq. (4.59): SR = uR + aR sqrt((g+1)/(2g) p*/pR + (g-1)/(2g))
        const double s =
            right_.u + a_r_ * std::sqrt((g + 1.0) / (2.0 * g) * r + (g - 1.0) / (2.0 * g));
        waves_.right_head = s;
        waves_.right_tail = s;
      } else {
        // Toro (2009) eq. (4.60): rho*R = rhoR (p*/pR)^(1/g)
        rho_star_r_ = right_.rho * std::pow(r, 1.0 / g);
        // Toro (2009) eq. (4.61): a*R = aR (p*/pR)^((g-1)/(2g))
        const double a_star = a_r_ * std::pow(r, (g - 1.0) / (2.0 * g));
        // Toro (2009) eq. (4.62): S_HR = uR + aR, S_TR = u* + a*R
        waves_.right_head = right_.u + a_r_;
        waves_.right_tail = u_star_ + a_star;
      }
    }
  }

  //! State for xi left of the left wave's tail: initial left state or inside
  //! the left rarefaction fan (also used for the fan adjacent to a vacuum).
  GasState sample_left_outer(double xi) const {
    if (xi <= waves_.left_head) return left_;
    const double g = gamma_l_;
    // Toro (2009) eq. (4.56), state inside the left fan (§4.6.3 for the vacuum case):
    // c = 2/(g+1) + (g-1)/((g+1) aL) (uL - xi)
    // rho = rhoL c^(2/(g-1)), u = 2/(g+1) [aL + (g-1)/2 uL + xi], p = pL c^(2g/(g-1))
    const double c =
        std::max(0.0, 2.0 / (g + 1.0) + (g - 1.0) / ((g + 1.0) * a_l_) * (left_.u - xi));
    return GasState{left_.rho * std::pow(c, 2.0 / (g - 1.0)),
                    2.0 / (g + 1.0) * (a_l_ + 0.5 * (g - 1.0) * left_.u + xi),
                    left_.p * std::pow(c, 2.0 * g / (g - 1.0))};
  }

  //! State for xi right of the right wave's tail: initial right state or
  //! inside the right rarefaction fan.
  GasState sample_right_outer(double xi) const {
    if (xi >= waves_.right_head) return right_;
    const double g = gamma_r_;
    // Toro (2009) eq. (4.63), state inside the right fan (§4.6.3 for the vacuum case):
    // c = 2/(g+1) - (g-1)/((g+1) aR) (uR - xi)
    // rho = rhoR c^(2/(g-1)), u = 2/(g+1) [-aR + (g-1)/2 uR + xi], p = pR c^(2g/(g-1))
    const double c =
        std::max(0.0, 2.0 / (g + 1.0) - (g - 1.0) / ((g + 1.0) * a_r_) * (right_.u - xi));
    return GasState{right_.rho * std::pow(c, 2.0 / (g - 1.0)),
                    2.0 / (g + 1.0) * (-a_r_ + 0.5 * (g - 1.0) * right_.u + xi),
                    right_.p * std::pow(c, 2.0 * g / (g - 1.0))};
  }
};

}  // namespace hvsph

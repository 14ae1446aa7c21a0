#pragma once
#include <cmath>
#include <cstddef>
#include <limits>

#include "hvsph/evaluation/rates.hpp"
#include "hvsph/particles.hpp"
#include "hvsph/time_step.hpp"

namespace hvsph {

//! The solver's own votes on the time step, over the particles that advance (the boundaries'
//! `advances`): Courant, dt ≤ courant · h_i / v_sig,i (Monaghan 1997, J Comput Phys 136, eq.
//! 4.12), and acceleration, dt ≤ acceleration · sqrt(h_i / |a_i|) (Monaghan 1992, ARA&A 30, §10);
//! with the first particles whose EOS state, signal velocity or acceleration is not finite
//! (n where none is): a bad EOS state infects its neighbours' sums, so it is named before them.
struct HydroVotes {
  TimeStepVote courant, acceleration;
  std::size_t bad_eos, bad_signal, bad_acceleration;
};

template <class D, class Advances>
HydroVotes hydro_time_step_votes(const Particles<D>& p, const Rates<D>& rates,
                                 const std::vector<double>& signal,
                                 const std::vector<double>& pressure,
                                 const std::vector<double>& sound_speed, double courant,
                                 double acceleration, Advances&& advances) {
  const std::size_t n = p.size();
  HydroVotes votes{{}, {}, n, n, n};
  for (std::size_t i = 0; i < n; ++i) {
    if (!advances(i)) continue;
    const double h = p.h[i];
    if (!std::isfinite(pressure[i]) || !std::isfinite(sound_speed[i])) {
      votes.bad_eos = std::min(votes.bad_eos, i);
    }
    if (!(signal[i] >= 0.0) || !std::isfinite(signal[i]))
      votes.bad_signal = std::min(votes.bad_signal, i);
    const double dt_c = courant * h / signal[i];
    if (dt_c < votes.courant.dt) votes.courant = {dt_c, i};
    const double a = rates.dv[i].norm();
    if (!std::isfinite(a)) votes.bad_acceleration = std::min(votes.bad_acceleration, i);
    const double dt_a =
        a > 0.0 ? acceleration * std::sqrt(h / a) : std::numeric_limits<double>::infinity();
    if (dt_a < votes.acceleration.dt) votes.acceleration = {dt_a, i};
  }
  return votes;
}

}  // namespace hvsph

#pragma once
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "hvsph/analysis/conservation.hpp"
#include "hvsph/concepts.hpp"
#include "hvsph/detail/checks.hpp"
#include "hvsph/evaluation/rates.hpp"
#include "hvsph/integrator/integrator.hpp"
#include "hvsph/time_step.hpp"

namespace hvsph {

//! Numerical parameters of a run.
struct SolverSettings {
  double courant = 0.3;        //!< dt ≤ courant · h_i / v_sig,i (Monaghan 1997 eq. 4.12)
  double acceleration = 0.25;  //!< dt ≤ acceleration · sqrt(h_i/|a_i|) (Monaghan 1992 §10)
  double eta = 1.2;            //!< h = η (m/ρ)^(1/d), the smoothing rule (Price 2012 §2.4)
  int reorder_every = 16;      //!< steps between re-sorting particles into cell order
  //! A time step below min_dt_fraction × the first step's stable time step stops the run
  //! with a SimulationFault (a collapsing step means the run is going wrong, not slowly).
  double min_dt_fraction = 1e-6;
  //! Time integration by name (a solver given an integrator type of its own ignores it).
  Integrator integrator = Integrator::ssp_rk2;

  //! Throws naming the first bad value.
  void validate() const {
    detail::require_positive("SolverSettings", "courant", courant);
    detail::require_positive("SolverSettings", "acceleration", acceleration);
    detail::require_positive("SolverSettings", "eta", eta);
    detail::require(reorder_every >= 1, "SolverSettings", "reorder_every", ">= 1", reorder_every);
    detail::require(
        std::isfinite(min_dt_fraction) && min_dt_fraction > 0.0 && min_dt_fraction < 1.0,
        "SolverSettings", "min_dt_fraction", "> 0 and < 1", min_dt_fraction);
    detail::require(integrator == Integrator::ssp_rk2 || integrator == Integrator::leapfrog ||
                        integrator == Integrator::ssp_rk3,
                    "SolverSettings", "integrator", "ssp_rk2 (0), leapfrog (1) or ssp_rk3 (2)",
                    static_cast<int>(integrator));
  }
};

//! What a Solver's next step depends on besides its particles, materials, interaction and
//! settings: the state a checkpoint stores (io/checkpoint.hpp) to continue a run bit for bit.
template <Dimension D>
struct SolverState {
  double time = 0.0;
  std::size_t steps = 0;
  TimeStepInfo last_step{};
  double first_dt = 0.0;  //!< stable time step of the first step (0: none taken yet)
  Budget<D> initial_budget{};
  //! The permutation the next re-sorting applies (the cell order of the last neighbour build).
  std::vector<std::uint32_t> next_order;
  //! An integrator that starts its next step from the last evaluation (Leapfrog): that
  //! evaluation (empty arrays when there is none): rates, signal velocity, pressure and sound
  //! speed of every particle, in memory order.
  Rates<D> rates;
  std::vector<double> signal, pressure, sound_speed;

  //! Whether the state carries such an evaluation.
  bool has_rates() const { return !rates.drho.empty(); }
};

}  // namespace hvsph

#pragma once
#include <Eigen/Core>
#include <Eigen/LU>
#include <algorithm>
#include <any>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "hvsph/analysis/conservation.hpp"
#include "hvsph/concepts.hpp"
#include "hvsph/detail/capacity.hpp"
#include "hvsph/detail/checks.hpp"
#include "hvsph/detail/openmp.hpp"
#include "hvsph/detail/symmetric_matrix.hpp"
#include "hvsph/fault.hpp"
#include "hvsph/interaction/pair.hpp"
#include "hvsph/neighbour/cell_list.hpp"
#include "hvsph/particles.hpp"

namespace hvsph {

//! How Solver::step advances the state y = (x, v, ρ, e) by dt; both are second order.
enum class Integrator {
  //! Strong-stability-preserving Runge-Kutta (Shu & Osher 1988, J Comput Phys 77, eq. 2.15):
  //! y1 = y^n + dt f(y^n), y^{n+1} = ½ y^n + ½ (y1 + dt f(y1)). Two evaluations a step.
  ssp_rk2,
  //! Kick-drift-kick leapfrog (velocity Verlet: Swope et al. 1982, J Chem Phys 76, 637) with
  //! the predicted state of SPH codes whose forces depend on v (Price et al. 2018, PASA 35,
  //! e031, Phantom, §2.3): x^{n+1} = x^n + dt v^n + ½ dt² a^n; ρ, e and v predicted by
  //! y* = y^n + dt f^n; f* = f(x^{n+1}, v*, ρ*, e*); v, ρ, e^{n+1} = ½ (y^n + y* + dt f*)
  //! (SSP-RK2's second stage, evaluated at the final positions); f* is the next step's f^n.
  //! One evaluation a step (two for a step after construction, restore without saved rates,
  //! or a change through the mutable particles()).
  leapfrog,
};

//! Name of an Integrator ("ssp_rk2", "leapfrog"), as command lines and scene files spell it.
inline const char* to_string(Integrator integrator) {
  switch (integrator) {
    case Integrator::ssp_rk2: return "ssp_rk2";
    case Integrator::leapfrog: return "leapfrog";
  }
  return "?";
}

//! The Integrator named `name`; throws std::invalid_argument naming `parameter` and the value.
inline Integrator integrator_named(const std::string& name, const std::string& parameter = "integrator") {
  for (const Integrator i : {Integrator::ssp_rk2, Integrator::leapfrog}) {
    if (name == to_string(i)) return i;
  }
  throw std::invalid_argument(parameter + " must be ssp_rk2 or leapfrog, got '" + name + "'");
}

//! Numerical parameters of a run.
struct SolverSettings {
  double courant = 0.3;        //!< dt ≤ courant · h_i / v_sig,i (Monaghan 1997 eq. 4.12)
  double acceleration = 0.25;  //!< dt ≤ acceleration · sqrt(h_i/|a_i|) (Monaghan 1992 §10)
  double eta = 1.2;            //!< h = η (m/ρ)^(1/d), the smoothing rule (Price 2012 §2.4)
  int reorder_every = 16;      //!< steps between re-sorting particles into cell order
  //! A time step below min_dt_fraction × the first step's stable time step stops the run
  //! with a SimulationFault (a collapsing step means the run is going wrong, not slowly).
  double min_dt_fraction = 1e-6;
  Integrator integrator = Integrator::ssp_rk2;  //!< time integration (Integrator)

  //! Throws naming the first bad value.
  void validate() const {
    detail::require_positive("SolverSettings", "courant", courant);
    detail::require_positive("SolverSettings", "acceleration", acceleration);
    detail::require_positive("SolverSettings", "eta", eta);
    detail::require(reorder_every >= 1, "SolverSettings", "reorder_every", ">= 1", reorder_every);
    detail::require(std::isfinite(min_dt_fraction) && min_dt_fraction > 0.0 &&
                        min_dt_fraction < 1.0,
                    "SolverSettings", "min_dt_fraction", "> 0 and < 1", min_dt_fraction);
    detail::require(integrator == Integrator::ssp_rk2 || integrator == Integrator::leapfrog,
                    "SolverSettings", "integrator", "ssp_rk2 (0) or leapfrog (1)",
                    static_cast<int>(integrator));
  }
};

//! What limited a time step.
enum class TimeStepLimit { courant, acceleration, end_time };

//! Name of a TimeStepLimit for diagnostics.
inline const char* to_string(TimeStepLimit limit) {
  switch (limit) {
    case TimeStepLimit::courant: return "courant";
    case TimeStepLimit::acceleration: return "acceleration";
    case TimeStepLimit::end_time: return "end_time";
  }
  return "?";
}

//! The time step taken and what bounded it.
struct TimeStepInfo {
  double dt = 0.0;
  TimeStepLimit limit = TimeStepLimit::courant;
  std::uint32_t particle = 0;  //!< creation id of the particle that set the Courant/acceleration limit
  double courant_dt = 0.0;
  double acceleration_dt = 0.0;
};

//! Semi-discrete rates of every particle: dρ/dt, dv/dt, de/dt.
template <Dimension D>
struct Rates {
  std::vector<double> drho;
  std::vector<typename D::Vector> dv;
  std::vector<double> de;
  void resize(std::size_t n) {
    drho.assign(n, 0.0);
    dv.assign(n, D::Vector::Zero());
    de.assign(n, 0.0);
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
  //! Integrator::leapfrog: the last evaluation, which the next step starts from (empty arrays
  //! when there is none, and always with ssp_rk2): rates, signal velocity, pressure and sound
  //! speed of every particle, in memory order.
  Rates<D> rates;
  std::vector<double> signal, pressure, sound_speed;

  //! Whether the state carries such an evaluation.
  bool has_rates() const { return !rates.drho.empty(); }
};

namespace detail {
template <class D>
struct NoGeometricSum {};
template <class D>
struct GeometricSumOf {
  using type = NoGeometricSum<D>;
};
template <class D>
  requires D::has_geometric_sources
struct GeometricSumOf<D> {
  using type = typename D::HoopSum;
};
}  // namespace detail

//! What a geometry with source terms accumulates over a particle's pairs (nothing otherwise).
template <class D>
using GeometricSum = typename detail::GeometricSumOf<D>::type;

//! SPH solver combining a Dimension, a Kernel, a PairInteraction and an EquationOfState at
//! compile time (one EOS type, one parameter set per material). Time integration is
//! SolverSettings::integrator: the two-stage strong-stability-preserving Runge-Kutta scheme of
//! Shu & Osher (1988, J Comput Phys 77, eq. 2.15) by default, or a leapfrog of one evaluation a
//! step (Integrator); density by the continuity equation (seed eq. 4 / 11).
template <Dimension D, Kernel<D> K, class I, EquationOfState E, NeighbourSearch<D> S = CellList<D>>
  requires PairInteraction<I, D>
class Solver {
 public:
  using Vector = typename D::Vector;
  using Matrix = Eigen::Matrix<double, D::dims, D::dims>;
  using SymmetricMatrix = detail::PackedSymmetric<D::dims>;
  using State = typename I::template State<D>;
  using Dim = D;           //!< the policies, for code that restores a solver (io/checkpoint.hpp)
  using Eos = E;
  using Interaction = I;

  Solver(Particles<D> particles, std::vector<E> materials, I interaction = {},
         SolverSettings settings = {})
      : particles_(std::move(particles)),
        materials_(std::move(materials)),
        interaction_(interaction),
        settings_(settings) {
    settings_.validate();
    check_inputs();
    particles_.shrink_to_fit();  // a reorder permutes in place: no room left from the adds
    update_smoothing_lengths();
    build_search();
    reorder();
    initial_budget_ = budget();
  }

  //! Resumes a run from a saved state (a checkpoint, io/checkpoint.hpp): `particles` in the
  //! memory order they were saved in and `state` as state() returned it. Nothing is re-sorted
  //! or re-initialised, so with the same materials, interaction and settings the next steps
  //! are bit for bit those of the run that was saved. Throws std::invalid_argument naming a
  //! field of inconsistent size, a bad material index or a next_order that is no permutation.
  Solver(Particles<D> particles, std::vector<E> materials, I interaction, SolverSettings settings,
         SolverState<D> state)
      : particles_(std::move(particles)),
        materials_(std::move(materials)),
        interaction_(interaction),
        settings_(settings) {
    settings_.validate();
    check_inputs();
    particles_.shrink_to_fit();  // a reorder permutes in place: no room left from the adds
    const std::size_t n = particles_.size();
    detail::require(state.next_order.size() == n, "Solver (restore)", "state.next_order.size()",
                    "== particles.x.size() = " + std::to_string(n), state.next_order.size());
    detail::require(std::isfinite(state.time), "Solver (restore)", "state.time", "finite",
                    state.time);
    std::vector<std::uint8_t> seen(n, 0);
    for (std::size_t k = 0; k < n; ++k) {
      const std::uint32_t j = state.next_order[k];
      detail::require(j < n && !seen[j], "Solver (restore)",
                      "state.next_order[" + std::to_string(k) + "]",
                      "a permutation of 0 .. " + std::to_string(n - 1), j);
      seen[j] = 1;
    }
    const bool saved_rates = state.has_rates();
    if (saved_rates) {  // a leapfrog's last evaluation: every array one entry a particle
      const auto require_size = [&](std::size_t size, const char* field) {
        detail::require(size == n, "Solver (restore)", std::string("state.") + field + ".size()",
                        "== particles.x.size() = " + std::to_string(n), size);
      };
      require_size(state.rates.drho.size(), "rates.drho");
      require_size(state.rates.dv.size(), "rates.dv");
      require_size(state.rates.de.size(), "rates.de");
      require_size(state.signal.size(), "signal");
      require_size(state.pressure.size(), "pressure");
      require_size(state.sound_speed.size(), "sound_speed");
      rates_ = std::move(state.rates);
      signal_ = std::move(state.signal);
      pressure_ = std::move(state.pressure);
      sound_speed_ = std::move(state.sound_speed);
    }
    set_rates_current(saved_rates);
    time_ = state.time;
    steps_ = state.steps;
    last_step_ = state.last_step;
    first_dt_ = state.first_dt;
    initial_budget_ = state.initial_budget;
    pending_order_ = std::move(state.next_order);
  }

  //! Current particles (in the solver's memory order; `id` gives the creation order).
  const Particles<D>& particles() const { return particles_; }
  //! Mutable access for set-up between steps (the caller keeps the state consistent). A
  //! leapfrog's next step notices a change (state_fingerprint) and evaluates the rates afresh.
  Particles<D>& particles() { return particles_; }
  double time() const { return time_; }
  std::size_t steps() const { return steps_; }
  const TimeStepInfo& last_step() const { return last_step_; }
  const SolverSettings& settings() const { return settings_; }
  const std::vector<E>& materials() const { return materials_; }
  const I& interaction() const { return interaction_; }

  //! Everything beyond particles, materials, interaction and settings that the next step
  //! depends on; with them it restores the run (the restoring constructor).
  SolverState<D> state() const {
    SolverState<D> s;
    s.time = time_;
    s.steps = steps_;
    s.last_step = last_step_;
    s.first_dt = first_dt_;
    s.initial_budget = initial_budget_;
    s.next_order = next_order();
    if (reuses_rates()) {
      s.rates = rates_;
      s.signal = signal_;
      s.pressure = pressure_;
      s.sound_speed = sound_speed_;
    }
    return s;
  }

  //! After a SimulationFault from a bad field: the state at the start of the failing step (the
  //! last one that passed the checks; h recomputed from it by the smoothing rule), while
  //! particles() keeps the faulty state. Otherwise (no fault, or a time-step fault, which
  //! changes nothing) a copy of particles(). Built on demand from the step's saved start.
  Particles<D> last_good_particles() const {
    if (!state_fault_) return particles_;
    Particles<D> p;
    p.x = x0_;
    p.v = v0_;
    p.m = particles_.m;
    p.rho = rho0_;
    p.e = e0_;
    p.h.resize(p.x.size());
    for (std::size_t i = 0; i < p.x.size(); ++i) {
      p.h[i] = smoothing_length(D::volume(p.m[i], p.rho[i], p.x[i]));
    }
    p.material = particles_.material;
    p.held = particles_.held;
    p.id = particles_.id;
    return p;
  }

  //! Pressure of every particle of `p` from the solver's materials (p.material indexes them).
  std::vector<double> pressures(const Particles<D>& p) const {
    std::vector<double> out(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
      out[i] = materials_.at(p.material[i]).state(p.rho[i], p.e[i]).pressure;
    }
    return out;
  }

  //! Totals now and at construction.
  Budget<D> budget() const { return budget_of(particles_); }
  const Budget<D>& initial_budget() const { return initial_budget_; }

  //! Bytes the solver keeps between steps: particle fields, rates, per-particle EOS and
  //! gradient arrays, the RK2 start state and the neighbour search (vector capacities).
  std::size_t memory_bytes() const {
    const auto bytes = [](const auto& v) { return detail::capacity_bytes(v); };
    const Particles<D>& p = particles_;
    std::size_t total = bytes(p.x) + bytes(p.v) + bytes(p.m) + bytes(p.rho) + bytes(p.e) +
                        bytes(p.h) + bytes(p.material) + bytes(p.held) + bytes(p.id);
    total += bytes(rates_.drho) + bytes(rates_.dv) + bytes(rates_.de);
    total += bytes(pressure_) + bytes(sound_speed_) + bytes(signal_) + bytes(grad_p_) +
             bytes(strain_rate_) + bytes(inverse_density_) + bytes(inverse_h_) +
             bytes(gradient_scale_) + bytes(kernel_mass_) + bytes(pair_weight_) + bytes(x0_) +
             bytes(v0_) + bytes(rho0_) + bytes(e0_);
    total += bytes(ghost_of_) + bytes(search_x_) + bytes(search_h_);
    if constexpr (requires { search_.memory_bytes(); }) total += search_.memory_bytes();
    return total;
  }

  //! The neighbour search, as the last rate evaluation built it.
  const S& search() const { return search_; }

  //! Directed neighbour pairs (i, j) of the last rate evaluation.
  std::size_t pair_count() const {
    if constexpr (pairs_once) return 2 * search_.pair_count();
    else return search_.pair_count();
  }

  //! Pressure of particle i from its material's EOS.
  double pressure(std::size_t i) const { return eos_state(i).pressure; }
  //! Sound speed of particle i from its material's EOS.
  double sound_speed(std::size_t i) const { return eos_state(i).sound_speed; }

  //! The kernel-corrected ∇p and the symmetric part ½(∇v + ∇vᵀ) of the kernel-corrected ∇v
  //! ((∇v)_ab = ∂v_a/∂x_b; the strain rate, all that the reconstruction reads) of particle i, as
  //! the last rate evaluation computed them (interactions with a gradient pass only).
  const Vector& pressure_gradient(std::size_t i) const
    requires(I::needs_gradients)
  {
    return grad_p_.at(i);
  }
  Matrix strain_rate(std::size_t i) const
    requires(I::needs_gradients)
  {
    return detail::unpack<D::dims>(strain_rate_.at(i));
  }

  //! Semi-discrete rates of the current state (also fills the stable time step).
  const Rates<D>& evaluate_rates() {
    compute_rates();
    set_rates_current(true);
    return rates_;
  }

  //! The rates on the neighbour lists and smoothing lengths of the last evaluate_rates(): the
  //! EOS and pair passes alone, without the neighbour build. Valid only while no particle has
  //! moved or been re-sorted since (so not straight after construction or a step, which move or
  //! re-sort them after their last build); for benchmarks of the pair pass
  //! (bench/bench_pair_loops.cpp, which calls evaluate_rates() first).
  const Rates<D>& evaluate_rates_on_last_neighbours() {
    compute_rates(false);
    set_rates_current(true);
    return rates_;
  }

  //! One step of at most dt_max (SolverSettings::integrator); returns what bounded it. Throws
  //! SimulationFault when the time step is not positive and finite or collapses below
  //! min_dt_fraction of the first (nothing changed), or when the step leaves a non-finite x, v,
  //! ρ or e or a ρ ≤ 0 (then particles() is that faulty state, time() and steps() count the
  //! step, and last_good_particles() is the state before it).
  TimeStepInfo step(double dt_max = std::numeric_limits<double>::infinity()) {
    state_fault_ = false;
    if (steps_ > 0 && steps_ % static_cast<std::size_t>(settings_.reorder_every) == 0) reorder();
    const bool leapfrog = settings_.integrator == Integrator::leapfrog;
    if (!reuses_rates()) compute_rates();
    rates_current_ = false;
    TimeStepInfo info = stable_step();
    if (!(first_dt_ > 0.0)) first_dt_ = info.dt;
    if (dt_max <= info.dt) {
      info.dt = dt_max;
      info.limit = TimeStepLimit::end_time;
    }
    const double dt = info.dt;
    const double t0 = time_;
    const std::size_t n = particles_.size();
    x0_ = particles_.x;
    v0_ = particles_.v;
    rho0_ = particles_.rho;
    e0_ = particles_.e;
    // Stage 1: forward Euler, y1 = y^n + dt f(y^n) (Shu & Osher 1988 eq. 2.15); the leapfrog
    // moves x to x^{n+1} = x^n + dt v^n + ½ dt² a^n instead (Integrator::leapfrog). Checked as
    // stage 2 below, since a bad y1 would break the neighbour search of the next evaluation.
    std::size_t bad = n;
    HVSPH_PARALLEL_FOR_MIN(bad)
    for (std::size_t i = 0; i < n; ++i) {
      if (leapfrog && !particles_.held[i]) {
        particles_.x[i] += dt * (particles_.v[i] + (0.5 * dt) * rates_.dv[i]);
      } else {
        particles_.x[i] += dt * particles_.v[i];
      }
      if (!particles_.held[i]) {
        particles_.v[i] += dt * rates_.dv[i];
        particles_.rho[i] += dt * rates_.drho[i];
        particles_.e[i] += dt * rates_.de[i];
        reflect_at_axis(i);
      }
      if (!valid(i)) bad = std::min(bad, i);
    }
    if (bad < n) {
      time_ += dt;
      ++steps_;
      previous_step_ = last_step_;
      last_step_ = info;
      check_state(bad, t0, 1);
    }
    compute_rates();
    // Stage 2: y^{n+1} = ½ y^n + ½ (y1 + dt f(y1)) (the leapfrog's x is final already); the
    // state check rides along (the lowest index of a particle with a non-finite field or ρ ≤ 0,
    // a min-reduction).
    HVSPH_PARALLEL_FOR_MIN(bad)
    for (std::size_t i = 0; i < n; ++i) {
      if (!leapfrog) particles_.x[i] = 0.5 * (x0_[i] + particles_.x[i] + dt * particles_.v[i]);
      if (!particles_.held[i]) {
        particles_.v[i] = 0.5 * (v0_[i] + particles_.v[i] + dt * rates_.dv[i]);
        particles_.rho[i] = 0.5 * (rho0_[i] + particles_.rho[i] + dt * rates_.drho[i]);
        particles_.e[i] = 0.5 * (e0_[i] + particles_.e[i] + dt * rates_.de[i]);
        reflect_at_axis(i);
      }
      if (!valid(i)) bad = std::min(bad, i);
    }
    time_ += dt;
    ++steps_;
    previous_step_ = last_step_;
    last_step_ = info;
    if (bad < n) check_state(bad, t0, 2);
    set_rates_current(leapfrog);  // f(x^{n+1}, y*): the next step's f^n
    return info;
  }

  //! Steps until exactly t_end (the last step is shortened to land on it); calls
  //! on_step(solver, info) after each step when given.
  template <class OnStep>
  void run_until(double t_end, OnStep&& on_step) {
    detail::require(std::isfinite(t_end) && t_end >= time_, "Solver::run_until", "t_end",
                    ">= the current time " + detail::to_text(time_), t_end);
    while (time_ < t_end) {
      const double remaining = t_end - time_;
      const TimeStepInfo info = step(remaining);
      if (info.limit == TimeStepLimit::end_time || time_ >= t_end) time_ = t_end;
      on_step(*this, info);
    }
  }
  void run_until(double t_end) {
    run_until(t_end, [](const Solver&, const TimeStepInfo&) {});
  }

 private:
  EosState eos_state(std::size_t i) const {
    return materials_[particles_.material[i]].state(particles_.rho[i], particles_.e[i]);
  }

  //! Puts the particles in the cell order of the last neighbour build (one step old at most: good
  //! enough for memory locality); the next rate evaluation rebuilds the search anyway.
  void reorder() {
    std::vector<std::uint32_t> axis_order;
    std::span<const std::uint32_t> order;
    if constexpr (D::has_axis) {
      axis_order = next_order();
      order = axis_order;
    } else {
      order = pending_order_.empty() ? search_.cell_order() : std::span<const std::uint32_t>(pending_order_);
    }
    const bool keep_rates = reuses_rates();  // (the fingerprint changes with the order)
    particles_.permute(order);
    if (keep_rates) {  // the evaluation a leapfrog step starts from moves with its particles
      permute_field(rates_.drho, order);
      permute_field(rates_.dv, order);
      permute_field(rates_.de, order);
      permute_field(signal_, order);
      permute_field(pressure_, order);
      permute_field(sound_speed_, order);
      set_rates_current(true);
    }
  }

  //! Records whether rates_ .. sound_speed_ are an evaluation of the particles as they are now
  //! (for a leapfrog, with the fingerprint of those particles).
  void set_rates_current(bool current) {
    rates_current_ = current && settings_.integrator == Integrator::leapfrog;
    if (rates_current_) rates_fingerprint_ = state_fingerprint();
  }

  //! Whether the next step starts from the last evaluation: a leapfrog with one at hand, of
  //! particles that nobody has changed since (through the mutable particles()).
  bool reuses_rates() const { return rates_current_ && state_fingerprint() == rates_fingerprint_; }

  //! A 64-bit fingerprint of everything an evaluation reads from the particles (every bit of
  //! x, v, m, ρ, e, material and held, with the index): per particle a multiply-xor chain over
  //! its words, finished by splitmix64's mixer (Steele, Lea & Flood 2014, OOPSLA, Fig. 1), and
  //! the sum over particles, so the parallel sum's order does not matter.
  std::uint64_t state_fingerprint() const {
    constexpr std::uint64_t odd = 0x9e3779b97f4a7c15u;
    const auto mix = [](std::uint64_t z) {
      z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
      z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
      return z ^ (z >> 31);
    };
    const auto word = [](double v) { return std::bit_cast<std::uint64_t>(v); };
    const std::size_t n = particles_.size();
    std::uint64_t sum = mix(n);
    HVSPH_PRAGMA(omp parallel for schedule(static) reduction(+ : sum))
    for (std::size_t i = 0; i < n; ++i) {
      std::uint64_t h = (i + 1) * odd;
      for (int d = 0; d < D::dims; ++d) {
        h = (h ^ word(particles_.x[i][d])) * odd;
        h = (h ^ word(particles_.v[i][d])) * odd;
      }
      h = (h ^ word(particles_.m[i])) * odd;
      h = (h ^ word(particles_.rho[i])) * odd;
      h = (h ^ word(particles_.e[i])) * odd;
      h = (h ^ (std::uint64_t{particles_.material[i]} << 8 | particles_.held[i])) * odd;
      sum += mix(h);
    }
    return sum;
  }

  //! The permutation reorder() applies: the real particles in the cell order of the last
  //! neighbour build (a restored solver: the saved one until its first build).
  std::vector<std::uint32_t> next_order() const {
    if (!pending_order_.empty()) return pending_order_;
    std::vector<std::uint32_t> order;
    order.reserve(particles_.size());
    // With an axis the search also sorted the ghosts; keep the real particles' order only.
    for (const std::uint32_t k : search_.cell_order()) {
      if (k < particles_.size()) order.push_back(k);
    }
    return order;
  }

  //! Builds the neighbour search; with an axis, over the particles and their mirror images.
  void build_search() {
    pending_order_.clear();
    if constexpr (D::has_axis) {
      build_axis_ghosts();
      search_.build(search_x_, search_h_, K::support);
    } else if constexpr (pairs_once) {
      search_.build_pairs_once(particles_.x, particles_.h, K::support);
    } else {
      search_.build(particles_.x, particles_.h, K::support);
    }
  }

  //! Mirror images across the axis of every particle that a real particle can reach through
  //! it (Omang, Børve & Trulsen 2006, J Comput Phys 213, §4): i reaches the image of j when
  //! r_i + r_j < support·max(h_i, h_j), so j needs an image when r_j < support·max(h_j, h_axis),
  //! h_axis the largest h of the particles that reach the axis themselves.
  void build_axis_ghosts() {
    const std::size_t n = particles_.size();
    double h_axis = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      if (std::abs(particles_.x[i][D::radial]) < K::support * particles_.h[i]) {
        h_axis = std::max(h_axis, particles_.h[i]);
      }
    }
    ghost_of_.clear();
    for (std::size_t i = 0; i < n; ++i) {
      const double reach = K::support * std::max(particles_.h[i], h_axis);
      if (std::abs(particles_.x[i][D::radial]) < reach) ghost_of_.push_back(static_cast<std::uint32_t>(i));
    }
    // Room for the ghosts first (a little more, for the next builds): growing by push_back
    // would hold two copies for a while.
    const std::size_t total = n + ghost_of_.size();
    if (search_x_.capacity() < total || search_h_.capacity() < total) {
      std::vector<Vector>().swap(search_x_);
      std::vector<double>().swap(search_h_);
      search_x_.reserve(total + total / 64);
      search_h_.reserve(total + total / 64);
    }
    search_x_.assign(particles_.x.begin(), particles_.x.end());
    search_h_.assign(particles_.h.begin(), particles_.h.end());
    for (const std::uint32_t i : ghost_of_) {
      search_x_.push_back(D::mirror(particles_.x[i]));
      search_h_.push_back(particles_.h[i]);
    }
  }

  //! Positions and smoothing lengths that the neighbour indices refer to (with axis ghosts).
  const std::vector<Vector>& search_positions() const {
    if constexpr (D::has_axis) return search_x_;
    else return particles_.x;
  }
  const std::vector<double>& search_smoothing() const {
    if constexpr (D::has_axis) return search_h_;
    else return particles_.h;
  }

  //! The real particle behind neighbour index j (j itself unless j is an axis ghost).
  std::size_t source_of(std::size_t j) const {
    if constexpr (D::has_axis) {
      return j < particles_.size() ? j : ghost_of_[j - particles_.size()];
    } else {
      return j;
    }
  }

  //! Velocity of neighbour index j (an axis ghost moves as the mirror image of its source).
  Vector neighbour_velocity(std::size_t j) const {
    if constexpr (D::has_axis) {
      if (j >= particles_.size()) return D::mirror(particles_.v[source_of(j)]);
    }
    return particles_.v[j];
  }

  //! A particle that a step would carry across the axis is reflected in it (the axis is a
  //! mirror); this keeps r >= 0 and changes neither the axial momentum nor the energy.
  void reflect_at_axis(std::size_t i) {
    if constexpr (D::has_axis) {
      if (particles_.x[i][D::radial] < 0.0) {
        particles_.x[i] = D::mirror(particles_.x[i]);
        particles_.v[i] = D::mirror(particles_.v[i]);
      }
    }
  }

  //! η V^(1/d) (sqrt and cbrt rather than pow: a few times cheaper).
  double smoothing_length(double volume) const {
    if constexpr (D::dims == 1) return settings_.eta * volume;
    else if constexpr (D::dims == 2) return settings_.eta * std::sqrt(volume);
    else return settings_.eta * std::cbrt(volume);
  }

  //! h = η V^(1/d), V = D::volume(m, ρ, x) (design notes; Price 2012, J Comput Phys 231, eq. 10).
  void update_smoothing_lengths() {
    const std::size_t n = particles_.size();
    HVSPH_PARALLEL_FOR
    for (std::size_t i = 0; i < n; ++i) {
      const double volume = D::volume(particles_.m[i], particles_.rho[i], particles_.x[i]);
      particles_.h[i] = smoothing_length(volume);
    }
  }

  //! The pair state of neighbour index i; an axis ghost is its source particle mirrored.
  State load(std::size_t i) const {
    if constexpr (D::has_axis) {
      if (i >= particles_.size()) return mirrored(load(ghost_of_[i - particles_.size()]));
    }
    State s;
    s.x = particles_.x[i];
    s.v = particles_.v[i];
    if constexpr (D::has_geometric_sources) s.mass = kernel_mass_[i];
    else s.mass = D::kernel_mass(particles_.m[i], particles_.x[i]);
    s.rho = particles_.rho[i];
    s.inverse_rho = inverse_density_[i];
    s.e = particles_.e[i];
    s.p = pressure_[i];
    s.c = sound_speed_[i];
    if constexpr (I::needs_gradients) {
      s.grad_p = grad_p_[i];
      s.strain_rate = detail::unpack<D::dims>(strain_rate_[i]);
    }
    return s;
  }

  //! A pair state reflected in the axis: position, velocity and gradients (M = diag(1, -1)).
  static State mirrored(State s) {
    s.x = D::mirror(s.x);
    s.v = D::mirror(s.v);
    if constexpr (I::needs_gradients) {
      s.grad_p = D::mirror(s.grad_p);
      const Matrix reflect = D::mirror(Vector::Ones()).asDiagonal();
      s.strain_rate = reflect * s.strain_rate * reflect;
    }
    return s;
  }

  //! 1/h and the kernel's gradient_scale(h) of every neighbour index: the pair loops then take
  //! no division but 1/r.
  void update_kernel_factors() {
    const std::vector<double>& h = search_smoothing();
    inverse_h_.resize(h.size());
    gradient_scale_.resize(h.size());
    HVSPH_PARALLEL_FOR
    for (std::size_t k = 0; k < h.size(); ++k) {
      inverse_h_[k] = 1.0 / h[k];
      gradient_scale_[k] = K::template gradient_scale<D::dims>(h[k]);
    }
    if constexpr (D::has_geometric_sources) {  // RZ: planar masses and pair weights, per ring
      const std::size_t n = particles_.size();
      kernel_mass_.resize(n);
      pair_weight_.resize(h.size());
      HVSPH_PARALLEL_FOR
      for (std::size_t k = 0; k < h.size(); ++k) {
        pair_weight_[k] = D::pair_weight(search_positions()[k], h[k]);
        if (k < n) kernel_mass_[k] = D::kernel_mass(particles_.m[k], particles_.x[k]);
      }
    }
  }

  //! Per-thread room for one particle's decoded neighbour indices (coded searches only).
  using NeighbourBuffer = std::vector<std::uint32_t>;

  //! The neighbours of i as a range of indices: a coded list (CellList) is decoded into
  //! `buffer` first, in a loop of its own, so the pair loop runs over plain indices.
  decltype(auto) neighbours_of(std::size_t i, NeighbourBuffer& buffer) const {
    if constexpr (requires { search_.neighbours(i).decode_into(buffer); }) {
      return search_.neighbours(i).decode_into(buffer);
    } else {
      return search_.neighbours(i);
    }
  }

  //! Pair geometry of (i, j); false for coincident particles, which exert no force.
  bool geometry(std::size_t i, std::size_t j, PairGeometry<D>& g) const {
    const Vector dx = search_positions()[j] - particles_.x[i];
    const double r2 = dx.squaredNorm();
    if (!(r2 > 0.0)) return false;
    g.r = std::sqrt(r2);
    const double inverse_r = 1.0 / g.r;
    g.e_ij = dx * inverse_r;
    g.h_ij = 0.5 * (particles_.h[i] + search_smoothing()[j]);
    // Mean of the two kernels' slopes (Hernquist & Katz 1989, ApJS 70, eq. 2.10): symmetric in
    // (i, j), so momentum and energy are conserved pair by pair.
    g.dwdr = 0.5 * (gradient_scale_[i] * K::shape_slope(g.r * inverse_h_[i]) +
                    gradient_scale_[j] * K::shape_slope(g.r * inverse_h_[j]));
    return true;
  }

  void compute_rates(bool rebuild_neighbours = true) {
    const std::size_t n = particles_.size();
    if (rebuild_neighbours) {
      update_smoothing_lengths();
      if constexpr (I::needs_gradients) {
        // The build's sorted copies (CellList) need room for a while; the last evaluation's
        // gradients, which compute_gradients() sums anew, give it back (the peak of a step).
        std::vector<Vector>().swap(grad_p_);
        std::vector<SymmetricMatrix>().swap(strain_rate_);
      }
      build_search();
    }
    update_kernel_factors();
    pressure_.resize(n);
    sound_speed_.resize(n);
    inverse_density_.resize(n);
    HVSPH_PARALLEL_FOR
    for (std::size_t i = 0; i < n; ++i) {
      const EosState s = eos_state(i);
      pressure_[i] = s.pressure;
      sound_speed_[i] = s.sound_speed;
      inverse_density_[i] = 1.0 / particles_.rho[i];
    }
    if constexpr (I::needs_gradients) compute_gradients();
    rates_.resize(n);
    if constexpr (symmetric_pass) {
      accumulate_each_pair_once();
    } else {
      accumulate_per_particle();
    }
  }

  //! Whether the rates come from one evaluation per pair for both particles (Cartesian
  //! geometry); RZ gathers per particle, since its axis ghosts and hoop sums belong to one side.
  static constexpr bool symmetric_pass = !D::has_axis && !D::has_geometric_sources;
  //! Whether the search lists each pair once (CellList::build_pairs_once), for the symmetric
  //! pass (and the symmetric gradient pass of second-order interactions).
  static constexpr bool pairs_once =
      symmetric_pass && requires(S& s, const std::vector<Vector>& x, const std::vector<double>& h) {
        s.build_pairs_once(x, h, 1.0);
      };

  //! The pairs the symmetric pass evaluates at i, in `buffer`: i's list when the search lists
  //! each pair once, else its neighbours j > i (the lists are symmetric).
  std::span<const std::uint32_t> owned_neighbours_of(std::size_t i, NeighbourBuffer& buffer) const {
    if constexpr (pairs_once) {
      return search_.neighbours(i).decode_into(buffer);
    } else if constexpr (requires { search_.neighbours(i).decode_into(buffer); }) {
      std::size_t kept = 0;
      // in place, branch-free (later and earlier neighbours alternate): kept ≤ the read position
      for (const std::uint32_t j : search_.neighbours(i).decode_into(buffer)) {
        buffer[kept] = j;
        kept += j > i;
      }
      return {buffer.data(), kept};
    } else {
      buffer.clear();
      for (const std::uint32_t j : search_.neighbours(i)) {
        if (j > i) buffer.push_back(j);
      }
      return {buffer.data(), buffer.size()};
    }
  }

  //! How the symmetric pass splits the particles, in memory order: into blocks of equal size, at
  //! least the largest |j - i| of the pairs it evaluates at i. A block then writes to itself and
  //! its two neighbours only (to the next one only when every j > i), so the blocks of one
  //! colour (index modulo 3, or 2) write to disjoint particles and run in parallel. Each particle
  //! receives its pairs in an order fixed by the lists alone: the same bits for any number of
  //! threads.
  struct PassBlocks {
    std::size_t size;     //!< particles a block
    std::size_t colours;  //!< 3, or 2 when every j > i
  };
  PassBlocks pass_blocks() const {
    std::size_t forward = 0, backward = 0;  // largest j - i and i - j
    if constexpr (requires { search_.index_reach(); }) {  // as the build recorded them
      const auto reach = search_.index_reach();
      forward = reach.forward;
      // a full list holds each pair both ways, and the pass takes the j > i of them
      backward = pairs_once ? reach.backward : 0;
    } else {
      HVSPH_PRAGMA(omp parallel reduction(max : forward, backward))
      {
        NeighbourBuffer buffer;
        HVSPH_PRAGMA(omp for schedule(static))
        for (std::size_t i = 0; i < particles_.size(); ++i) {
          for (const std::uint32_t j : owned_neighbours_of(i, buffer)) {
            forward = std::max<std::size_t>(forward, j > i ? j - i : 0);
            backward = std::max<std::size_t>(backward, j < i ? i - j : 0);
          }
        }
      }
    }
    constexpr std::size_t smallest = 64;
    return {std::max({forward, backward, smallest}), backward > 0 ? std::size_t{3} : std::size_t{2}};
  }

  //! Calls add_pairs_of(i, buffer) for every particle, in the blocks and colours of
  //! pass_blocks(): a call may add to the sums of i and of every j that i owns, and each particle
  //! receives its pairs in an order the lists alone fix (the same bits for any thread count).
  template <class F>
  void for_each_owner_in_blocks(F&& add_pairs_of) {
    const std::size_t n = particles_.size();
    const PassBlocks split = pass_blocks();
    const std::size_t size = split.size, colours = split.colours;
    const std::size_t blocks = (n + size - 1) / size;
    HVSPH_PRAGMA(omp parallel)
    {  // one decoding buffer per thread
      NeighbourBuffer buffer;
      for (std::size_t colour = 0; colour < colours; ++colour) {
        HVSPH_PRAGMA(omp for schedule(dynamic, 1))
        for (std::size_t k = 0; k < (blocks + colours - 1 - colour) / colours; ++k) {
          const std::size_t b = colours * k + colour;
          for (std::size_t i = b * size; i < std::min(n, (b + 1) * size); ++i) {
            add_pairs_of(i, buffer);
          }
        }  // the implied barrier: one colour after the other
      }
    }
  }

  //! The pair pass of symmetric_pass: each pair evaluated once, by rates_of_pair(), its two
  //! rates added to both particles: momentum is exchanged pair by pair, so it is conserved to
  //! round-off, and the pass does half the pair arithmetic of a gather.
  void accumulate_each_pair_once() {
    signal_.assign(sound_speed_.begin(), sound_speed_.end());
    for_each_owner_in_blocks([this](std::size_t i, NeighbourBuffer& buffer) {
      accumulate_pairs_of(i, buffer);
    });
  }

  //! Adds the pairs i owns (owned_neighbours_of) to the rates and signal velocities of i and j.
  void accumulate_pairs_of(std::size_t i, NeighbourBuffer& buffer) {
    const State a = load(i);
    PairRate<D> sum;
    double v_sig = 0.0;
    PairGeometry<D> g;
    for (const std::uint32_t j : owned_neighbours_of(i, buffer)) {
      if (!geometry(i, j, g)) continue;
      const State b = load(j);
      const PairRates<D> r = rates_of_pair(interaction_, a, b, g);
      sum.drho += r.i.drho;
      sum.dv += r.i.dv;
      sum.de += r.i.de;
      rates_.drho[j] += r.j.drho;
      rates_.dv[j] += r.j.dv;
      rates_.de[j] += r.j.de;
      const double pair_signal = interaction_.signal_velocity(a, b, g);  // symmetric in the pair
      v_sig = std::max(v_sig, pair_signal);
      signal_[j] = std::max(signal_[j], pair_signal);
    }
    rates_.drho[i] += sum.drho;
    rates_.dv[i] += sum.dv;
    rates_.de[i] += sum.de;
    signal_[i] = std::max(signal_[i], v_sig);
  }

  //! The pair pass of RZ: each particle sums over all its neighbours (and axis ghosts).
  void accumulate_per_particle() {
    const std::size_t n = particles_.size();
    signal_.assign(n, 0.0);
    HVSPH_PRAGMA(omp parallel)
    {  // one decoding buffer per thread
      NeighbourBuffer buffer;
      HVSPH_PRAGMA(omp for schedule(dynamic, 256))
      for (std::size_t i = 0; i < n; ++i) {
        const State a = load(i);
        PairRate<D> sum;
        double v_sig = a.c;
        PairGeometry<D> g;
        [[maybe_unused]] GeometricSum<D> hoop;
        for (const std::uint32_t j : neighbours_of(i, buffer)) {
          if (!geometry(i, j, g)) continue;
          State b = load(j);
          [[maybe_unused]] const double planar_mass = b.mass;
          if constexpr (D::has_geometric_sources) {
            // RZ: the symmetric pair mass in the sums, and its excess over the planar mass
            b.mass = D::pair_mass(particles_.m[source_of(j)], pair_weight_[i], pair_weight_[j]);
            D::add_to_hoop_sum(hoop, b.mass, planar_mass, b.rho, g.dwdr, g.e_ij);
          }
          const PairRate<D> r = interaction_.rate(a, b, g);
          if constexpr (D::has_geometric_sources) {
            // continuity is the planar divergence: j's planar mass, not the symmetric pair mass
            sum.drho += r.drho * (planar_mass / b.mass);
          } else {
            sum.drho += r.drho;
          }
          sum.dv += r.dv;
          sum.de += r.de;
          v_sig = std::max(v_sig, interaction_.signal_velocity(a, b, g));
        }
        // Hoop terms of axisymmetric geometry (physics reference §3); compiled out elsewhere.
        if constexpr (D::has_geometric_sources) {
          D::add_geometric_sources(a, particles_.h[i], hoop, sum);
        }
        rates_.drho[i] = sum.drho;
        rates_.dv[i] = sum.dv;
        rates_.de[i] = sum.de;
        signal_[i] = v_sig;
      }
    }
  }

  //! Kernel-corrected SPH gradients of p and v, exact for linear fields:
  //! ∇q_i = (Σ_j V_j (q_j - q_i) ⊗ ∇_i W_ij) M_i⁻¹, M_i = Σ_j V_j (x_j - x_i) ⊗ ∇_i W_ij
  //! (Randles & Libersky 1996, Comput Methods Appl Mech Eng 139, eq. 23). Of ∇v only its
  //! symmetric part is kept (strain_rate_), which is all the reconstruction reads.
  void compute_gradients() {
    if constexpr (symmetric_pass) compute_gradients_each_pair_once();
    else compute_gradients_per_particle();
  }

  //! M_i⁻¹ of compute_gradients, or zero where M_i is singular (too few neighbours to fit a
  //! gradient): then the gradients are zero, first order at that particle.
  static Matrix correction_inverse(const Matrix& m) {
    Matrix inverse = Matrix::Zero();
    bool invertible = false;
    if constexpr (D::dims == 1) {
      invertible = std::abs(m(0, 0)) > 0.0;
      if (invertible) inverse(0, 0) = 1.0 / m(0, 0);
    } else {
      double determinant = 0.0;
      m.computeInverseAndDetWithCheck(inverse, determinant, invertible, 1e-12 * m.norm());
    }
    return invertible ? inverse : Matrix::Zero();
  }

  //! Where the symmetric gradient pass keeps M_i and then M_i⁻¹ (symmetric, packed): in the
  //! rate and signal arrays, which nothing reads between the evaluation's start and the pair
  //! pass that overwrites them (compute_rates); 48 bytes a particle in 3D that need no array of
  //! their own. The first dims components are rates_.dv[i], the others rates_.drho[i],
  //! rates_.de[i] and signal_[i].
  SymmetricMatrix correction(std::size_t i) const {
    constexpr int beyond_dv = SymmetricMatrix::SizeAtCompileTime - D::dims;
    static_assert(beyond_dv <= 3, "the rate and signal arrays hold the packed matrix");
    SymmetricMatrix m;
    m.template head<D::dims>() = rates_.dv[i];
    if constexpr (beyond_dv > 0) m[D::dims] = rates_.drho[i];
    if constexpr (beyond_dv > 1) m[D::dims + 1] = rates_.de[i];
    if constexpr (beyond_dv > 2) m[D::dims + 2] = signal_[i];
    return m;
  }
  void set_correction(std::size_t i, const SymmetricMatrix& m) {
    constexpr int beyond_dv = SymmetricMatrix::SizeAtCompileTime - D::dims;
    rates_.dv[i] = m.template head<D::dims>();
    if constexpr (beyond_dv > 0) rates_.drho[i] = m[D::dims];
    if constexpr (beyond_dv > 1) rates_.de[i] = m[D::dims + 1];
    if constexpr (beyond_dv > 2) signal_[i] = m[D::dims + 2];
  }
  void add_to_correction(std::size_t i, const SymmetricMatrix& m) {
    set_correction(i, correction(i) + m);
  }

  //! compute_gradients in Cartesian geometry, each pair once for both particles, in the blocks
  //! of the pair pass (the same bits for any thread count). Seen from j the pair's terms are
  //! i's with the volumes swapped: (x_i - x_j) ⊗ ∇_j W_ji = (x_j - x_i) ⊗ ∇_i W_ij and
  //! (q_i - q_j) ∇_j W_ji = (q_j - q_i) ∇_i W_ij. Two passes: M_i, inverted; then the sums with
  //! M_i⁻¹ applied to each term (the sums are linear in it), so that only ∇p and the symmetric
  //! part of ∇v are summed, not the whole ∇v.
  void compute_gradients_each_pair_once() {
    const std::size_t n = particles_.size();
    rates_.resize(n);  // zero: the sums of M (correction)
    signal_.assign(n, 0.0);
    for_each_owner_in_blocks([this](std::size_t i, NeighbourBuffer& buffer) {
      const double volume_i = particles_.m[i] * inverse_density_[i];  // Cartesian m/ρ
      SymmetricMatrix sum = SymmetricMatrix::Zero();
      PairGeometry<D> g;
      for (const std::uint32_t j : owned_neighbours_of(i, buffer)) {
        if (!geometry(i, j, g)) continue;
        const double volume_j = particles_.m[j] * inverse_density_[j];
        // (x_j - x_i) ⊗ ∇_i W_ij = -r W' e_ij ⊗ e_ij
        const SymmetricMatrix outer = detail::symmetric_outer<D::dims>(g.e_ij, -(g.r * g.dwdr) * g.e_ij);
        sum += volume_j * outer;
        add_to_correction(j, volume_i * outer);
      }
      add_to_correction(i, sum);
    });
    HVSPH_PARALLEL_FOR
    for (std::size_t i = 0; i < n; ++i) {
      const SymmetricMatrix inverse =
          detail::symmetric_part<D::dims>(correction_inverse(detail::unpack<D::dims>(correction(i))));
      set_correction(i, inverse);
    }
    grad_p_.assign(n, Vector::Zero());
    strain_rate_.assign(n, SymmetricMatrix::Zero());
    for_each_owner_in_blocks([this](std::size_t i, NeighbourBuffer& buffer) {
      const double volume_i = particles_.m[i] * inverse_density_[i];  // Cartesian m/ρ
      const Matrix inverse_i = detail::unpack<D::dims>(correction(i));
      Vector sum_p = Vector::Zero();
      SymmetricMatrix sum_v = SymmetricMatrix::Zero();
      PairGeometry<D> g;
      for (const std::uint32_t j : owned_neighbours_of(i, buffer)) {
        if (!geometry(i, j, g)) continue;
        const double volume_j = particles_.m[j] * inverse_density_[j];
        const Vector grad_w = -g.dwdr * g.e_ij;  // ∇_i W_ij
        const Vector w_i = volume_j * (inverse_i * grad_w);
        const Vector w_j = volume_i * (detail::unpack<D::dims>(correction(j)) * grad_w);
        const double dp = pressure_[j] - pressure_[i];
        const Vector dv = particles_.v[j] - particles_.v[i];
        sum_p += dp * w_i;
        sum_v += detail::symmetric_outer<D::dims>(dv, w_i);
        grad_p_[j] += dp * w_j;
        strain_rate_[j] += detail::symmetric_outer<D::dims>(dv, w_j);
      }
      grad_p_[i] += sum_p;
      strain_rate_[i] += sum_v;
    });
  }

  //! compute_gradients as a gather over each particle's neighbours and axis ghosts (RZ).
  void compute_gradients_per_particle() {
    const std::size_t n = particles_.size();
    grad_p_.resize(n);
    strain_rate_.resize(n);
    HVSPH_PRAGMA(omp parallel)
    {  // one decoding buffer per thread
      NeighbourBuffer buffer;
      HVSPH_PRAGMA(omp for schedule(dynamic, 256))
      for (std::size_t i = 0; i < n; ++i) {
        Matrix m = Matrix::Zero();
        Vector gp = Vector::Zero();
        Matrix gv = Matrix::Zero();
        PairGeometry<D> g;
        for (const std::uint32_t j : neighbours_of(i, buffer)) {
          if (!geometry(i, j, g)) continue;
          const std::size_t k = source_of(j);
          const double volume = D::volume(particles_.m[k], particles_.rho[k], particles_.x[k]);
          const Vector v_j = neighbour_velocity(j);
          const Vector grad_w = -g.dwdr * g.e_ij;  // ∇_i W_ij
          m += (volume * g.r) * g.e_ij * grad_w.transpose();
          gp += (volume * (pressure_[k] - pressure_[i])) * grad_w;
          gv += volume * (v_j - particles_.v[i]) * grad_w.transpose();
        }
        const Matrix inverse = correction_inverse(m);
        grad_p_[i] = inverse.transpose() * gp;
        strain_rate_[i] = detail::symmetric_part<D::dims>(gv * inverse);
      }
    }
  }

  //! The smallest stable time step over the particles, what set it and which particle. Throws
  //! SimulationFault for a particle whose signal velocity or acceleration is not finite (a bad
  //! EOS state), a time step that is not positive and finite, or one below min_dt_fraction of
  //! the first step's.
  TimeStepInfo stable_step() const {
    TimeStepInfo info;
    info.courant_dt = std::numeric_limits<double>::infinity();
    info.acceleration_dt = std::numeric_limits<double>::infinity();
    std::size_t courant_particle = 0, acceleration_particle = 0;
    const std::size_t n = particles_.size();
    // First particles with a non-finite EOS state, signal velocity or acceleration; a bad EOS
    // state infects its neighbours' sums, so it is named before them.
    std::size_t bad_eos = n, bad_signal = n, bad_acceleration = n;
    for (std::size_t i = 0; i < n; ++i) {
      if (particles_.held[i]) continue;
      const double h = particles_.h[i];
      if (!std::isfinite(pressure_[i]) || !std::isfinite(sound_speed_[i])) {
        bad_eos = std::min(bad_eos, i);
      }
      if (!(signal_[i] >= 0.0) || !std::isfinite(signal_[i])) bad_signal = std::min(bad_signal, i);
      const double dt_c = settings_.courant * h / signal_[i];
      if (dt_c < info.courant_dt) {
        info.courant_dt = dt_c;
        courant_particle = i;
      }
      const double a = rates_.dv[i].norm();
      if (!std::isfinite(a)) bad_acceleration = std::min(bad_acceleration, i);
      const double dt_a = a > 0.0 ? settings_.acceleration * std::sqrt(h / a)
                                  : std::numeric_limits<double>::infinity();
      if (dt_a < info.acceleration_dt) {
        info.acceleration_dt = dt_a;
        acceleration_particle = i;
      }
    }
    if (bad_eos < n) {
      const bool p_bad = !std::isfinite(pressure_[bad_eos]);
      throw time_step_fault(bad_eos, p_bad ? "p" : "c",
                            p_bad ? pressure_[bad_eos] : sound_speed_[bad_eos],
                            "the equation of state gives a non-finite pressure or sound speed");
    }
    if (bad_signal < n) {
      throw time_step_fault(bad_signal, "v_sig", signal_[bad_signal],
                            "signal velocity is not finite and >= 0");
    }
    if (bad_acceleration < n) {
      throw time_step_fault(bad_acceleration, "|dv/dt|", rates_.dv[bad_acceleration].norm(),
                            "acceleration is not finite");
    }
    const bool courant_limits = info.courant_dt <= info.acceleration_dt;
    info.dt = courant_limits ? info.courant_dt : info.acceleration_dt;
    info.limit = courant_limits ? TimeStepLimit::courant : TimeStepLimit::acceleration;
    const std::size_t limiting = courant_limits ? courant_particle : acceleration_particle;
    info.particle = particles_.id[limiting];
    if (!(info.dt > 0.0) || !std::isfinite(info.dt)) {
      throw time_step_fault(limiting, "dt", info.dt,
                            std::string("time step is not positive and finite (") +
                                to_string(info.limit) + " limit)");
    }
    if (first_dt_ > 0.0 && info.dt < settings_.min_dt_fraction * first_dt_) {
      std::ostringstream why;
      why << "time step collapsed below min_dt_fraction " << settings_.min_dt_fraction
          << " of the first step's " << first_dt_ << " (" << to_string(info.limit) << " limit)";
      throw time_step_fault(limiting, "dt", info.dt, why.str());
    }
    return info;
  }

  //! "<dt> (<limit> limit, particle id <k>)" of a step, for fault messages.
  static std::string describe(const TimeStepInfo& s) {
    std::ostringstream out;
    out << s.dt << " (" << to_string(s.limit) << " limit, particle id " << s.particle << ")";
    return out.str();
  }

  //! A fault found while choosing the time step at particle i (nothing has changed yet).
  SimulationFault time_step_fault(std::size_t i, const char* field, double value,
                                  const std::string& what_went_wrong) const {
    FaultDetails d;
    d.step = steps_ + 1;
    d.time = time_;
    d.particle = particles_.id[i];
    d.position.assign(particles_.x[i].data(), particles_.x[i].data() + D::dims);
    d.field = field;
    d.value = value;
    d.reason = steps_ > 0 ? "previous time step " + describe(last_step_) : "first step";
    std::ostringstream what;
    what << "Solver: step " << d.step << " at t = " << time_ << ": " << what_went_wrong
         << ": particle id " << d.particle << " at x = (" << particles_.x[i].transpose() << ") has "
         << field << " = " << value << " (rho = " << particles_.rho[i] << ", e = "
         << particles_.e[i] << ", c = " << sound_speed_[i] << "); " << d.reason;
    return SimulationFault(what.str(), std::move(d), make_last_good());
  }

  //! Whether particle i has finite x, v, ρ, e and ρ > 0.
  bool valid(std::size_t i) const {
    return particles_.x[i].allFinite() && particles_.v[i].allFinite() &&
           std::isfinite(particles_.e[i]) && std::isfinite(particles_.rho[i]) &&
           particles_.rho[i] > 0.0;
  }

  //! Stops the run at the invalid particle `bad` (found by step(), which began at t0, after
  //! its RK `stage`), naming the step, time, particle id and position, the bad field and value,
  //! and the time steps.
  [[noreturn]] void check_state(std::size_t bad, double t0, int stage) {
    state_fault_ = true;
    FaultDetails d;
    d.step = steps_;
    d.time = time_;
    d.particle = particles_.id[bad];
    d.position.assign(particles_.x[bad].data(), particles_.x[bad].data() + D::dims);
    const auto first_bad = [](const Vector& v) {
      for (int k = 0; k < D::dims; ++k) {
        if (!std::isfinite(v[k])) return v[k];
      }
      return v[0];
    };
    if (!particles_.x[bad].allFinite()) {
      d.field = "x";
      d.value = first_bad(particles_.x[bad]);
    } else if (!particles_.v[bad].allFinite()) {
      d.field = "v";
      d.value = first_bad(particles_.v[bad]);
    } else if (!(std::isfinite(particles_.rho[bad]) && particles_.rho[bad] > 0.0)) {
      d.field = "rho";
      d.value = particles_.rho[bad];
    } else {
      d.field = "e";
      d.value = particles_.e[bad];
    }
    d.reason = "time step " + describe(last_step_) +
               (steps_ > 1 ? ", previous " + describe(previous_step_) : std::string());
    std::ostringstream what;
    what << "Solver: step " << d.step << " (t = " << t0 << " to " << time_ << ", RK stage " << stage
         << "): particle id "
         << d.particle << " at x = (" << particles_.x[bad].transpose() << ") has "
         << (d.field == "rho" ? "non-positive or non-finite " : "non-finite ") << d.field
         << " = " << d.value << " (rho = " << particles_.rho[bad] << ", e = " << particles_.e[bad]
         << ", v = (" << particles_.v[bad].transpose() << ")); " << d.reason;
    LastGoodState<D> good;
    good.particles = last_good_particles();
    good.pressure = pressures(good.particles);
    good.time = t0;
    good.steps = steps_ - 1;
    throw SimulationFault(what.str(), std::move(d),
                          std::make_shared<const std::any>(std::move(good)));
  }

  //! The current state as the last good one (a time-step fault: the step changed nothing).
  std::shared_ptr<const std::any> make_last_good() const {
    LastGoodState<D> good;
    good.particles = particles_;
    good.pressure = pressures(particles_);
    good.time = time_;
    good.steps = steps_;
    return std::make_shared<const std::any>(std::move(good));
  }

  //! Throws std::invalid_argument naming the first bad input: no particles or materials, fields
  //! of unequal length, a non-finite x, v or e, m or ρ not > 0, a bad material index, or (RZ) a
  //! particle not at r > 0. Particles::add checks the same, but the fields are public.
  void check_inputs() const {
    if (particles_.size() == 0) throw std::invalid_argument("Solver: particles must not be empty");
    if (materials_.empty()) throw std::invalid_argument("Solver: materials must not be empty");
    const std::size_t n = particles_.size();
    const std::pair<const char*, std::size_t> sizes[] = {
        {"particles.v.size()", particles_.v.size()},
        {"particles.m.size()", particles_.m.size()},
        {"particles.rho.size()", particles_.rho.size()},
        {"particles.e.size()", particles_.e.size()},
        {"particles.h.size()", particles_.h.size()},
        {"particles.material.size()", particles_.material.size()},
        {"particles.held.size()", particles_.held.size()},
        {"particles.id.size()", particles_.id.size()}};
    for (const auto& entry : sizes) {
      if (entry.second != n) {
        detail::require(false, "Solver", entry.first,
                        "== particles.x.size() = " + std::to_string(n), entry.second);
      }
    }
    const auto field = [](const char* name, std::size_t i) {
      return std::string("particles.") + name + "[" + std::to_string(i) + "]";
    };
    for (std::size_t i = 0; i < n; ++i) {
      for (int d = 0; d < D::dims; ++d) {
        if (!std::isfinite(particles_.x[i][d])) {
          detail::require(false, "Solver", field("x", i), "finite", particles_.x[i][d]);
        }
        if (!std::isfinite(particles_.v[i][d])) {
          detail::require(false, "Solver", field("v", i), "finite", particles_.v[i][d]);
        }
      }
      if (!std::isfinite(particles_.e[i])) {
        detail::require(false, "Solver", field("e", i), "finite", particles_.e[i]);
      }
      if (!(std::isfinite(particles_.m[i]) && particles_.m[i] > 0.0)) {
        detail::require_positive("Solver", field("m", i), particles_.m[i]);
      }
      if (!(std::isfinite(particles_.rho[i]) && particles_.rho[i] > 0.0)) {
        detail::require_positive("Solver", field("rho", i), particles_.rho[i]);
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      detail::require(particles_.material[i] < materials_.size(), "Solver",
                      "particles.material[" + std::to_string(i) + "]",
                      "< " + std::to_string(materials_.size()), particles_.material[i]);
      if constexpr (D::has_axis) {
        // a ring of mass m on the axis would have the planar mass m/(2π·0) = ∞
        detail::require(particles_.x[i][D::radial] > 0.0, "Solver",
                        "particles.x[" + std::to_string(i) + "] radius r",
                        "> 0 (rings lie off the axis; put the innermost row at r = spacing/2)",
                        particles_.x[i][D::radial]);
      }
    }
  }

  Particles<D> particles_;
  std::vector<E> materials_;
  [[no_unique_address]] I interaction_;
  SolverSettings settings_;
  S search_;
  double time_ = 0.0;
  std::size_t steps_ = 0;
  TimeStepInfo last_step_{};
  Budget<D> initial_budget_{};
  Rates<D> rates_;
  std::vector<double> pressure_, sound_speed_, signal_;
  std::vector<double> inverse_density_;  //!< 1/ρ of each particle (compute_rates)
  std::vector<double> inverse_h_, gradient_scale_;  //!< per neighbour index (update_kernel_factors)
  std::vector<double> kernel_mass_, pair_weight_;   //!< RZ only: planar mass, pair weight
  std::vector<Vector> grad_p_;                   //!< ∇p (compute_gradients)
  std::vector<SymmetricMatrix> strain_rate_;     //!< ½(∇v + ∇vᵀ) (compute_gradients)
  std::vector<Vector> x0_, v0_;
  std::vector<double> rho0_, e0_;
  std::vector<std::uint32_t> ghost_of_;  //!< axis ghosts: their source particles
  std::vector<Vector> search_x_;         //!< particles then axis ghosts (geometries with an axis)
  std::vector<double> search_h_;
  double first_dt_ = 0.0;        //!< stable time step of the first step (min_dt_fraction)
  TimeStepInfo previous_step_{};  //!< the step before last_step_ (fault messages)
  bool state_fault_ = false;     //!< the last step left a bad field; x0_ .. e0_ hold its start
  //! rates_, signal_, pressure_ and sound_speed_ are an evaluation of the current particles
  //! (after a leapfrog step: of x^{n+1} and the predicted v*, ρ*, e*, by design)
  bool rates_current_ = false;
  std::uint64_t rates_fingerprint_ = 0;  //!< state_fingerprint() of the particles they are of
  std::vector<std::uint32_t> pending_order_;  //!< a restored next_order, until the next build
};

}  // namespace hvsph

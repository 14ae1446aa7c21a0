#pragma once
#include <algorithm>
#include <any>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <limits>
#include <memory>
#include <numeric>
#include <optional>
#include <span>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "hvsph/analysis/conservation.hpp"
#include "hvsph/boundary/axis_mirror.hpp"
#include "hvsph/boundary/boundary.hpp"
#include "hvsph/boundary/held_layers.hpp"
#include "hvsph/concepts.hpp"
#include "hvsph/detail/capacity.hpp"
#include "hvsph/detail/input_checks.hpp"
#include "hvsph/detail/solver_options.hpp"
#include "hvsph/effects/effect.hpp"
#include "hvsph/evaluation/rate_evaluator.hpp"
#include "hvsph/evaluation/time_step_votes.hpp"
#include "hvsph/fault.hpp"
#include "hvsph/fields.hpp"
#include "hvsph/integrator/by_name.hpp"
#include "hvsph/neighbour/cell_list.hpp"
#include "hvsph/particles.hpp"
#include "hvsph/settings.hpp"
#include "hvsph/threads.hpp"

namespace hvsph {

//! SPH solver: it composes and computes nothing itself. A Dimension, a Kernel, a
//! PairInteraction and an EquationOfState (one parameter set per material) at compile time,
//! and Options in any order: a NeighbourSearch (CellList<D> by default; SkinLists<D> keeps its
//! lists across evaluations), `Effects<...>` (none), `Boundaries<...>` (added to the solver's own:
//! the axis mirror of RZ and the held layers), a TimeIntegrator (by default the one
//! SolverSettings::integrator names) and a domain (OneProcess by default; MpiDomain, hvsph/mpi.hpp,
//! docs/architecture.md "The domain"). The integrator advances the state, asking the RateEvaluator
//! (the spatial operator) for rates; the time step is the smallest of the Courant, acceleration and
//! effects' votes.
template <Dimension D, Kernel<D> K, class I, EquationOfState E, class... Options>
requires PairInteraction<I, D>
class Solver {
  using Picked = detail::SolverOptions<D, Options...>;

 public:
  using Vector = typename D::Vector;
  using Matrix = Eigen::Matrix<double, D::dims, D::dims>;
  using Dim = D;  //!< the policies, for code that restores a solver (io/checkpoint.hpp)
  using Eos = E;
  using Interaction = I;
  using Search = typename Picked::Search;
  using EffectList = typename Picked::EffectList;
  using UserBoundaries = typename Picked::UserBoundaries;
  using BoundaryList =
      typename detail::JoinBoundaries<detail::OwnBoundaries<D>, UserBoundaries>::type;
  using TimeIntegration = typename Picked::TimeIntegration;
  //! Where the particles live: OneProcess (all here), or a distributed domain (MpiDomain).
  using Domain = typename Picked::Domain;
  static constexpr bool distributed = Domain::distributed;
  using Evaluator = RateEvaluator<D, K, I, E, Search, BoundaryList, EffectList>;
  //! The particles: Particles<D>, or ParticlesWith<D, ...> when a policy declares fields.
  using ParticleStore = typename detail::ParticleStoreOf<D, I, E, EffectList, BoundaryList>::type;
  //! Whether a declared field is integrated in time (EvolvedField: a solid's stress).
  static constexpr bool evolves_fields = detail::evolves_fields<ParticleStore>();

  //! A new run: validates the inputs, sets h, builds the neighbour search and sorts the
  //! particles into its cell order.
  Solver(Particles<D> particles, std::vector<E> materials, I interaction = {},
         SolverSettings settings = {}, EffectList effects = {}, UserBoundaries boundaries = {},
         Domain domain = {})
      : Solver(ParticleStore(std::move(particles)), std::move(materials), interaction, settings,
               std::move(effects), std::move(boundaries), std::move(domain), 0) {
    start_run();
  }

  //! Resumes a run from a saved state (a checkpoint, io/checkpoint.hpp): `particles` in the
  //! memory order they were saved in and `state` as state() returned it. Nothing is re-sorted
  //! or re-initialised, so with the same materials, interaction, settings, effects and
  //! boundaries the next steps are bit for bit those of the run that was saved. Throws
  //! std::invalid_argument naming a field of inconsistent size, a bad material index or a
  //! next_order that is no permutation. (With declared fields, `particles` carries them.) One
  //! process (a distributed run restarts with the constructor below).
  Solver(ParticleStore particles, std::vector<E> materials, I interaction, SolverSettings settings,
         SolverState<D> state, EffectList effects = {},
         UserBoundaries boundaries = {}) requires(!distributed)
      : Solver(std::move(particles), std::move(materials), interaction, settings,
               std::move(effects), std::move(boundaries), Domain{}, 0) {
    restore(std::move(state));
  }

  //! Resumes a distributed run from a saved state of every particle (a checkpoint, which
  //! write_distributed_checkpoint or a one-process run wrote; the same on every rank): each rank
  //! keeps its share of the particles and of a saved evaluation, at any rank count. In the
  //! reproducible mode the next steps are bit for bit those of the run that was saved, whatever
  //! the rank counts of either; on one rank, a checkpoint that one process or one rank wrote
  //! continues as one process would. Throws as the restoring constructor above.
  Solver(ParticleStore particles, std::vector<E> materials, I interaction, SolverSettings settings,
         SolverState<D> state, EffectList effects, UserBoundaries boundaries,
         Domain domain) requires(distributed)
      : Solver(std::move(particles), std::move(materials), interaction, settings,
               std::move(effects), std::move(boundaries), std::move(domain), 0) {
    if constexpr (distributed) {  // (clang 14 compiles it in an explicit instantiation too)
      const std::size_t n = particles_.size();
      detail::require(state.next_order.size() == n, "Solver (restore)", "state.next_order.size()",
                      "== particles.x.size() = " + std::to_string(n), state.next_order.size());
      if (state.has_rates()) {  // (sizes checked here: restore() sees this rank's share only)
        for (const std::size_t size :
             {state.rates.drho.size(), state.rates.dv.size(), state.rates.de.size(),
              state.signal.size(), state.pressure.size(), state.sound_speed.size()}) {
          detail::require(size == n, "Solver (restore)", "state.rates and the saved evaluation",
                          "one entry a particle (" + std::to_string(n) + ")", size);
        }
        domain_.distribute(particles_, state.rates.drho, state.rates.dv, state.rates.de,
                           state.signal, state.pressure, state.sound_speed);
      } else {
        domain_.distribute(particles_);
      }
      if (domain_.ranks() > 1) {  // the memory order the share arrived in
        state.next_order.resize(particles_.size());
        std::iota(state.next_order.begin(), state.next_order.end(), 0u);
      }  // (one rank keeps every particle in the file's order, and the order saved with it)
      restore(std::move(state));
    }
  }

  //! Current particles (in the solver's memory order; `id` gives the creation order).
  const ParticleStore& particles() const { return particles_; }
  //! Mutable access for set-up between steps (the caller keeps the state consistent); it
  //! resets the integrator, whose next step then evaluates the rates afresh.
  ParticleStore& modify_particles() {
    integrator_.reset();
    return particles_;
  }
  //! Tells the integrator that the state changed from outside (odeint's reset()).
  void reset() { integrator_.reset(); }
  double time() const { return time_; }
  std::size_t steps() const { return steps_; }
  const TimeStepInfo& last_step() const { return last_step_; }
  const SolverSettings& settings() const { return settings_; }
  const std::vector<E>& materials() const { return materials_; }
  const I& interaction() const { return evaluator_.interaction(); }
  const EffectList& effects() const { return evaluator_.effects(); }
  const BoundaryList& boundaries() const { return evaluator_.boundaries(); }
  const TimeIntegration& integrator() const { return integrator_; }
  //! The spatial operator, as the last evaluation left it.
  const Evaluator& evaluator() const { return evaluator_; }
  //! The domain: with a distributed one, particles() are this rank's share.
  const Domain& domain() const { return domain_; }

  //! Everything beyond particles, materials, interaction, settings, effects and boundaries that
  //! the next step depends on; with them it restores the run (the restoring constructor).
  SolverState<D> state() const {
    SolverState<D> s;
    s.time = time_;
    s.steps = steps_;
    s.last_step = last_step_;
    s.first_dt = first_dt_;
    s.initial_budget = initial_budget_;
    s.next_order = next_order();
    if (integrator_.holds_evaluation()) {
      s.rates = evaluator_.rates();
      s.signal = evaluator_.signal();
      s.pressure = evaluator_.pressure();
      s.sound_speed = evaluator_.sound_speed();
    }
    return s;
  }

  //! After a SimulationFault from a bad field: the state at the start of the failing step (the
  //! last one that passed the checks; h recomputed from it by the smoothing rule), while
  //! particles() keeps the faulty state. Otherwise (no fault, or a time-step fault, which
  //! changes nothing) a copy of particles(). Built on demand from the step's saved start.
  Particles<D> last_good_particles() const {
    if (!state_fault_) return particles_;
    Particles<D> p = particles_;  // (the core fields: what a fault's last good state holds)
    p.x = start_.x;
    p.v = start_.v;
    p.rho = start_.rho;
    p.e = start_.e;
    for (std::size_t i = 0; i < p.size(); ++i) {
      p.h[i] = evaluator_.smoothing_length(D::volume(p.m[i], p.rho[i], p.x[i]));
    }
    return p;
  }

  //! Pressure of every particle of `p` from the solver's materials (p.material indexes them), as
  //! pressure(i) gives it: of a store of this solver's kind (its particles, or every rank's
  //! gathered) with each particle's damage where the materials can fail (a failed particle
  //! carries no tension); of plain Particles<D> (a last good state) from ρ and e alone. (A
  //! template, which an explicit instantiation of the Solver compiles only where it is called.)
  template <std::derived_from<Particles<D>> P>
  std::vector<double> pressures(const P& p) const {
    std::vector<double> out(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) out[i] = state_in(p, i).pressure;
    return out;
  }

  //! Totals now (the effects' energy included) and at construction.
  Budget<D> budget() const {
    if constexpr (distributed) {  // every rank's particles, in the order of ids (collective)
      return domain_.budget(particles_, evaluator_.effects().energy(particles_));
    } else {
      Budget<D> b = budget_of(particles_);
      b.effects = evaluator_.effects().energy(particles_);
      return b;
    }
  }
  const Budget<D>& initial_budget() const { return initial_budget_; }

  //! Bytes the solver keeps between steps: particle fields, the evaluator's arrays and search,
  //! and the step's saved start (vector capacities).
  std::size_t memory_bytes() const {
    std::size_t total = evaluator_.memory_bytes();
    particles_.for_each_field(
        [&](const char*, const auto& f) { total += detail::capacity_bytes(f); });
    for (const auto* f : {&start_.x, &start_.v}) total += detail::capacity_bytes(*f);
    for (const auto* f : {&start_.rho, &start_.e}) total += detail::capacity_bytes(*f);
    if constexpr (evolves_fields) {  // a solid's start of step keeps its declared fields too
      start_.fields.for_each_field(
          [&](const char*, const auto& f) { total += detail::capacity_bytes(f); });
    }
    return total;
  }

  //! The neighbour search, as the last rate evaluation built it.
  const Search& search() const { return evaluator_.search(); }
  //! Directed neighbour pairs (i, j) of the last rate evaluation.
  std::size_t pair_count() const { return evaluator_.pair_count(); }
  //! Pressure of particle i from its material's EOS.
  double pressure(std::size_t i) const { return state_in(particles_, i).pressure; }
  //! Sound speed of particle i from its material's EOS.
  double sound_speed(std::size_t i) const { return state_in(particles_, i).sound_speed; }

  //! The kernel-corrected ∇p and the symmetric part ½(∇v + ∇vᵀ) of the kernel-corrected ∇v
  //! ((∇v)_ab = ∂v_a/∂x_b; the strain rate, all that the reconstruction reads) of particle i, as
  //! the last rate evaluation computed them (interactions with a gradient pass only).
  const Vector& pressure_gradient(std::size_t i) const requires(I::needs_gradients) {
    return evaluator_.pressure_gradients().at(i);
  }
  Matrix strain_rate(std::size_t i) const requires(I::needs_gradients) {
    return detail::unpack<D::dims>(evaluator_.strain_rates().at(i));
  }

  //! Semi-discrete rates of the current state (also fills the stable time step).
  const Rates<D>& evaluate_rates() {
    evaluate();
    integrator_.adopt_evaluation(particles_);
    return evaluator_.rates();
  }

  //! The rates on the neighbour lists and smoothing lengths of the last evaluate_rates(): the
  //! EOS and pair passes alone, without the neighbour build. Valid only while no particle has
  //! moved or been re-sorted since (so not straight after construction or a step, which move or
  //! re-sort them after their last build); for benchmarks of the pair pass
  //! (bench/bench_pair_loops.cpp, which calls evaluate_rates() first).
  const Rates<D>& evaluate_rates_on_last_neighbours();

  //! One step of at most dt_max (the integrator's stages); returns what bounded it. Throws
  //! SimulationFault when the time step is not positive and finite or collapses below
  //! min_dt_fraction of the first (nothing changed), or when a stage leaves a non-finite x, v,
  //! ρ or e or a ρ ≤ 0 (then particles() is that faulty state, time() and steps() count the
  //! step, and last_good_particles() is the state before it).
  TimeStepInfo step(double dt_max = std::numeric_limits<double>::infinity());

  //! Steps until exactly t_end (the last step is shortened to land on it); calls
  //! on_step(solver, info) after each step when given.
  template <class OnStep>
  void run_until(double t_end, OnStep&& on_step) {
    detail::require(std::isfinite(t_end) && t_end >= time_, "Solver::run_until", "t_end",
                    ">= the current time " + detail::to_text(time_), t_end);
    while (time_ < t_end) {
      const TimeStepInfo info = step(t_end - time_);
      if (info.limit == TimeStepLimit::end_time || time_ >= t_end) time_ = t_end;
      on_step(*this, info);
    }
  }
  void run_until(double t_end) {
    run_until(t_end, [](const Solver&, const TimeStepInfo&) {});
  }

 private:
  //! The state at the start of a step, y^n (with the declared fields, when some are evolved).
  struct StepStart {
    std::vector<Vector> x, v;
    std::vector<double> rho, e;
    [[no_unique_address]] detail::EvolvedStart<ParticleStore> fields;
  };

  //! What an integrator drives (the TimeIntegrator concept's `c`).
  struct Stepping {
    Solver& s;
    ParticleStore& particles() { return s.particles_; }
    const Rates<D>& rates() const { return s.evaluator_.rates(); }
    void evaluate() { s.evaluate(); }
    const StepStart& start() const { return s.start_; }
    //! Particle i's evolved fields (EvolvedField) at one stage, y = w0 y^n + w1 (y + dt f), as
    //! the stage combines x, v, ρ and e; integrators call it in their stages' update(i).
    //! Compiled out where no field is evolved.
    void evolve([[maybe_unused]] std::size_t i, [[maybe_unused]] double start_weight,
                [[maybe_unused]] double stage_weight, [[maybe_unused]] double dt) {
      if constexpr (evolves_fields) {
        s.particles_.fields.evolve(s.start_.fields, i, start_weight, stage_weight, dt);
      }
    }
    //! update(i) for every particle, the plastic correction of a solid's stress, the
    //! after-stage actions, the state check (a min-reduction of the lowest bad index: the same
    //! for any thread count).
    template <class F>
    void stage(int number, F&& update) {
      ParticleStore& p = s.particles_;
      const BoundaryList& boundaries = s.evaluator_.boundaries();
      const EffectList& effects = s.evaluator_.effects();
      const std::size_t n = p.size();
      std::size_t bad = n;
      HVSPH_PARALLEL_FOR_MIN(bad)
      for (std::size_t i = 0; i < n; ++i) {
        update(i);
        if constexpr (Evaluator::has_strength || Evaluator::has_failure) s.apply_material_limits(i);
        if constexpr (Evaluator::holds_density_floor) {
          p.rho[i] = std::max(p.rho[i], s.evaluator_.density_floor(p, i));
        }
        boundaries.after_stage(p, i);
        effects.after_stage(p, i);
        if (!detail::valid_particle(p, i)) bad = std::min(bad, i);
      }
      s.collectively(true, [&] {
        if (bad < n) {
          s.count_step();
          s.state_fault(bad, number);
        }
      });
    }
  };
  static_assert(
      TimeIntegrator<TimeIntegration, Stepping>,
      "a Solver's integrator option must model TimeIntegrator (integrator/integrator.hpp)");

  //! The common part of both constructors: settings, effects and inputs checked.
  Solver(ParticleStore particles, std::vector<E> materials, I interaction, SolverSettings settings,
         EffectList effects, UserBoundaries boundaries, Domain domain, int)
      : domain_(std::move(domain)),
        particles_(std::move(particles)),
        materials_(std::move(materials)),
        settings_(settings),
        evaluator_(interaction, settings.eta, detail::join_boundaries<D>(std::move(boundaries)),
                   std::move(effects)),
        integrator_(detail::make_integrator<TimeIntegration>(settings.integrator)) {
    settings_.validate();
    evaluator_.effects().validate();
    evaluator_.boundaries().for_each([](const auto& b) {
      if constexpr (requires { b.validate(); }) b.validate();
    });
    detail::check_solver_inputs<D>(particles_, materials_.size());
    particles_.shrink_to_fit();  // a reorder permutes in place: no room left from the adds
  }

  void restore(SolverState<D> state);
  //! Runs `may_throw`, and on a distributed domain stops every rank when one throws a
  //! SimulationFault: that rank's fault is rethrown there, and the others throw one with its
  //! message and particle (a fault `in_stage` counts the step and keeps its start as the last good
  //! state, as on the rank that found it). One process: may_throw() alone.
  template <class F>
  void collectively(bool in_stage, F&& may_throw);
  //! Distributed: moves the particles between ranks at a step's start when they are unbalanced.
  void rebalance();
  //! Distributed: how far each particle reaches, support·h (the halo's criterion,
  //! MpiDomain::attach_halo); with strength twice the widest reach of any particle, for all.
  std::vector<double> halo_reach() const;
  // start_run and evaluate, like step and evaluate_rates_on_last_neighbours above, run the
  // evaluator and are defined out of the class (detail/solver_steps.hpp), not inline: a build
  // that compiles a Solver once (an explicit instantiation, HVSPH_COMPILED_SCHEME_RUNS) does not
  // compile them again where it is used.
  void start_run();  //!< the new run's neighbour build and cell order (first constructor)
  void evaluate();
  //! What a solid's material does to particle i after a stage (docs/physics.md §8): the failure
  //! model's criterion, which fails it for good (no deviator after), else the strength model's
  //! plastic correction of its deviatoric stress and the plastic strain it adds (eq. S3). A
  //! held particle keeps its state.
  void apply_material_limits(std::size_t i) requires(Evaluator::has_strength ||
                                                     Evaluator::has_failure) {
    if (particles_.held[i]) return;
    const E& material = materials_[particles_.material[i]];
    if constexpr (Evaluator::has_failure) {
      auto& damage = particles_.fields.template get<Damage>()[i];
      if (!damage && material.failure.fails(material.eos, particles_.rho[i], particles_.e[i])) {
        damage = 1;
      }
      if (damage) {
        if constexpr (Evaluator::has_strength) {
          particles_.fields.template get<DeviatoricStress>()[i] = {};
        }
        return;
      }
    }
    if constexpr (Evaluator::has_strength) {
      auto& stress = particles_.fields.template get<DeviatoricStress>()[i];
      auto& plastic_strain = particles_.fields.template get<PlasticStrain>()[i];
      MaterialPoint point{particles_.rho[i], particles_.e[i], plastic_strain};
      if constexpr (detail::has_field<ParticleStore, EquivalentStrainRate>()) {
        point.strain_rate = particles_.fields.template get<EquivalentStrainRate>()[i];
      }
      const PlasticReturn r = material.strength.plastic_correction(material.eos, stress, point);
      stress = r.stress;
      plastic_strain += r.plastic_strain;
      if constexpr (weakens_stress<decltype(material.failure)>) {  // eq. S17: failed at D = 1
        auto& cube_root = particles_.fields.template get<TensileDamage>()[i];
        if (cube_root >= 1.0) {
          cube_root = 1.0;
          particles_.fields.template get<Damage>()[i] = 1;
          stress = {};
        }
      }
      if constexpr (accumulates_damage<decltype(material.failure)>) {  // eq. S15
        auto& accumulated = particles_.fields.template get<DuctileDamage>()[i];
        accumulated += material.failure.damage_increment(
            material.eos, point, std::sqrt(3.0 * second_invariant(stress)), r.plastic_strain);
        if (accumulated >= 1.0) {
          particles_.fields.template get<Damage>()[i] = 1;
          stress = {};
        }
      }
    }
  }
  //! The EOS state of particle i of `p`: with its damage where `p` is a store of this solver's
  //! kind and the materials can fail (a failed particle carries no tension).
  template <class P>
  EosState state_in(const P& p, std::size_t i) const {
    const E& material = materials_.at(p.material[i]);
    if constexpr (Evaluator::has_failure && std::is_same_v<P, ParticleStore>) {
      return material.state_of(p, i);
    } else {
      return material.state(p.rho[i], p.e[i]);
    }
  }
  void count_step() {
    time_ = step_.t0 + step_.info.dt;
    ++steps_;
    previous_step_ = last_step_;
    last_step_ = step_.info;
  }

  //! Puts the particles in the cell order of the last neighbour build (one step old at most: good
  //! enough for memory locality); the next rate evaluation rebuilds the search anyway. A saved
  //! evaluation that the integrator starts from moves with its particles.
  void reorder() {
    std::vector<std::uint32_t> filtered;
    std::span<const std::uint32_t> order;
    if constexpr (Evaluator::has_ghosts || distributed) {  // without the ghosts or the halo
      filtered = next_order();
      order = filtered;
    } else {
      order = pending_order_.empty() ? search().cell_order()
                                     : std::span<const std::uint32_t>(pending_order_);
    }
    const bool keep_evaluation = integrator_.holds_evaluation();
    particles_.permute(order);
    if (keep_evaluation) {
      evaluator_.permute_evaluation(order);
      integrator_.adopt_evaluation(particles_);
    }
  }

  //! The permutation reorder() applies: the real particles in the cell order of the last
  //! neighbour build (a restored solver: the saved one until its first build).
  std::vector<std::uint32_t> next_order() const {
    if (!pending_order_.empty()) return pending_order_;
    return evaluator_.cell_order_of_particles(particles_.size());
  }

  TimeStepInfo stable_step() const;
  static std::string describe(const TimeStepInfo& s);
  SimulationFault time_step_fault(std::size_t i, const char* field, double value,
                                  const std::string& what_went_wrong) const;
  [[noreturn]] void state_fault(std::size_t bad, int stage);

  [[no_unique_address]] Domain domain_;
  ParticleStore particles_;
  std::vector<E> materials_;
  SolverSettings settings_;
  Evaluator evaluator_;
  TimeIntegration integrator_;
  double time_ = 0.0;
  std::size_t steps_ = 0;
  TimeStepInfo last_step_{};
  Budget<D> initial_budget_{};
  StepStart start_;
  struct {
    TimeStepInfo info;
    double t0 = 0.0;
  } step_;                        //!< the step under way
  double first_dt_ = 0.0;         //!< stable time step of the first step (min_dt_fraction)
  TimeStepInfo previous_step_{};  //!< the step before last_step_ (fault messages)
  bool state_fault_ = false;      //!< the last step left a bad field; start_ holds its start
  std::vector<std::uint32_t> pending_order_;  //!< a restored next_order, until the next build
};

}  // namespace hvsph

#include "hvsph/detail/solver_steps.hpp"

// The project's own build: its shared Solvers compiled once (detail/compiled_solvers.hpp).
#if defined(HVSPH_COMPILED_SCHEME_RUNS) || defined(HVSPH_COMPILED_RUN_SOLVERS)
#include "hvsph/detail/compiled_solvers.hpp"
#endif

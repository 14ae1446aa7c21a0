#pragma once
#include <cstddef>
#include <tuple>
#include <utility>

#include "hvsph/concepts.hpp"
#include "hvsph/evaluation/rates.hpp"
#include "hvsph/particles.hpp"
#include "hvsph/time_step.hpp"

namespace hvsph {

//! An effect: a physics a scene adds to the hydrodynamics (after LLNL Spheral's physics
//! packages, at compile time): a small value type with a `name()` and any of the hooks below.
//! The solver calls each hook an effect has; one it lacks costs nothing.
//!
//! | expression | when | what it does |
//! |---|---|---|
//! | `f.add_rates(particles, rates)` | after the pair pass, before the boundaries' constraints |
//! adds the effect's rates | | `f.time_step(particles, rates)` → TimeStepVote | each step | votes
//! on dt (Solver names the effect when it limits) | | `f.after_stage(particles, i)` | after each
//! integrator stage, per particle | acts on the state | | `f.energy(particles)` → double | budgets
//! | energy the effect holds (e.g. a potential), part of Budget::total_energy() | | `f.validate()`
//! | at construction | throws naming a bad parameter | | `F::fields` | the solver type | a
//! FieldList of per-particle fields it needs (fields.hpp): the solver's particles then carry them,
//! re-sorted, checkpointed and written to VTK with the rest; its hooks reach them as
//! `p.fields.template get<Tag>()` (hooks as templates on the particle type P) |
template <class F, class D>
concept Effect = Dimension<D> && requires(const F& f) {
  { f.name() } -> std::convertible_to<const char*>;
};

//! The effects a solver adds, applied in the order listed; `Effects<>` adds none.
template <class... F>
struct Effects {
  std::tuple<F...> list;

  static constexpr std::size_t count = sizeof...(F);

  //! Calls f(effect) for each effect, in order.
  template <class G>
  void for_each(G&& g) const {
    std::apply([&](const auto&... f) { (g(f), ...); }, list);
  }

  void validate() const {
    for_each([](const auto& f) {
      if constexpr (requires { f.validate(); }) f.validate();
    });
  }

  template <class P, class R>
  void add_rates(const P& p, R& r) const {
    for_each([&](const auto& f) {
      if constexpr (requires { f.add_rates(p, r); }) f.add_rates(p, r);
    });
  }

  template <class P>
  void after_stage(P& p, std::size_t i) const {
    for_each([&](const auto& f) {
      if constexpr (requires { f.after_stage(p, i); }) f.after_stage(p, i);
    });
  }

  //! Energy the effects hold (0 when none holds any).
  template <class P>
  double energy(const P& p) const {
    double sum = 0.0;
    for_each([&](const auto& f) {
      if constexpr (requires { f.energy(p); }) sum += f.energy(p);
    });
    return sum;
  }

  //! The smallest of the effects' time-step votes and the name of the effect that cast it
  //! (nullptr when no effect votes).
  template <class P, class R>
  std::pair<TimeStepVote, const char*> time_step(const P& p, const R& r) const {
    TimeStepVote best;
    const char* name = nullptr;
    for_each([&](const auto& f) {
      if constexpr (requires { f.time_step(p, r); }) {
        const TimeStepVote vote = f.time_step(p, r);
        if (vote.dt < best.dt) {
          best = vote;
          name = f.name();
        }
      }
    });
    return {best, name};
  }
};

}  // namespace hvsph

#pragma once
#include <cstddef>
#include <tuple>
#include <utility>

#include "hvsph/concepts.hpp"
#include "hvsph/evaluation/rates.hpp"
#include "hvsph/particles.hpp"

namespace hvsph {

//! A boundary: a small value type with `static constexpr bool mirrors` and any of the hooks
//! below; the solver calls each hook a boundary has and compiles the others out.
//!
//! | expression | when | what it does |
//! |---|---|---|
//! | `b.distance(x)`, `b.reflect_point(x)`, `b.reflect_vector(v)` | `mirrors` | the distance of x
//! from the mirror and the images of a point and a vector in it: the evaluator then keeps a ghost
//! image of each particle near the mirror before each neighbour build | | `b.after_stage(particles,
//! i)` | after each integrator stage, per particle | e.g. reflects a particle that crossed the
//! mirror | | `b.constrain_rates(particles, rates)` | after the pair pass and the effects | e.g.
//! zero rates of held particles | | `b.advances(particles, i)` | the time-step votes | false:
//! particle i does not vote |
template <class B, class D>
concept Boundary = Dimension<D> && requires {
  { B::mirrors } -> std::convertible_to<bool>;
} &&(!B::mirrors || requires(const B& b, const typename D::Vector& x) {
  { b.distance(x) } -> std::convertible_to<double>;
  { b.reflect_point(x) } -> std::convertible_to<typename D::Vector>;
  { b.reflect_vector(x) } -> std::convertible_to<typename D::Vector>;
});

//! The boundaries of a solver, applied in the order listed (a solver's own come first: the
//! axis mirror of RZ and the held layers).
template <class... B>
struct Boundaries {
  std::tuple<B...> list;

  //! How many of them keep mirror ghosts.
  static constexpr std::size_t mirror_count = (std::size_t{B::mirrors} + ... + std::size_t{0});

  //! Calls f(b) for each boundary, in order.
  template <class F>
  void for_each(F&& f) const {
    std::apply([&](const auto&... b) { (f(b), ...); }, list);
  }

  //! The boundaries' after-stage actions on particle i.
  template <class P>
  void after_stage(P& p, std::size_t i) const {
    for_each([&](const auto& b) {
      if constexpr (requires { b.after_stage(p, i); }) b.after_stage(p, i);
    });
  }

  //! The boundaries' constraints on the rates of an evaluation.
  template <class P, class R>
  void constrain_rates(const P& p, R& r) const {
    for_each([&](const auto& b) {
      if constexpr (requires { b.constrain_rates(p, r); }) b.constrain_rates(p, r);
    });
  }

  //! Whether particle i takes part in the time-step votes (no boundary holds it).
  template <class P>
  bool advances(const P& p, std::size_t i) const {
    bool yes = true;
    for_each([&](const auto& b) {
      if constexpr (requires { b.advances(p, i); }) yes = yes && b.advances(p, i);
    });
    return yes;
  }
};

namespace detail {
template <class A, class B>
struct JoinBoundaries;
template <class... A, class... B>
struct JoinBoundaries<Boundaries<A...>, Boundaries<B...>> {
  using type = Boundaries<A..., B...>;
  static type join(Boundaries<A...> a, Boundaries<B...> b) {
    return {std::tuple_cat(std::move(a.list), std::move(b.list))};
  }
};
}  // namespace detail

}  // namespace hvsph

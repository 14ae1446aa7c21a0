#pragma once
#include <type_traits>
#include <utility>

#include "hvsph/boundary/axis_mirror.hpp"
#include "hvsph/boundary/boundary.hpp"
#include "hvsph/boundary/held_layers.hpp"
#include "hvsph/concepts.hpp"
#include "hvsph/effects/effect.hpp"
#include "hvsph/integrator/by_name.hpp"
#include "hvsph/neighbour/cell_list.hpp"

namespace hvsph::detail {

template <class T>
struct IsEffects : std::false_type {};
template <class... F>
struct IsEffects<Effects<F...>> : std::true_type {};
template <class T>
struct IsBoundaries : std::false_type {};
template <class... B>
struct IsBoundaries<Boundaries<B...>> : std::true_type {};
//! An integrator option: a type with the members every TimeIntegrator has that need no context.
template <class T>
concept IntegratorOption = requires(T t, const T& ct) {
  ct.name();
  t.reset();
  ct.holds_evaluation();
};

//! The first of Options that `Is` accepts, else Default.
template <template <class> class Is, class Default, class... Options>
struct FirstOption {
  using type = Default;
};
template <template <class> class Is, class Default, class O, class... Rest>
struct FirstOption<Is, Default, O, Rest...> {
  using type =
      std::conditional_t<Is<O>::value, O, typename FirstOption<Is, Default, Rest...>::type>;
};

//! A Solver's Options sorted by kind: a NeighbourSearch, Effects<...>, Boundaries<...> and a
//! TimeIntegrator, each at most once, in any order; what is not given takes its default.
template <Dimension D, class... Options>
struct SolverOptions {
  template <class T>
  struct IsSearch : std::bool_constant<NeighbourSearch<T, D>> {};
  template <class T>
  struct IsIntegrator : std::bool_constant<IntegratorOption<T>> {};

  using Search = typename FirstOption<IsSearch, CellList<D>, Options...>::type;
  using EffectList = typename FirstOption<IsEffects, Effects<>, Options...>::type;
  using UserBoundaries = typename FirstOption<IsBoundaries, Boundaries<>, Options...>::type;
  using TimeIntegration = typename FirstOption<IsIntegrator, IntegratorByName, Options...>::type;

  static_assert(((IsSearch<Options>::value + IsEffects<Options>::value +
                      IsBoundaries<Options>::value + IsIntegrator<Options>::value ==
                  1) &&
                 ...),
                "each Solver option is one NeighbourSearch, Effects<...>, Boundaries<...> or "
                "TimeIntegrator");
  static_assert((IsSearch<Options>::value + ... + 0) <= 1 &&
                    (IsEffects<Options>::value + ... + 0) <= 1 &&
                    (IsBoundaries<Options>::value + ... + 0) <= 1 &&
                    (IsIntegrator<Options>::value + ... + 0) <= 1,
                "a Solver takes each kind of option at most once");
};

//! The boundaries every solver of geometry D has: the axis mirror (geometries with an axis)
//! and the held layers.
template <Dimension D>
struct OwnBoundariesOf {
  using type = Boundaries<HeldLayers>;
};
template <Dimension D>
requires D::has_axis struct OwnBoundariesOf<D> {
  using type = Boundaries<AxisMirror<D>, HeldLayers>;
};
template <Dimension D>
using OwnBoundaries = typename OwnBoundariesOf<D>::type;

//! A solver's own boundaries followed by the user's.
template <Dimension D, class User>
typename JoinBoundaries<OwnBoundaries<D>, User>::type join_boundaries(User user) {
  return JoinBoundaries<OwnBoundaries<D>, User>::join(OwnBoundaries<D>{}, std::move(user));
}

//! The integrator: the one named (IntegratorByName) or a type of the user's, default-made.
template <class T>
T make_integrator(Integrator named) {
  if constexpr (std::is_constructible_v<T, Integrator>)
    return T(named);
  else
    return T{};
}

}  // namespace hvsph::detail

#pragma once
#include <type_traits>
#include <utility>

#include "hvsph/boundary/axis_mirror.hpp"
#include "hvsph/boundary/boundary.hpp"
#include "hvsph/boundary/held_layers.hpp"
#include "hvsph/concepts.hpp"
#include "hvsph/domain/one_process.hpp"
#include "hvsph/effects/effect.hpp"
#include "hvsph/integrator/by_name.hpp"
#include "hvsph/neighbour/anchored_lists.hpp"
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

//! Whether domain T sums in an order anchored to the particles (MpiDomain's reproducible mode).
template <class T>
constexpr bool reproducible_domain() {
  if constexpr (requires { T::reproducible; })
    return T::reproducible;
  else
    return false;
}

//! A Solver's Options sorted by kind: a NeighbourSearch, Effects<...>, Boundaries<...>, a
//! TimeIntegrator and a domain, each at most once, in any order; what is not given takes its
//! default.
template <Dimension D, class... Options>
struct SolverOptions {
  template <class T>
  struct IsSearch : std::bool_constant<NeighbourSearch<T, D>> {};
  template <class T>
  struct IsIntegrator : std::bool_constant<IntegratorOption<T>> {};

  using EffectList = typename FirstOption<IsEffects, Effects<>, Options...>::type;
  using UserBoundaries = typename FirstOption<IsBoundaries, Boundaries<>, Options...>::type;
  using TimeIntegration = typename FirstOption<IsIntegrator, IntegratorByName, Options...>::type;
  template <class T>
  struct IsDomain : std::bool_constant<DomainOption<T>> {};
  using Domain = typename FirstOption<IsDomain, OneProcess, Options...>::type;
  //! The search: CellList, or on a reproducible domain the same lists in anchored order.
  using Search = typename FirstOption<
      IsSearch, std::conditional_t<reproducible_domain<Domain>(), AnchoredLists<D>, CellList<D>>,
      Options...>::type;
  static_assert(!reproducible_domain<Domain>() || anchored_order<Search>(),
                "a reproducible domain needs a search in anchored order (AnchoredLists)");

  static_assert(((IsSearch<Options>::value + IsEffects<Options>::value +
                      IsBoundaries<Options>::value + IsIntegrator<Options>::value +
                      IsDomain<Options>::value ==
                  1) &&
                 ...),
                "each Solver option is one NeighbourSearch, Effects<...>, Boundaries<...>, "
                "TimeIntegrator or domain (OneProcess, MpiDomain)");
  static_assert((IsSearch<Options>::value + ... + 0) <= 1 &&
                    (IsEffects<Options>::value + ... + 0) <= 1 &&
                    (IsBoundaries<Options>::value + ... + 0) <= 1 &&
                    (IsIntegrator<Options>::value + ... + 0) <= 1 &&
                    (IsDomain<Options>::value + ... + 0) <= 1,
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

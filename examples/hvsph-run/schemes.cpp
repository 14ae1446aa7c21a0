// The dispatch table of hvsph-run (schemes.hpp).
#include "schemes.hpp"

#include <hvsph/detail/compiled_solvers.hpp>

#include <algorithm>
#include <string>
#include <type_traits>
#include <vector>

// hvsph-run's solvers are compiled once, in hvsph_run_solvers, from the lists RUN_* of
// hvsph/detail/compiled_solvers.hpp: the table below and those lists name the same 28 types. A
// scheme added to one list and not the other would compile its solver twice (or one that nothing
// runs), so the two are checked to hold the same types.
namespace hvsph::detail {
template <class... S>
struct SolverList {
  template <class T>
  static constexpr bool holds = (std::is_same_v<T, S> || ...);
  static constexpr std::size_t size = sizeof...(S);
};
#define HVSPH_LISTED(...) __VA_ARGS__,
using RunSolverList =
    SolverList<HVSPH_COMPILED_SOLVERS_RUN_1D(HVSPH_LISTED) HVSPH_COMPILED_SOLVERS_RUN_2D(
        HVSPH_LISTED) HVSPH_COMPILED_SOLVERS_RUN_RZ(HVSPH_LISTED)
                   HVSPH_COMPILED_SOLVERS_RUN_3D(HVSPH_LISTED) void>;
#undef HVSPH_LISTED
}  // namespace hvsph::detail

#define HVSPH_RUNNER_COMPILED_ONCE(D, I, E, dimension, eos)                                       \
  static_assert(hvsph::detail::RunSolverList::holds<hvsph::Solver<D, hvsph::CubicBSpline, I, E>>, \
                "hvsph-run's scheme " dimension " " #I " " eos                                    \
                " is not in HVSPH_COMPILED_SOLVERS_RUN_* (hvsph/detail/compiled_solvers.hpp)");
#define HVSPH_RUNNER_COUNT(D, I, E, dimension, eos) +1
HVSPH_RUNNER_SCHEMES_1D(HVSPH_RUNNER_COMPILED_ONCE)
HVSPH_RUNNER_SCHEMES_2D(HVSPH_RUNNER_COMPILED_ONCE)
HVSPH_RUNNER_SCHEMES_RZ(HVSPH_RUNNER_COMPILED_ONCE)
HVSPH_RUNNER_SCHEMES_3D(HVSPH_RUNNER_COMPILED_ONCE)
// (the list's last entry is its terminator, void)
static_assert(
    hvsph::detail::RunSolverList::size - 1 ==
        0 HVSPH_RUNNER_SCHEMES_1D(HVSPH_RUNNER_COUNT) HVSPH_RUNNER_SCHEMES_2D(HVSPH_RUNNER_COUNT)
            HVSPH_RUNNER_SCHEMES_RZ(HVSPH_RUNNER_COUNT) HVSPH_RUNNER_SCHEMES_3D(HVSPH_RUNNER_COUNT),
    "HVSPH_COMPILED_SOLVERS_RUN_* and hvsph-run's table hold different numbers of solvers");
#undef HVSPH_RUNNER_COMPILED_ONCE
#undef HVSPH_RUNNER_COUNT

namespace runner {

const std::vector<Scheme>& schemes() {
#define HVSPH_RUNNER_ENTRY(D, I, E, dimension, eos)      \
  Scheme{dimension,                                      \
         hvsph::interaction_name<I>(),                   \
         eos,                                            \
         "Solver<" #D ", CubicBSpline, " #I ", " #E ">", \
         &run_scene<D, I, E>,                            \
         runs_on_ranks<D>},
  static const std::vector<Scheme> table{
      HVSPH_RUNNER_SCHEMES_1D(HVSPH_RUNNER_ENTRY) HVSPH_RUNNER_SCHEMES_2D(HVSPH_RUNNER_ENTRY)
          HVSPH_RUNNER_SCHEMES_RZ(HVSPH_RUNNER_ENTRY) HVSPH_RUNNER_SCHEMES_3D(HVSPH_RUNNER_ENTRY)};
#undef HVSPH_RUNNER_ENTRY
  return table;
}

const Scheme& scheme_for(const Scene& s) {
  const std::string variant = s.scheme_name();
  const std::string model = s.material_model();
  std::vector<std::string> here, elsewhere;  // the schemes of this dimension and model; others'
  for (const Scheme& c : schemes()) {
    if (c.eos != model) continue;
    if (s.dimension != c.dimension) {
      if (std::ranges::find(elsewhere, c.dimension) == elsewhere.end()) {
        elsewhere.emplace_back(c.dimension);
      }
      continue;
    }
    if (variant == c.interaction) return c;
    here.emplace_back(c.interaction);
  }
  // Not compiled: the one key that would pick a compiled scheme, where there is one.
  std::string fix;
  if (here.empty()) {
    fix = "hvsph-run has no " + model + " scheme in " + s.dimension + "; it has " + model +
          (elsewhere.empty() ? " in no dimension" : " in " + detail::join(elsewhere));
  } else {
    fix = "for " + s.dimension + " " + model + " hvsph-run has " + detail::join(here) +
          ": set interaction.scheme to one of them";
    const auto compiled = [&](const std::string& name) {
      return std::ranges::find(here, name) != here.end();
    };
    if (s.interaction.contact_pressure != "bounded" && compiled(variant + "-nc")) {
      fix += " (or set interaction.contact_pressure to \"bounded\": " + variant + "-nc)";
    } else if (variant.ends_with("-nc") && compiled(s.interaction.scheme)) {
      fix += " (or set interaction.contact_pressure to \"acoustic\": " + s.interaction.scheme + ")";
    }
  }
  throw SceneError(std::vector<Issue>{
      {"interaction.scheme", "the combination " + s.dimension + " " + variant + " " + model +
                                 " is not compiled into hvsph-run; " + fix +
                                 " (hvsph-run --list-schemes lists every compiled one)"}});
}

}  // namespace runner

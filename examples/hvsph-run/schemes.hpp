#pragma once
// The compiled solver specialisations of hvsph-run: the small dispatch table at the edge of the
// program. A scene's dimension × interaction × equation of state picks one entry once; the run
// then has only that entry's types (a scene without heat flux runs hvsph::StandardNoHeatFlux,
// whose pair loop has no heat-flux term). The interaction's name is its name in the library's
// table (hvsph/interaction/named.hpp), as in every other program. Each entry is one Solver
// instantiation, compiled in schemes_<dimension>.cpp.
#include <string>
#include <type_traits>
#include <vector>

#include <hvsph/dimension/axisymmetric.hpp>
#include <hvsph/dimension/cartesian.hpp>
#include <hvsph/eos/ideal_gas.hpp>
#include <hvsph/eos/mie_gruneisen.hpp>
#include <hvsph/interaction/named.hpp>
#include <hvsph/material/solid.hpp>
#include <hvsph/material/steinberg_guinan.hpp>

#include "scene.hpp"

namespace runner {

struct RunOptions;

//! The solids with strength of hvsph-run (docs/physics.md §8), a material model of its own in the
//! lists below: Steinberg-Guinan, with the library's parameters or, for "von-mises", constant G
//! and Y (SteinbergGuinanParameters::perfectly_plastic: VonMises bit for bit), one type for both.
using ElasticPlastic = hvsph::Solid<hvsph::MieGruneisen, hvsph::SteinbergGuinan>;

//! Whether hvsph-run runs scenes of geometry D on several ranks: built with HVSPH_MPI, RZ and 3D
//! (the impacts that need them; RunSolver, run.hpp); 1D and 2D scenes run on one process.
template <class D>
inline constexpr bool runs_on_ranks =
#ifdef HVSPH_EXAMPLES_MPI
    std::is_same_v<D, hvsph::Axisymmetric> || std::is_same_v<D, hvsph::Space>;
#else
    false;
#endif

//! The runner's entry point for one specialisation (run.hpp).
template <class D, class I, class E>
int run_scene(const Scene& s, const RunOptions& o);

//! One compiled specialisation.
struct Scheme {
  const char* dimension;    //!< 1d, 2d, rz, 3d
  const char* interaction;  //!< the library's name (named.hpp), Scene::scheme_name()
  const char* eos;          //!< mie-gruneisen, mie-gruneisen+strength, ideal-gas
  const char* type;         //!< the C++ types, for --list-schemes
  int (*run)(const Scene&, const RunOptions&);
  bool on_ranks;  //!< whether it runs on several ranks under mpirun (runs_on_ranks)

  std::string name() const { return std::string(dimension) + " " + interaction + " " + eos; }
};

//! Every compiled specialisation. The instantiations are explicit, in schemes_1d.cpp,
//! schemes_2d.cpp, schemes_rz.cpp and schemes_3d.cpp (HVSPH_RUNNER_SCHEMES_* below).
const std::vector<Scheme>& schemes();

//! The entry for a scene; throws SceneError naming the combination, the schemes compiled for its
//! dimension and equation of state, and the key that picks one of them.
const Scheme& scheme_for(const Scene& s);

}  // namespace runner

// The lists of specialisations, X(dimension type, interaction type, EOS type, dimension, EOS),
// one per translation unit; schemes.cpp builds the table from the same lists, with the
// interaction's name from the library (hvsph::interaction_name<I>()).
#define HVSPH_RUNNER_SCHEMES_1D(X)                                              \
  X(hvsph::Line, hvsph::Standard<>, hvsph::IdealGas, "1d", "ideal-gas")         \
  X(hvsph::Line, hvsph::StandardNoHeatFlux, hvsph::IdealGas, "1d", "ideal-gas") \
  X(hvsph::Line, hvsph::Riemann, hvsph::IdealGas, "1d", "ideal-gas")            \
  X(hvsph::Line, hvsph::Riemann2, hvsph::IdealGas, "1d", "ideal-gas")           \
  X(hvsph::Line, hvsph::RiemannSum, hvsph::IdealGas, "1d", "ideal-gas")         \
  X(hvsph::Line, hvsph::Standard<>, hvsph::MieGruneisen, "1d", "mie-gruneisen") \
  X(hvsph::Line, hvsph::RiemannHybridCompression, hvsph::MieGruneisen, "1d", "mie-gruneisen")
#define HVSPH_RUNNER_SCHEMES_2D(X)                                                            \
  X(hvsph::Plane, hvsph::Standard<>, hvsph::IdealGas, "2d", "ideal-gas")                      \
  X(hvsph::Plane, hvsph::RiemannSum, hvsph::IdealGas, "2d", "ideal-gas")                      \
  X(hvsph::Plane, hvsph::Standard<>, hvsph::MieGruneisen, "2d", "mie-gruneisen")              \
  X(hvsph::Plane, hvsph::RiemannHybridNoCohesion, hvsph::MieGruneisen, "2d", "mie-gruneisen") \
  X(hvsph::Plane, hvsph::Standard<>, runner::ElasticPlastic, "2d", "mie-gruneisen+strength")
#define HVSPH_RUNNER_SCHEMES_RZ(X)                                                              \
  X(hvsph::Axisymmetric, hvsph::Standard<>, hvsph::IdealGas, "rz", "ideal-gas")                 \
  X(hvsph::Axisymmetric, hvsph::StandardNoHeatFlux, hvsph::IdealGas, "rz", "ideal-gas")         \
  X(hvsph::Axisymmetric, hvsph::Riemann, hvsph::IdealGas, "rz", "ideal-gas")                    \
  X(hvsph::Axisymmetric, hvsph::RiemannSum, hvsph::IdealGas, "rz", "ideal-gas")                 \
  X(hvsph::Axisymmetric, hvsph::Standard<>, hvsph::MieGruneisen, "rz", "mie-gruneisen")         \
  X(hvsph::Axisymmetric, hvsph::RiemannNoCohesion, hvsph::MieGruneisen, "rz", "mie-gruneisen")  \
  X(hvsph::Axisymmetric, hvsph::Riemann2NoCohesion, hvsph::MieGruneisen, "rz", "mie-gruneisen") \
  X(hvsph::Axisymmetric, hvsph::RiemannHybridNoCohesion, hvsph::MieGruneisen, "rz",             \
    "mie-gruneisen")                                                                            \
  X(hvsph::Axisymmetric, hvsph::Standard<>, runner::ElasticPlastic, "rz",                       \
    "mie-gruneisen+strength")                                                                   \
  X(hvsph::Axisymmetric, hvsph::RiemannHybridNoCohesion, runner::ElasticPlastic, "rz",          \
    "mie-gruneisen+strength")
#define HVSPH_RUNNER_SCHEMES_3D(X)                                                      \
  X(hvsph::Space, hvsph::Standard<>, hvsph::IdealGas, "3d", "ideal-gas")                \
  X(hvsph::Space, hvsph::Riemann, hvsph::IdealGas, "3d", "ideal-gas")                   \
  X(hvsph::Space, hvsph::Standard<>, hvsph::MieGruneisen, "3d", "mie-gruneisen")        \
  X(hvsph::Space, hvsph::RiemannNoCohesion, hvsph::MieGruneisen, "3d", "mie-gruneisen") \
  X(hvsph::Space, hvsph::RiemannSum, hvsph::IdealGas, "3d", "ideal-gas")                \
  X(hvsph::Space, hvsph::Standard<>, runner::ElasticPlastic, "3d", "mie-gruneisen+strength")

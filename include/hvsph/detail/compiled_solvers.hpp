#pragma once
// The Solver specialisations that two or more of the project's own translation units use
// (examples, tests, benchmarks, hvsph-run), declared here as explicitly instantiated elsewhere:
// the CMake targets hvsph_run_solvers and hvsph_scheme_runs (examples/scheme-runs/) compile each
// of them once and define HVSPH_COMPILED_RUN_SOLVERS and HVSPH_COMPILED_SCHEME_RUNS for the
// targets that link them; solver.hpp includes this file only then. A user's code never sees it and
// instantiates what it uses, as with any template. The list only saves compile time: a type left
// out is compiled where it is used.
#include "hvsph/dimension/axisymmetric.hpp"
#include "hvsph/dimension/cartesian.hpp"
#include "hvsph/eos/ideal_gas.hpp"
#include "hvsph/eos/mie_gruneisen.hpp"
#include "hvsph/interaction/named.hpp"
#include "hvsph/kernel/cubic_bspline.hpp"
#include "hvsph/material/artificial_stress.hpp"
#include "hvsph/material/solid.hpp"
#include "hvsph/material/steinberg_guinan.hpp"

// HVSPH_COMPILED_SOLVERS_<PART>(X) calls X(type) for each specialisation of one part (X takes
// the type as __VA_ARGS__, its commas included); each part is one translation unit,
// examples/scheme-runs/solvers_<part>.cpp. The parts RUN_* are hvsph-run's solvers, in a library
// of their own (hvsph_run_solvers, HVSPH_COMPILED_RUN_SOLVERS), which hvsph-run links without the
// others; the rest are the solvers of the studies and tests (hvsph_scheme_runs, which links
// hvsph_run_solvers too).
#define HVSPH_COMPILED_SOLVERS_RUN_1D(X)                                \
  X(Solver<Line, CubicBSpline, Riemann, IdealGas>)                      \
  X(Solver<Line, CubicBSpline, Riemann2, IdealGas>)                     \
  X(Solver<Line, CubicBSpline, RiemannSum, IdealGas>)                   \
  X(Solver<Line, CubicBSpline, Standard<>, IdealGas>)                   \
  X(Solver<Line, CubicBSpline, StandardNoHeatFlux, IdealGas>)           \
  X(Solver<Line, CubicBSpline, RiemannHybridCompression, MieGruneisen>) \
  X(Solver<Line, CubicBSpline, Standard<>, MieGruneisen>)

#define HVSPH_COMPILED_SOLVERS_RUN_2D(X)                                \
  X(Solver<Plane, CubicBSpline, RiemannSum, IdealGas>)                  \
  X(Solver<Plane, CubicBSpline, Standard<>, IdealGas>)                  \
  X(Solver<Plane, CubicBSpline, RiemannHybridNoCohesion, MieGruneisen>) \
  X(Solver<Plane, CubicBSpline, Standard<>, MieGruneisen>)              \
  X(Solver<Plane, CubicBSpline, Standard<>,                             \
           Solid<MieGruneisen, SteinbergGuinan, NoFailure, NoArtificialStress>>)

#define HVSPH_COMPILED_SOLVERS_RUN_RZ(X)                                         \
  X(Solver<Axisymmetric, CubicBSpline, Riemann, IdealGas>)                       \
  X(Solver<Axisymmetric, CubicBSpline, RiemannSum, IdealGas>)                    \
  X(Solver<Axisymmetric, CubicBSpline, Standard<>, IdealGas>)                    \
  X(Solver<Axisymmetric, CubicBSpline, StandardNoHeatFlux, IdealGas>)            \
  X(Solver<Axisymmetric, CubicBSpline, Riemann2NoCohesion, MieGruneisen>)        \
  X(Solver<Axisymmetric, CubicBSpline, RiemannHybridNoCohesion, MieGruneisen>)   \
  X(Solver<Axisymmetric, CubicBSpline, RiemannNoCohesion, MieGruneisen>)         \
  X(Solver<Axisymmetric, CubicBSpline, Standard<>, MieGruneisen>)                \
  X(Solver<Axisymmetric, CubicBSpline, RiemannHybridNoCohesion,                  \
           Solid<MieGruneisen, SteinbergGuinan, NoFailure, NoArtificialStress>>) \
  X(Solver<Axisymmetric, CubicBSpline, Standard<>,                               \
           Solid<MieGruneisen, SteinbergGuinan, NoFailure, NoArtificialStress>>)

#define HVSPH_COMPILED_SOLVERS_RUN_3D(X)                          \
  X(Solver<Space, CubicBSpline, Riemann, IdealGas>)               \
  X(Solver<Space, CubicBSpline, RiemannSum, IdealGas>)            \
  X(Solver<Space, CubicBSpline, Standard<>, IdealGas>)            \
  X(Solver<Space, CubicBSpline, RiemannNoCohesion, MieGruneisen>) \
  X(Solver<Space, CubicBSpline, Standard<>, MieGruneisen>)        \
  X(Solver<Space, CubicBSpline, Standard<>,                       \
           Solid<MieGruneisen, SteinbergGuinan, NoFailure, NoArtificialStress>>)

#define HVSPH_COMPILED_SOLVERS_1D_GAS(X)                         \
  X(Solver<Line, CubicBSpline, Riemann2ConductingSum, IdealGas>) \
  X(Solver<Line, CubicBSpline, Riemann2Kinematic, IdealGas>)     \
  X(Solver<Line, CubicBSpline, Riemann2Sum, IdealGas>)           \
  X(Solver<Line, CubicBSpline, Riemann2SwitchedSum, IdealGas>)   \
  X(Solver<Line, CubicBSpline, RiemannConductingSum, IdealGas>)  \
  X(Solver<Line, CubicBSpline, RiemannExactSum, IdealGas>)       \
  X(Solver<Line, CubicBSpline, RiemannHllcSum, IdealGas>)        \
  X(Solver<Line, CubicBSpline, RiemannKinematic, IdealGas>)      \
  X(Solver<Line, CubicBSpline, StandardNoDissipation, IdealGas>)

#define HVSPH_COMPILED_SOLVERS_1D_SOLID(X)                                       \
  X(Solver<Line, CubicBSpline, Riemann, MieGruneisen>)                           \
  X(Solver<Line, CubicBSpline, Riemann2, MieGruneisen>)                          \
  X(Solver<Line, CubicBSpline, RiemannHybridCompression,                         \
           Solid<MieGruneisen, VonMises, NoFailure, NoArtificialStress>>)        \
  X(Solver<Line, CubicBSpline, RiemannHybridNoCohesion, MieGruneisen>)           \
  X(Solver<Line, CubicBSpline, RiemannKinematic, MieGruneisen>)                  \
  X(Solver<Line, CubicBSpline, RiemannSum, MieGruneisen>)                        \
  X(Solver<Line, CubicBSpline, Standard<>,                                       \
           Solid<MieGruneisen, SteinbergGuinan, NoFailure, NoArtificialStress>>) \
  X(Solver<Line, CubicBSpline, Standard<>,                                       \
           Solid<MieGruneisen, VonMises, NoFailure, NoArtificialStress>>)

#define HVSPH_COMPILED_SOLVERS_RZ_3D(X)                                           \
  X(Solver<Axisymmetric, CubicBSpline, Riemann2, IdealGas>)                       \
  X(Solver<Axisymmetric, CubicBSpline, RiemannKinematicNoCohesion, MieGruneisen>) \
  X(Solver<Space, CubicBSpline, Riemann2, IdealGas>)                              \
  X(Solver<Space, CubicBSpline, StandardNoHeatFlux, IdealGas>)                    \
  X(Solver<Space, CubicBSpline, Standard<>,                                       \
           Solid<MieGruneisen, VonMises, NoFailure, NoArtificialStress>>)

#define HVSPH_EXTERN_SOLVER(...) extern template class __VA_ARGS__;

namespace hvsph {
HVSPH_COMPILED_SOLVERS_RUN_1D(HVSPH_EXTERN_SOLVER)
HVSPH_COMPILED_SOLVERS_RUN_2D(HVSPH_EXTERN_SOLVER)
HVSPH_COMPILED_SOLVERS_RUN_RZ(HVSPH_EXTERN_SOLVER)
HVSPH_COMPILED_SOLVERS_RUN_3D(HVSPH_EXTERN_SOLVER)
#ifdef HVSPH_COMPILED_SCHEME_RUNS
HVSPH_COMPILED_SOLVERS_1D_GAS(HVSPH_EXTERN_SOLVER)
HVSPH_COMPILED_SOLVERS_1D_SOLID(HVSPH_EXTERN_SOLVER)
HVSPH_COMPILED_SOLVERS_RZ_3D(HVSPH_EXTERN_SOLVER)
#endif
}  // namespace hvsph

#undef HVSPH_EXTERN_SOLVER

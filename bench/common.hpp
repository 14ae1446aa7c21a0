#pragma once
// Shared set-up of hvsph's benchmarks (issue 5): the deterministic perturbed lattices every
// benchmark runs on, the OpenMP thread count, the timed rate evaluation and bytes/particle.
//
// The state: a uniform lattice of spacing Δ at ρ = 1 with an ideal gas γ = 1.4 (Toro 2009,
// eq. 1.9: p = (γ - 1) ρ e), e = 2.5 (1 + 0.1 sin 2π(x + y + z)) so that p ≈ 1 and the artificial
// conductivity sees pressure and energy differences, and a velocity v_a = 0.05 sin(2π x_a) in
// each direction a (|v| ≪ c ≈ 1.18) so that half of the pairs approach and the viscosity works.
// No random numbers: every run sees the same particles. m = ρ Δ^d (a ring of 2π r ρ Δ² in RZ,
// hvsph::Axisymmetric::ring_mass), so h = η (m/ρ)^(1/d) = η Δ (SolverSettings::eta) and a
// particle of the 3D lattice has about (4π/3)(2η)³ neighbours within the cubic B-spline's
// support 2h (57 at η = 1.2, 100 at η = 1.44; an interior lattice particle has exactly 56 and
// 92, fewer at the free surfaces): the benchmarks report the measured pairs per particle. At
// η = 1.0 and 1.5 lattice neighbours lie exactly at r = 2h, so whether they count depends on
// rounding (deterministic, but not the continuum estimate).
//
// GCC 12 at -O3 may report a false -Wrestrict inside std::string's operator+ as inlined into
// Particles::add (GCC bug 105329); it is a warning about libstdc++'s code, not hvsph's.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wrestrict"
#endif
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include <hvsph/hvsph.hpp>
#ifdef _OPENMP
#include <omp.h>
#endif
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

namespace bench {

inline constexpr double adiabatic_index = 1.4;  //!< γ of the ideal gas
inline constexpr double energy = 2.5;           //!< p = (γ - 1) ρ e = 1 at ρ = 1
inline constexpr double velocity = 0.05;        //!< amplitude of the sinusoidal velocity
inline constexpr double energy_wave = 0.1;      //!< relative amplitude of the energy wave

//! Every benchmark's solver: cubic B-spline, ideal gas.
template <class D, class I>
using SolverOf = hvsph::Solver<D, hvsph::CubicBSpline, I, hvsph::IdealGas>;

//! Side of a cubic (3D), square (RZ) or linear (1D) lattice of about n particles.
template <class D>
std::size_t lattice_side(std::size_t n) {
  return static_cast<std::size_t>(
      std::llround(std::pow(static_cast<double>(n), 1.0 / static_cast<double>(D::dims))));
}

inline double wave(double x) { return std::sin(2.0 * std::numbers::pi * x); }

//! The benchmark lattice of about n particles in the unit line, square (z, r) or cube.
template <class D>
hvsph::Particles<D> lattice(std::size_t n) {
  using Vector = typename D::Vector;
  const std::size_t k = lattice_side<D>(n);
  const double dx = 1.0 / static_cast<double>(k);
  hvsph::Particles<D> p;
  const auto at = [&](std::size_t i) { return (static_cast<double>(i) + 0.5) * dx; };
  if constexpr (D::dims == 1) {
    for (std::size_t i = 0; i < k; ++i) {
      const double x = at(i);
      p.add(Vector(x), Vector(velocity * wave(x)), dx, 1.0, energy * (1.0 + energy_wave * wave(x)));
    }
  } else if constexpr (D::has_axis) {
    for (std::size_t j = 0; j < k; ++j) {    // r
      for (std::size_t i = 0; i < k; ++i) {  // z
        const double z = at(i), r = at(j);
        p.add(Vector(z, r), Vector(velocity * wave(z), velocity * wave(r)),
              D::ring_mass(1.0, r, dx * dx), 1.0, energy * (1.0 + energy_wave * wave(z + r)));
      }
    }
  } else {
    static_assert(D::dims == 3, "bench::lattice: 1D, RZ or 3D");
    for (std::size_t c = 0; c < k; ++c) {
      for (std::size_t b = 0; b < k; ++b) {
        for (std::size_t a = 0; a < k; ++a) {
          const Vector x(at(a), at(b), at(c));
          const Vector v(velocity * wave(x[0]), velocity * wave(x[1]), velocity * wave(x[2]));
          p.add(x, v, dx * dx * dx, 1.0, energy * (1.0 + energy_wave * wave(x.sum())));
        }
      }
    }
  }
  return p;
}

//! A solver on the benchmark lattice at h = η Δ (constructed: neighbours built, cell order).
template <class D, class I>
SolverOf<D, I> make_solver(std::size_t n, double eta, I interaction = {},
                           hvsph::Integrator integrator = hvsph::Integrator::ssp_rk2) {
  hvsph::SolverSettings settings;
  settings.eta = eta;
  settings.integrator = integrator;
  return SolverOf<D, I>(lattice<D>(n), {hvsph::IdealGas(adiabatic_index)}, interaction, settings);
}

//! Sets the OpenMP thread count, in a fixed team (a benchmark times the count it names, so the
//! team does not follow the machine's load, threads.hpp); false (and the benchmark skipped) when
//! more than one thread is asked of a build without OpenMP.
inline bool set_threads(benchmark::State& state, std::int64_t threads) {
#ifdef _OPENMP
  (void)state;
  hvsph::follow_machine_load(false);
  omp_set_num_threads(static_cast<int>(threads));
  return true;
#else
  if (threads == 1) return true;
  state.SkipWithError("built without OpenMP");
  return false;
#endif
}

//! Bytes held by the solver per particle, neighbour lists included (Solver::memory_bytes).
template <class S>
double bytes_per_particle(const S& solver) {
  return static_cast<double>(solver.memory_bytes()) /
         static_cast<double>(solver.particles().size());
}

using Clock = std::chrono::steady_clock;
inline double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

//! The timed loop of a rate-evaluation benchmark (manual time = wall time of evaluate_rates()).
//! evaluate_rates() is one fused pass over the pairs (density, force and energy rates and the
//! signal velocity together) after the per-particle passes (h, EOS) and a neighbour build.
//! Each iteration also times Solver::evaluate_rates_on_last_neighbours(), the same evaluation
//! on the lists just built (EOS and pair passes alone): pairs_per_s_excl_build = pairs / t_loop,
//! build_share = 1 - t_loop / t_evaluation.
template <class S>
void timed_rates(benchmark::State& state, S& solver) {
  benchmark::DoNotOptimize(solver.evaluate_rates().de.data());  // warm-up, h set
  const std::size_t n = solver.particles().size();
  const std::size_t pairs = solver.pair_count();
  double t_eval = 0.0, t_loop = 0.0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    benchmark::DoNotOptimize(solver.evaluate_rates().de.data());
    const double t = seconds_since(t0);
    state.SetIterationTime(t);
    t_eval += t;
    // the same evaluation without h and the neighbour build: the EOS and pair passes alone
    const auto t1 = Clock::now();
    benchmark::DoNotOptimize(solver.evaluate_rates_on_last_neighbours().de.data());
    t_loop += seconds_since(t1);
  }
  const auto iterations = static_cast<double>(state.iterations());
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(pairs));
  state.counters["n"] = static_cast<double>(n);
  state.counters["pairs_per_particle"] = static_cast<double>(pairs) / static_cast<double>(n);
  state.counters["build_share"] = 1.0 - t_loop / t_eval;
  state.counters["pairs_per_s_excl_build"] = iterations * static_cast<double>(pairs) / t_loop;
}

//! Steps after which a step benchmark starts again from the lattice (t ≈ 0.3 at η = 1.2 and
//! 1.44), before the cube's corners thin out.
inline constexpr std::size_t fresh_after = 40;

//! The timed loop of a step benchmark (manual time = wall time of Solver::step()) on make()'s
//! solver, after one untimed step: it allocates the step's buffers and gives the leapfrog the
//! evaluation its steps start from (not skipped at 10^6 either, where a step is longer than the
//! minimum time and the one timed iteration would be the first step: 5 % (1 thread) and 12-16 %
//! (2 threads) slower than the later ones there). With `restarts`, every fresh_after steps
//! `before_restart(solver)`, then a fresh solver from make() and its first step, all untimed;
//! after each timed step `after_step(solver, seconds)`, untimed. Items are particle·steps.
//! Returns the last solver.
template <class Make, class BeforeRestart, class AfterStep>
auto timed_steps(benchmark::State& state, const Make& make, bool restarts,
                 BeforeRestart&& before_restart, AfterStep&& after_step) {
  auto solver = make();
  solver.step();
  for (auto _ : state) {
    if (restarts && solver.steps() >= fresh_after) {
      before_restart(solver);
      solver = make();
      solver.step();
    }
    const auto t0 = Clock::now();
    solver.step();
    const double t = seconds_since(t0);
    state.SetIterationTime(t);
    after_step(solver, t);
  }
  state.SetItemsProcessed(state.iterations() *
                          static_cast<std::int64_t>(std::as_const(solver).particles().size()));
  return solver;
}

//! timed_steps with restarts and nothing before a restart or after a step.
template <class Make>
auto timed_steps(benchmark::State& state, const Make& make) {
  return timed_steps(
      state, make, true, [](const auto&) {}, [](const auto&, double) {});
}

}  // namespace bench

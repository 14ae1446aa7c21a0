// Whole-step benchmarks (issue 5): Solver::step(), one SSP-RK2 step (Shu & Osher 1988 eq. 2.15:
// two rate evaluations, each with its neighbour build and EOS pass, the two update loops with
// their state checks, the time-step choice, and every SolverSettings::reorder_every = 16 steps a
// re-sort into cell order), and (step/<scheme>-leapfrog) one step of Integrator::leapfrog, which
// evaluates the rates once a step (its warm-up step, untimed, evaluates its start as well), on
// the 3D lattice of bench/common.hpp at h = 1.2 Δ (about 57 neighbours) and h = 1.44 Δ (about
// 100), `standard` (Standard<>) and `riemann`, 10^4 .. 10^6 particles, 1 and 2 OpenMP threads.
// Items = particles, so items_per_second is particle·steps/s (wall time). Names:
// step/<scheme>/n:<asked>/eta:<100 η>/threads:<t>. The re-sort (one permutation of the particle
// arrays every 16 steps) falls into the timed steps only when a benchmark runs past step 16; at
// 10^6 (one step) it is not in the figure, a cost of about
// 1/16 of a permutation per step. The lattice is a cube of gas in vacuum: its faces expand, and
// after about 58 steps (t ≈ 0.48 at η = 1.44, either integrator) the continuity density of a
// corner particle of `riemann` goes negative, so every benchmark starts again from the lattice
// after 40 steps (untimed; the first step of the new solver, too). The summation density (issue
// 18: `riemann-sum`) carries the cube on into vacuum: step/riemann-sum-on runs it without
// restarts (its steps then include the thinned-out cube, whose faces have many neighbours).
//
// step/riemann-sum against step/riemann-mass (issue 18), both restarted as above: the same scheme
// (two-shock solver, compatible flux) with ρ from the kernel sum at every evaluation, or
// integrated by the mass-weighted continuity: the ratio of their times is what the summation
// pass costs in a step.
//
// check_share: the solver checks every particle's x, v, ρ, e for finiteness and ρ > 0 after
// each RK stage (Solver::valid, fused into the update loops). Each iteration here also runs that
// same check as a standalone loop over the particle arrays twice (once per stage), untimed in
// the benchmark's time; check_share = that time / the step's time. Standalone, the loop loads
// x, v, ρ, e again where the fused check finds them in registers, so this is an upper bound of
// the check's cost in a step (the issue: at most 2 %).
// state_check/n:<asked>/threads:<t> times the standalone check alone (time_per_particle, seconds).
// pass_blocks: the blocks the symmetric pass split the particles into after each timed step,
// averaged (evaluation/pair_pass.hpp); the threads share a colour's blocks, a third of them (a
// half with two colours).
#include <algorithm>
#include <utility>

#include "common.hpp"

namespace {

using hvsph::Space;

//! Lowest index of a particle with a non-finite x, v, ρ or e or ρ ≤ 0 (n if none): the
//! condition of Solver::valid as a min-reduction, as in Solver::step.
std::size_t first_invalid(const hvsph::Particles<Space>& p) {
  const std::size_t n = p.size();
  std::size_t bad = n;
  HVSPH_PARALLEL_FOR_MIN(bad)
  for (std::size_t i = 0; i < n; ++i) {
    const bool valid = p.x[i].allFinite() && p.v[i].allFinite() && std::isfinite(p.e[i]) &&
                       std::isfinite(p.rho[i]) && p.rho[i] > 0.0;
    if (!valid) bad = std::min(bad, i);
  }
  return bad;
}

//! The blocks the symmetric pass split the particles into on the solver's last lists
//! (evaluation/pair_pass.hpp).
template <class S>
std::size_t pass_blocks_of(const S& solver) {
  using Evaluator = typename S::Evaluator;
  const std::size_t n = solver.particles().size();
  return hvsph::pass_blocks<Evaluator::pairs_once>(solver.search(), n).count(n);
}

//! riemann-sum with the mass-weighted continuity in place of the kernel sum.
using RiemannMass = hvsph::RiemannContact<hvsph::PiecewiseConstant, hvsph::MassContinuity,
                                          hvsph::AcousticContactPressure, hvsph::TwoShockSolver,
                                          hvsph::CompatibleEnergyFlux>;

template <class I, hvsph::Integrator integrator = hvsph::Integrator::ssp_rk2, bool restarts = true>
void step(benchmark::State& state) {
  static_assert(restarts || hvsph::detail::DensityUpdateOf<I>::type::summation,
                "only the summation density carries the cube on (module comment)");
  if (!bench::set_threads(state, state.range(2))) return;
  const auto make = [&] {
    return bench::make_solver<Space, I>(static_cast<std::size_t>(state.range(0)),
                                        static_cast<double>(state.range(1)) / 100.0, {},
                                        integrator);
  };
  double t_step = 0.0, t_check = 0.0, blocks = 0.0;
  const auto solver = bench::timed_steps(
      state, make, restarts, [](const auto&) {},
      [&](const auto& stepped, double t) {
        t_step += t;
        blocks += static_cast<double>(pass_blocks_of(stepped));
        const auto t1 = bench::Clock::now();
        for (int stage = 0; stage < 2; ++stage) {
          benchmark::DoNotOptimize(first_invalid(stepped.particles()));
        }
        t_check += bench::seconds_since(t1);
      });
  const std::size_t n = solver.particles().size();
  state.counters["n"] = static_cast<double>(n);
  state.counters["pairs_per_particle"] =
      static_cast<double>(solver.pair_count()) / static_cast<double>(n);
  state.counters["check_share"] = t_check / t_step;
  state.counters["pass_blocks"] = blocks / static_cast<double>(state.iterations());
  state.counters["bytes_per_particle"] = bench::bytes_per_particle(solver);
}

void state_check(benchmark::State& state) {
  if (!bench::set_threads(state, state.range(1))) return;
  const auto p = bench::lattice<Space>(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(first_invalid(p));
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(p.size()));
  state.counters["n"] = static_cast<double>(p.size());
  state.counters["time_per_particle"] = benchmark::Counter(
      static_cast<double>(p.size()),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void steps(benchmark::internal::Benchmark* b) {
  b->ArgNames({"n", "eta", "threads"})
      ->ArgsProduct({{10000, 100000}, {120, 144}, {1, 2}})
      ->Args({1000000, 120, 1})
      ->Args({1000000, 144, 1})
      ->Args({1000000, 120, 2})
      ->UseManualTime()
      ->Unit(benchmark::kMillisecond);
}

void summation_steps(benchmark::internal::Benchmark* b) {
  b->ArgNames({"n", "eta", "threads"})
      ->ArgsProduct({{10000, 100000}, {120}, {1, 2}})
      ->UseManualTime()
      ->Unit(benchmark::kMillisecond);
}

}  // namespace

BENCHMARK(step<hvsph::Standard<>>)->Name("step/standard")->Apply(steps);
BENCHMARK(step<hvsph::Riemann>)->Name("step/riemann")->Apply(steps);
BENCHMARK(step<hvsph::Standard<>, hvsph::Integrator::leapfrog>)
    ->Name("step/standard-leapfrog")
    ->Apply(steps);
BENCHMARK(step<hvsph::Riemann, hvsph::Integrator::leapfrog>)
    ->Name("step/riemann-leapfrog")
    ->Apply(steps);
BENCHMARK(step<hvsph::RiemannSum>)->Name("step/riemann-sum")->Apply(summation_steps);
BENCHMARK(step<RiemannMass>)->Name("step/riemann-mass")->Apply(summation_steps);
BENCHMARK(step<hvsph::RiemannSum, hvsph::Integrator::ssp_rk2, false>)
    ->Name("step/riemann-sum-on")
    ->Apply(summation_steps);
BENCHMARK(state_check)
    ->Name("state_check")
    ->ArgNames({"n", "threads"})
    ->ArgsProduct({{10000, 100000, 1000000}, {1, 2}})
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond);

// Memory-order benchmark (issue 5): the rate evaluation of bench_pair_loops (Solver::
// evaluate_rates(), 3D lattice of bench/common.hpp, h = 1.2 Δ, one thread) with the particles in
// cell order against the same particles shuffled.
// - shuffled:0 is the solver's own order: its constructor builds the neighbour search and sorts
//   the particles into the cell order of that build (Solver::reorder), and step() re-sorts every
//   SolverSettings::reorder_every steps.
// - shuffled:1 permutes solver.particles() after construction with a fixed-seed Fisher-Yates
//   shuffle (Knuth, TAOCP vol. 2, §3.4.2, algorithm P; splitmix64 of Steele, Lea & Flood 2014,
//   OOPSLA, as the generator, so that every platform shuffles alike). evaluate_rates() never
//   reorders, so the order stays shuffled for every iteration.
// Same counters as bench_pair_loops (items = directed pairs; pairs_per_s_excl_build).
// Names: memory_order/<scheme>/n:<asked>/shuffled:<0|1>; 10^4 fits in cache (a check of the
// set-up), the goal is about 10^5 and 10^6.
#include <numeric>
#include <utility>

#include "common.hpp"

namespace {

using hvsph::Space;

//! splitmix64 (Steele, Lea & Flood 2014): the next value of the sequence of `state`.
std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

//! A fixed pseudo-random permutation of 0 .. n-1 (Fisher-Yates; the slight modulo bias of
//! `% (i + 1)` is immaterial for scattering particles in memory).
std::vector<std::uint32_t> shuffled_order(std::size_t n) {
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::uint64_t seed = 20261214;
  for (std::size_t i = n - 1; i > 0; --i) {
    std::swap(order[i], order[splitmix64(seed) % (i + 1)]);
  }
  return order;
}

template <class I>
void memory_order(benchmark::State& state) {
  bench::set_threads(state, 1);
  auto solver = bench::make_solver<Space, I>(static_cast<std::size_t>(state.range(0)), 1.2);
  if (state.range(1) != 0)
    solver.modify_particles().permute(shuffled_order(solver.particles().size()));
  bench::timed_rates(state, solver);
}

void orders(benchmark::internal::Benchmark* b) {
  b->ArgNames({"n", "shuffled"})->UseManualTime()->Unit(benchmark::kMillisecond);
}

}  // namespace

BENCHMARK(memory_order<hvsph::Standard<>>)
    ->Name("memory_order/standard")
    ->Apply(orders)
    ->ArgsProduct({{10000, 100000, 1000000}, {0, 1}});
BENCHMARK(memory_order<hvsph::Riemann>)
    ->Name("memory_order/riemann")
    ->Apply(orders)
    ->ArgsProduct({{10000, 100000}, {0, 1}});

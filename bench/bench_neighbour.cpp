// Neighbour-search benchmarks (issue 5), 3D cubic lattices of 10^3 .. 10^6 particles (bench/
// common.hpp), h = η Δ with η = 1.0, 1.2, 1.44, 1.5 (names: .../n:<asked>/eta:<100 η>), the
// particles in the cell order that the solver keeps them in. One thread, wall time.
//   neighbour/binning   CellList<Space>::sort_into_cells: the first part of the build (median h,
//                       bounding box, the cell of every particle, the counting sort, the copy
//                       of x and h in cell order), per particle.
//   neighbour/build     CellList<Space>::build: binning + sort + the pair set (neighbour lists).
//   neighbour/build_pairs_once  CellList<Space>::build_pairs_once: the same, each pair listed
//                       once (the symmetric pass's lists); pairs_per_particle counts entries.
//                       candidates_per_entry: distances the scan tested per list entry.
//   neighbour/iterate   Σ_i Σ_{j ∈ neighbours(i)} j: walking the stored lists.
//   neighbour/gather    Σ_i Σ_j |x_j - x_i|²: walking them and loading each neighbour's x.
// Counters: time_per_particle (seconds; the console prints e.g. "52ns"), pairs_per_particle;
// items = particles (binning, build) or directed pairs (iterate, gather).
#include <algorithm>
#include <array>
#include <numeric>

#include "common.hpp"

namespace {

using hvsph::Space;
using Vector = Space::Vector;
constexpr double support = hvsph::CubicBSpline::support;

//! Positions and smoothing lengths of the benchmark lattice in cell order, h = η Δ.
struct Points {
  std::vector<Vector> x;
  std::vector<double> h;
};

//! Seconds per particle: time / (iterations · n) (the console shows it as e.g. "52ns").
benchmark::Counter per_particle(std::size_t n) {
  return benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate |
                                                        benchmark::Counter::kInvert);
}

void per_particle_counters(benchmark::State& state, std::size_t n) {
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(n));
  state.counters["n"] = static_cast<double>(n);
  // time / (iterations · n) in ns
  state.counters["time_per_particle"] = per_particle(n);
}

Points points(const benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const double eta = static_cast<double>(state.range(1)) / 100.0;
  hvsph::Particles<Space> p = bench::lattice<Space>(n);
  const double spacing = 1.0 / static_cast<double>(bench::lattice_side<Space>(n));
  for (double& h : p.h) h = eta * spacing;
  hvsph::CellList<Space> search;  // the solver's memory order: CellList::cell_order()
  search.build(p.x, p.h, support);
  const std::vector<std::uint32_t> order(search.cell_order().begin(), search.cell_order().end());
  p.permute(order);
  return {std::move(p.x), std::move(p.h)};
}

void binning(benchmark::State& state) {
  bench::set_threads(state, 1);
  const Points p = points(state);
  hvsph::CellList<Space> search;
  for (auto _ : state) {
    search.sort_into_cells(p.x, p.h, support);
    benchmark::DoNotOptimize(search.cell_order().data());
    benchmark::ClobberMemory();
  }
  per_particle_counters(state, p.x.size());
}

template <bool pairs_once>
void build(benchmark::State& state) {
  bench::set_threads(state, 1);
  const Points p = points(state);
  hvsph::CellList<Space> search;
  for (auto _ : state) {
    if constexpr (pairs_once)
      search.build_pairs_once(p.x, p.h, support);
    else
      search.build(p.x, p.h, support);
    benchmark::DoNotOptimize(search.pair_count());
  }
  per_particle_counters(state, p.x.size());
  state.counters["pairs_per_particle"] =
      static_cast<double>(search.pair_count()) / static_cast<double>(p.x.size());
  state.counters["candidates_per_entry"] =
      static_cast<double>(search.candidate_count()) / static_cast<double>(search.pair_count());
}

void iterate(benchmark::State& state) {
  bench::set_threads(state, 1);
  const Points p = points(state);
  hvsph::CellList<Space> search;
  search.build(p.x, p.h, support);
  const std::size_t n = p.x.size();
  for (auto _ : state) {
    std::uint64_t sum = 0;
    for (std::size_t i = 0; i < n; ++i) {
      for (const std::uint32_t j : search.neighbours(i)) sum += j;
    }
    benchmark::DoNotOptimize(sum);
  }
  const auto pairs = static_cast<double>(search.pair_count());
  state.counters["n"] = static_cast<double>(n);
  state.counters["pairs_per_particle"] = pairs / static_cast<double>(n);
  state.counters["time_per_particle"] = per_particle(n);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(search.pair_count()));
}

void gather(benchmark::State& state) {
  bench::set_threads(state, 1);
  const Points p = points(state);
  hvsph::CellList<Space> search;
  search.build(p.x, p.h, support);
  const std::size_t n = p.x.size();
  for (auto _ : state) {
    double sum = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const Vector xi = p.x[i];
      for (const std::uint32_t j : search.neighbours(i)) sum += (p.x[j] - xi).squaredNorm();
    }
    benchmark::DoNotOptimize(sum);
  }
  const auto pairs = static_cast<double>(search.pair_count());
  state.counters["n"] = static_cast<double>(n);
  state.counters["pairs_per_particle"] = pairs / static_cast<double>(n);
  state.counters["time_per_particle"] = per_particle(n);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(search.pair_count()));
}

void sweep(benchmark::internal::Benchmark* b) {
  b->ArgNames({"n", "eta"})
      ->ArgsProduct({{1000, 10000, 100000}, {100, 120, 144, 150}})
      ->UseRealTime()
      ->Unit(benchmark::kMicrosecond);
}

}  // namespace

// 10^6: every η for the binning (the goal: <= 60 ns/particle at 10^6), the goals' η = 1.2 and
// 1.44 for the rest, whose set-up builds the lists (seconds at 10^6).
BENCHMARK(binning)
    ->Name("neighbour/binning")
    ->Apply(sweep)
    ->ArgsProduct({{1000000}, {100, 120, 144, 150}});
BENCHMARK(build<false>)
    ->Name("neighbour/build")
    ->Apply(sweep)
    ->ArgsProduct({{1000000}, {120, 144}});
BENCHMARK(build<true>)
    ->Name("neighbour/build_pairs_once")
    ->Apply(sweep)
    ->ArgsProduct({{1000000}, {120, 144}});
BENCHMARK(iterate)->Name("neighbour/iterate")->Apply(sweep)->ArgsProduct({{1000000}, {120, 144}});
BENCHMARK(gather)->Name("neighbour/gather")->Apply(sweep)->ArgsProduct({{1000000}, {120, 144}});

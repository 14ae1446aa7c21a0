// The pair pass across lanes (issue 21, item 3; include/hvsph/evaluation/lane_pass.hpp) against
// the pass that takes one pair at a time, in one binary: both built with the flags of the CMake
// option HVSPH_VECTOR_PAIRS (-fno-math-errno -fno-trapping-math, set on this target whatever the
// option), so the ratio of a pair of rows is what the lanes gain with the build's instruction set
// (SSE2 in the release preset, AVX2 or AVX-512 in the native preset), on the 3D lattice of
// bench/common.hpp at h = 1.2 Δ and 1.44 Δ, 10^5 and 10^6 particles, 1 and 2 threads.
//   pair_pass/<scheme>/<lanes|single>/...: one rate evaluation (bench::timed_rates); the counter
//     pairs_per_s_excl_build is directed pairs a second of the EOS and pair passes without h and
//     the neighbour build, items_per_second the same with them.
//   step/<scheme>/<lanes|single>/...: one SSP-RK2 step (Solver::step, two evaluations with their
//     builds); items = particles, so items_per_second is particle·steps/s.
// Schemes: standard (Standard<>), riemann (the seed's Riemann), riemann-hybrid-nc (the debris
// clouds' RiemannHybridNoCohesion: hybrid density, two-shock solver, compatible flux).
#include <utility>

#include "common.hpp"

namespace {

using hvsph::Space;

template <class I, bool lanes>
using Pass = hvsph::PairPassOf<I, lanes>;

template <class I>
void pair_pass(benchmark::State& state) {
  if (!bench::set_threads(state, state.range(2))) return;
  auto solver = bench::make_solver<Space, I>(static_cast<std::size_t>(state.range(0)),
                                             static_cast<double>(state.range(1)) / 100.0);
  bench::timed_rates(state, solver);
}

template <class I>
void step(benchmark::State& state) {
  if (!bench::set_threads(state, state.range(2))) return;
  bench::timed_steps(state, [&] {
    return bench::make_solver<Space, I>(static_cast<std::size_t>(state.range(0)),
                                        static_cast<double>(state.range(1)) / 100.0);
  });
}

void sizes(benchmark::internal::Benchmark* b) {
  b->ArgNames({"n", "eta", "threads"})
      ->ArgsProduct({{100000}, {120, 144}, {1, 2}})
      ->Args({1000000, 120, 1})
      ->UseManualTime()
      ->Unit(benchmark::kMillisecond);
}

}  // namespace

#define HVSPH_LANE_BENCHMARKS(name, I)                                                   \
  BENCHMARK(pair_pass<Pass<I, true>>)->Name("pair_pass/" name "/lanes")->Apply(sizes);   \
  BENCHMARK(pair_pass<Pass<I, false>>)->Name("pair_pass/" name "/single")->Apply(sizes); \
  BENCHMARK(step<Pass<I, true>>)->Name("step/" name "/lanes")->Apply(sizes);             \
  BENCHMARK(step<Pass<I, false>>)->Name("step/" name "/single")->Apply(sizes)

HVSPH_LANE_BENCHMARKS("standard", hvsph::Standard<>);
HVSPH_LANE_BENCHMARKS("riemann", hvsph::Riemann);
HVSPH_LANE_BENCHMARKS("riemann-hybrid-nc", hvsph::RiemannHybridNoCohesion);

// Pair-loop benchmarks (issue 5): one rate evaluation, Solver::evaluate_rates(), for every
// interaction in 1D (Line), RZ (Axisymmetric) and 3D (Space), on the perturbed lattice of
// bench/common.hpp. hvsph fuses the density rate, the force and energy rates and the signal
// velocity into one pass over the pairs (Solver::compute_rates), so this one benchmark is the
// density loop and the force + energy loop together; Riemann2 adds its gradient pass.
// Items = directed pairs (pair_count()): items_per_second is directed pair interactions per
// second of the whole evaluation (per-particle passes and neighbour build included);
// pairs_per_s_excl_build the same pass without h and the neighbour build
// (Solver::evaluate_rates_on_last_neighbours, timed in the same iteration; bench/common.hpp,
// timed_rates). Time is wall time.
//
// Names: pair_loop/<dim>/<scheme>/n:<particles asked>/eta:<100 η>/threads:<OpenMP threads>;
// With 2 threads, same_as_1_thread = 1 when the rates equal those of one thread bit for bit.
// memory/<dim>/<scheme>/n:... reports bytes_per_particle (Solver::memory_bytes / n) after one
// step, when every buffer of the solver is allocated, and peak_bytes_per_particle, the heap's
// high-water mark during that step less what was allocated before the solver (bench/
// heap_counter.hpp): the first also what a step allocates for a while.
//   standard          Standard<> = MonaghanViscosity (α 1, β 2) + ArtificialConductivity (α_u 1)
//   standard-noheat   Standard<MonaghanViscosity, NoHeatFlux>   (heat flux compiled out)
//   standard-novisc   Standard<NoViscosity, ArtificialConductivity> (viscosity compiled out)
//   standard-none     Standard<NoViscosity, NoHeatFlux>
//   standard-ac0      Standard<> with α_u = 0 (heat flux switched off at run time; 3D)
//   standard-visc0    Standard<> with α = β = 0 (viscosity switched off at run time; 3D)
//   riemann, riemann2 Riemann, Riemann2
#include <string>

#include "common.hpp"
#include "heap_counter.hpp"

namespace {

using hvsph::Axisymmetric;
using hvsph::Line;
using hvsph::Space;

template <class D>
const char* dim_name() {
  if constexpr (D::has_axis)
    return "rz";
  else if constexpr (D::dims == 1)
    return "1d";
  else
    return "3d";
}

//! Whether the rates at the benchmark's thread count are bit for bit those of one thread.
template <class S>
bool same_as_one_thread(benchmark::State& state, S& solver) {
  const auto many = solver.evaluate_rates();  // a copy
  bench::set_threads(state, 1);
  const auto& one = solver.evaluate_rates();
  bench::set_threads(state, state.range(2));
  return many.drho == one.drho && many.dv == one.dv && many.de == one.de;
}

template <class D, class I>
void pair_loop(benchmark::State& state, I interaction) {
  if (!bench::set_threads(state, state.range(2))) return;
  auto solver = bench::make_solver<D, I>(static_cast<std::size_t>(state.range(0)),
                                         static_cast<double>(state.range(1)) / 100.0, interaction);
  bench::timed_rates(state, solver);
  // the issue: results that do not depend on the thread count (1: identical, 0: they differ)
  if (state.range(2) > 1) {
    state.counters["same_as_1_thread"] = same_as_one_thread(state, solver) ? 1.0 : 0.0;
  }
}

//! bytes_per_particle of a solver that has taken one step (all its buffers allocated).
template <class D, class I>
void memory(benchmark::State& state, I interaction) {
  bench::set_threads(state, 1);
  const std::size_t before = bench::heap::live_bytes();
  auto solver = bench::make_solver<D, I>(static_cast<std::size_t>(state.range(0)),
                                         static_cast<double>(state.range(1)) / 100.0, interaction);
  bench::heap::reset_peak();
  for (auto _ : state) {
    const auto t0 = bench::Clock::now();
    solver.step();
    state.SetIterationTime(bench::seconds_since(t0));
  }
  const auto n = static_cast<double>(solver.particles().size());
  state.counters["n"] = n;
  state.counters["pairs_per_particle"] = static_cast<double>(solver.pair_count()) / n;
  state.counters["bytes_per_particle"] = bench::bytes_per_particle(solver);
  state.counters["peak_bytes_per_particle"] =
      static_cast<double>(bench::heap::peak_bytes() - before) / n;
}

template <class D, class I>
benchmark::internal::Benchmark* add(const std::string& scheme, I interaction = {}) {
  return benchmark::RegisterBenchmark(
             ("pair_loop/" + std::string(dim_name<D>()) + "/" + scheme).c_str(),
             [interaction](benchmark::State& s) { pair_loop<D, I>(s, interaction); })
      ->ArgNames({"n", "eta", "threads"})
      ->UseManualTime()
      ->Unit(benchmark::kMillisecond);
}

//! Every scheme in one geometry: the sweeps, the memory report, and (3D) 2 threads.
template <class D, class I>
void add_scheme(const std::string& scheme, bool two_threads) {
  if constexpr (D::dims == 3) {
    // 3D: 10^3 .. 10^5 particles at h/Δ = 1.0 .. 1.5; 10^6 at the goals' h = 1.2 Δ
    add<D, I>(scheme)->ArgsProduct({{1000, 10000, 100000}, {100, 120, 144, 150}, {1}});
    add<D, I>(scheme)->Args({1000000, 120, 1});
    if (two_threads) {
      add<D, I>(scheme)->Args({100000, 120, 2});
      add<D, I>(scheme)->Args({1000000, 120, 2});
    }
  } else {
    add<D, I>(scheme)->ArgsProduct({{1000, 100000}, {100, 120, 144, 150}, {1}});
  }
  benchmark::RegisterBenchmark(("memory/" + std::string(dim_name<D>()) + "/" + scheme).c_str(),
                               [](benchmark::State& s) { memory<D, I>(s, I{}); })
      ->ArgNames({"n", "eta"})
      ->Args({100000, 120})
      ->Iterations(1)
      ->UseManualTime()
      ->Unit(benchmark::kMillisecond);
}

template <class D>
void add_geometry() {
  add_scheme<D, hvsph::Standard<>>("standard", true);
  add_scheme<D, hvsph::StandardNoHeatFlux>("standard-noheat", false);
  add_scheme<D, hvsph::StandardNoViscosity>("standard-novisc", false);
  add_scheme<D, hvsph::StandardNoDissipation>("standard-none", false);
  add_scheme<D, hvsph::Riemann>("riemann", true);
  add_scheme<D, hvsph::Riemann2>("riemann2", false);
}

const bool registered = [] {
  add_geometry<Space>();
  // Terms switched off at run time, against the same terms compiled out (standard-noheat,
  // standard-novisc above): the issue asks the first to be as fast as the second (within 2 %).
  add<Space, hvsph::Standard<>>(
      "standard-ac0",
      hvsph::Standard<>{hvsph::MonaghanViscosity{}, hvsph::ArtificialConductivity(0.0)})
      ->Args({100000, 120, 1});
  add<Space, hvsph::Standard<>>(
      "standard-visc0",
      hvsph::Standard<>{hvsph::MonaghanViscosity(0.0, 0.0), hvsph::ArtificialConductivity{}})
      ->Args({100000, 120, 1});
  add_geometry<Axisymmetric>();
  add_geometry<Line>();
  return true;
}();

}  // namespace

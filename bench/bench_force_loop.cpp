// Force-loop benchmark (1D): one evaluation of all rates (EOS, neighbour lists, pair loop) on a
// uniform lattice with a weak velocity perturbation, for each interaction; items = directed pairs.
#include <benchmark/benchmark.h>

#include <cmath>
#include <hvsph/hvsph.hpp>

namespace {

template <class Interaction>
void rates_1d(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  hvsph::Particles<hvsph::Line> p;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = static_cast<double>(i) / static_cast<double>(n);
    p.add(hvsph::Line::Vector(x), hvsph::Line::Vector(0.01 * std::sin(20.0 * x)),
          1.0 / static_cast<double>(n), 1.0, 2.5);
  }
  hvsph::SolverSettings settings;
  settings.eta = static_cast<double>(state.range(1)) / 100.0;
  hvsph::Solver<hvsph::Line, hvsph::CubicBSpline, Interaction, hvsph::IdealGas> solver(
      std::move(p), {hvsph::IdealGas(1.4)}, Interaction{}, settings);
  for (auto _ : state) benchmark::DoNotOptimize(solver.evaluate_rates().de.data());
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(solver.pair_count()));
}

}  // namespace

BENCHMARK(rates_1d<hvsph::Standard<>>)->ArgsProduct({{1000, 100000}, {120, 145}});
BENCHMARK(rates_1d<hvsph::StandardNoDissipation>)->ArgsProduct({{1000, 100000}, {120, 145}});
BENCHMARK(rates_1d<hvsph::Riemann>)->ArgsProduct({{1000, 100000}, {120, 145}});
BENCHMARK(rates_1d<hvsph::Riemann2>)->ArgsProduct({{1000, 100000}, {120, 145}});

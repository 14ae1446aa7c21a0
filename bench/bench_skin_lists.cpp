// Neighbour lists that survive evaluations (issue 21, item 2): hvsph::SkinLists against the
// default CellList, which builds anew at every rate evaluation (two a step of SSP-RK2).
//
// step/<scheme>/<search>: one whole step on bench/common.hpp's 3D lattice (the set-up of
// bench_step: a cube of gas in vacuum, begun again from the lattice every 40 steps, untimed),
// `cells` (CellList) or `skin` (SkinLists, skin 20 % of the reach), SSP-RK2 or (`-leapfrog`)
// the leapfrog; `-drift`: the same lattice moving as a whole at 5 (Mach 4.2), which changes
// nothing for either search (the test is on relative displacement). Items = particles:
// items_per_second is particle·steps/s. fresh_share: the share of the evaluations that built
// the lists fresh (SkinLists; 1 for CellList). bytes_per_particle: Solver::memory_bytes() / n;
// peak_bytes_per_particle: the heap's high-water mark (bench/heap_counter.hpp) from the first
// solver's construction to its 40th step, fresh builds included, per particle.
//
// impact/<geometry>/threads:<t>: the debris cloud 4-1289 (9.6 mm 2024-T4 sphere, 0.8 mm
// 6061-T6 plate, 6.68 km/s; riemann-hybrid-nc, Mie-Grüneisen, η = 1.3: the debris_cloud
// example's default scheme; in RZ at 0.2 mm, the README's demo) at spacing <spacing>/100 mm, run
// from contact to `until` µs, once on CellList and once on SkinLists, alternately, in each
// iteration (the runs on two threads vary by up to 2x from run to run on a 2-core machine: the
// counters sum every iteration). Manual time: SkinLists' run; counters: cells_s and skin_s (the two
// runs' seconds), speedup = cells_s / skin_s, fresh_share, and velocity_difference = the largest
// |v_skin - v_cells| over the particles (by id) relative to the impact speed: what summing the same
// pairs in another order changes.
#include <algorithm>
#include <string>
#include <utility>

#include "common.hpp"
#include "heap_counter.hpp"

namespace {

using hvsph::Axisymmetric;
using hvsph::Space;

template <class S>
double fresh_share_of(const S& search) {
  if constexpr (requires { search.fresh_builds(); })
    return static_cast<double>(search.fresh_builds()) / static_cast<double>(search.builds());
  else
    return 1.0;
}

template <class I, class S, hvsph::Integrator integrator, bool drift>
void step(benchmark::State& state) {
  if (!bench::set_threads(state, state.range(2))) return;
  const auto make = [&] {
    hvsph::Particles<Space> p = bench::lattice<Space>(static_cast<std::size_t>(state.range(0)));
    if constexpr (drift) {
      for (auto& v : p.v) v += Space::Vector::Constant(5.0 / std::sqrt(3.0));
    }
    hvsph::SolverSettings settings;
    settings.eta = static_cast<double>(state.range(1)) / 100.0;
    settings.integrator = integrator;
    return hvsph::Solver<Space, hvsph::CubicBSpline, I, hvsph::IdealGas, S>(
        std::move(p), {hvsph::IdealGas(bench::adiabatic_index)}, I{}, settings);
  };
  const std::size_t before = bench::heap::live_bytes();
  bench::heap::reset_peak();
  double fresh = 0.0, peak = 0.0;
  int runs = 0;
  const auto end_of_run = [&](const auto& solver) {  // the peak of the first run
    if (runs == 0) peak = static_cast<double>(bench::heap::peak_bytes() - before);
    fresh += fresh_share_of(solver.search());
    ++runs;
  };
  const auto solver = bench::timed_steps(state, make, true, end_of_run, [](const auto&, double) {});
  end_of_run(solver);
  const std::size_t n = solver.particles().size();
  state.counters["n"] = static_cast<double>(n);
  state.counters["pairs_per_particle"] =
      static_cast<double>(solver.pair_count()) / static_cast<double>(n);
  state.counters["fresh_share"] = fresh / runs;
  state.counters["bytes_per_particle"] = bench::bytes_per_particle(solver);
  state.counters["peak_bytes_per_particle"] = peak / static_cast<double>(n);
}

template <class D, class S>
using ImpactSolver =
    hvsph::Solver<D, hvsph::CubicBSpline, hvsph::RiemannHybridNoCohesion, hvsph::MieGruneisen, S>;

//! 4-1289 at `spacing` (mm), from contact to `until` (µs after contact): wall seconds, and the
//! solver at the end.
template <class D, class S>
std::pair<double, ImpactSolver<D, S>> impact_run(double spacing, double until) {
  hvsph::DebrisCloud scene = hvsph::debris_cloud_case("4-1289").scene;
  scene.spacing = spacing;
  ImpactSolver<D, S> solver(hvsph::debris_cloud_particles<D>(scene),
                            hvsph::debris_cloud_materials<hvsph::MieGruneisen>(scene), {},
                            hvsph::debris_cloud_settings());
  const double contact = hvsph::debris_cloud_contact_time(scene);
  solver.run_until(contact);
  const auto t0 = bench::Clock::now();
  solver.run_until(contact + until);
  return {bench::seconds_since(t0), std::move(solver)};
}

template <class D>
void impact(benchmark::State& state) {
  if (!bench::set_threads(state, state.range(2))) return;
  const double spacing = static_cast<double>(state.range(0)) / 100.0;
  const double until = static_cast<double>(state.range(1));
  double cells_s = 0.0, skin_s = 0.0, fresh = 0.0, difference = 0.0;
  for (auto _ : state) {
    auto [t_cells, cells] = impact_run<D, hvsph::CellList<D>>(spacing, until);
    auto [t_skin, skin] = impact_run<D, hvsph::SkinLists<D>>(spacing, until);
    state.SetIterationTime(t_skin);
    cells_s += t_cells;
    skin_s += t_skin;
    fresh = fresh_share_of(skin.search());
    const auto& a = std::as_const(cells).particles();
    const auto& b = std::as_const(skin).particles();
    std::vector<std::size_t> at(a.size());
    for (std::size_t i = 0; i < a.size(); ++i) at[a.id[i]] = i;
    for (std::size_t i = 0; i < b.size(); ++i) {
      difference = std::max(difference, (b.v[i] - a.v[at[b.id[i]]]).norm());
    }
    state.counters["particles"] = static_cast<double>(a.size());
    state.counters["steps"] = static_cast<double>(skin.steps());
  }
  const auto runs = static_cast<double>(state.iterations());
  state.counters["cells_s"] = cells_s / runs;
  state.counters["skin_s"] = skin_s / runs;
  state.counters["speedup"] = cells_s / skin_s;
  state.counters["fresh_share"] = fresh;
  state.counters["velocity_difference"] =
      difference / hvsph::debris_cloud_case("4-1289").scene.velocity;
}

void lattice_steps(benchmark::internal::Benchmark* b) {
  b->ArgNames({"n", "eta", "threads"})
      ->ArgsProduct({{100000}, {120, 144}, {1, 2}})
      ->UseManualTime()
      ->Unit(benchmark::kMillisecond);
}

using hvsph::Integrator;
using Cells = hvsph::CellList<Space>;
using Skin = hvsph::SkinLists<Space>;

}  // namespace

BENCHMARK(step<hvsph::Standard<>, Cells, Integrator::ssp_rk2, false>)
    ->Name("step/standard/cells")
    ->Apply(lattice_steps);
BENCHMARK(step<hvsph::Standard<>, Skin, Integrator::ssp_rk2, false>)
    ->Name("step/standard/skin")
    ->Apply(lattice_steps);
BENCHMARK(step<hvsph::Riemann, Cells, Integrator::ssp_rk2, false>)
    ->Name("step/riemann/cells")
    ->Apply(lattice_steps);
BENCHMARK(step<hvsph::Riemann, Skin, Integrator::ssp_rk2, false>)
    ->Name("step/riemann/skin")
    ->Apply(lattice_steps);
BENCHMARK(step<hvsph::Standard<>, Cells, Integrator::leapfrog, false>)
    ->Name("step/standard-leapfrog/cells")
    ->Apply(lattice_steps);
BENCHMARK(step<hvsph::Standard<>, Skin, Integrator::leapfrog, false>)
    ->Name("step/standard-leapfrog/skin")
    ->Apply(lattice_steps);
BENCHMARK(step<hvsph::Standard<>, Cells, Integrator::ssp_rk2, true>)
    ->Name("step/standard-drift/cells")
    ->Apply(lattice_steps);
BENCHMARK(step<hvsph::Standard<>, Skin, Integrator::ssp_rk2, true>)
    ->Name("step/standard-drift/skin")
    ->Apply(lattice_steps);
BENCHMARK(impact<Axisymmetric>)
    ->Name("impact/rz")
    ->ArgNames({"spacing", "until", "threads"})
    ->Args({20, 7, 1})
    ->Args({20, 7, 2})
    ->Iterations(3)
    ->UseManualTime()
    ->Unit(benchmark::kSecond);
BENCHMARK(impact<Space>)
    ->Name("impact/3d")
    ->ArgNames({"spacing", "until", "threads"})
    ->Args({40, 2, 2})
    ->Iterations(2)
    ->UseManualTime()
    ->Unit(benchmark::kSecond);

// Determinism of the solver: the same run twice gives bit-identical particles, and so do one
// and two OpenMP threads (every particle's sums are computed by one thread in a fixed neighbour
// order, or in the symmetric pass in an order that the lists fix, the neighbour lists are built
// thread-count independently, and the state check is a min-reduction), for a 1D shock tube with
// Riemann2, an RZ two-material impact, a 3D gas cube and a 3D impact of solids with strength,
// over several re-sortings. And the
// load-aware team (threads.hpp) that picks that count on a shared machine: its parsing of /proc,
// its choice, and that it leaves a core to a busy process beside it.
#include <doctest/doctest.h>

#include "bit_identity.hpp"
#include "thread_support.hpp"

#include <hvsph/detail/openmp.hpp>
#include <hvsph/dimension/axisymmetric.hpp>
#include <hvsph/dimension/cartesian.hpp>
#include <hvsph/eos/ideal_gas.hpp>
#include <hvsph/eos/mie_gruneisen.hpp>
#include <hvsph/interaction/riemann_contact.hpp>
#include <hvsph/interaction/standard.hpp>
#include <hvsph/kernel/cubic_bspline.hpp>
#include <hvsph/material/library.hpp>
#include <hvsph/material/solid.hpp>
#include <hvsph/scene/bodies.hpp>
#include <hvsph/solver.hpp>
#include <hvsph/threads.hpp>

#include <bit>
#include <chrono>
#include <cstdint>
#include <limits>
#include <random>
#include <thread>
#include <vector>
#if defined(__linux__)
#include <csignal>
#include <sys/wait.h>
#include <unistd.h>

#include "unity_namespace.hpp"

namespace HVSPH_UNITY_ID {
#endif

namespace {

//! The end state of a run; what a run returns for comparison.
template <class D>
struct Outcome {
  hvsph::Particles<D> particles;
  double time = 0.0;
  std::size_t steps = 0;
};

template <class D>
void check_same(const Outcome<D>& a, const Outcome<D>& b) {
  REQUIRE(a.particles.size() == b.particles.size());
  CHECK(first_difference(a.particles, b.particles) == a.particles.size());
  CHECK(same_bits(a.time, b.time));
  CHECK(a.steps == b.steps);
}

Outcome<hvsph::Line> shock_tube_run() {
  using V = hvsph::Line::Vector;
  const int n = 1200;  // over the dynamic chunk of 256, so two threads share every loop
  const double dx = 1.0 / n, gamma = 1.4;
  hvsph::Particles<hvsph::Line> p;
  for (int i = -8; i < n; ++i) p.add(V((i + 0.5) * dx - 1.0), V(0.0), dx, 1.0, 2.5, 0, i < 0);
  for (int i = 0; i < n / 8 + 8; ++i) {
    p.add(V((i + 0.5) * 8.0 * dx), V(0.0), dx, 0.125, 0.1 / ((gamma - 1.0) * 0.125), 1, i >= n / 8);
  }
  hvsph::SolverSettings settings;
  settings.eta = 1.45;
  hvsph::Solver<hvsph::Line, hvsph::CubicBSpline, hvsph::Riemann2, hvsph::IdealGas> solver(
      std::move(p), {hvsph::IdealGas(gamma), hvsph::IdealGas(gamma)}, {}, settings);
  for (int k = 0; k < 40; ++k) solver.step();
  return {solver.particles(), solver.time(), solver.steps()};
}

template <class I>
Outcome<hvsph::Axisymmetric> impact_run() {
  const auto& al2024 = hvsph::find_material("al2024-t4");
  const auto& al6061 = hvsph::find_material("al6061-t6");
  auto particles = hvsph::impact_scene<hvsph::Axisymmetric>(
      hvsph::Cylinder{3.2, 1.6}, hvsph::Plate{0.8, 3.2}, 6.7, al2024, al6061, 0.1);
  hvsph::SolverSettings settings;
  settings.eta = 1.3;
  hvsph::Solver<hvsph::Axisymmetric, hvsph::CubicBSpline, I, hvsph::MieGruneisen> solver(
      std::move(particles), {al2024.eos(), al6061.eos()}, I{}, settings);
  for (int k = 0; k < 24; ++k) solver.step();
  return {solver.particles(), solver.time(), solver.steps()};
}

//! A 3D gas cube with random velocities and densities (unequal h: the symmetric pass's blocks in
//! three colours), re-sorted every 4 steps.
template <class I>
Outcome<hvsph::Space> cube_run() {
  using V = hvsph::Space::Vector;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int cells = 18;
  const double dx = 1.0 / cells;
  hvsph::Particles<hvsph::Space> p;
  for (int k = 0; k < cells * cells * cells; ++k) {
    const int ix = k % cells, iy = (k / cells) % cells, iz = k / (cells * cells);
    const V x((ix + 0.5 + 0.2 * u(rng)) * dx, (iy + 0.5 + 0.2 * u(rng)) * dx,
              (iz + 0.5 + 0.2 * u(rng)) * dx);
    p.add(x, V(u(rng), u(rng), u(rng)), dx * dx * dx, 1.0 + 0.3 * u(rng), 2.0 + u(rng));
  }
  hvsph::SolverSettings settings;
  settings.reorder_every = 4;
  hvsph::Solver<hvsph::Space, hvsph::CubicBSpline, I, hvsph::IdealGas> solver(
      std::move(p), {hvsph::IdealGas(1.4)}, I{}, settings);
  for (int k = 0; k < 12; ++k) solver.step();
  return {solver.particles(), solver.time(), solver.steps()};
}

//! A 3D aluminium rod with strength (von Mises) on a plate at 2 km/s: the velocity gradient's
//! symmetric pass, the stress's pair terms and the plastic return.
Outcome<hvsph::Space> solid_impact_run() {
  const auto& al = hvsph::find_material("al6061-t6");
  using Elastic = hvsph::Solid<hvsph::MieGruneisen, hvsph::VonMises>;
  const Elastic solid{al.eos(), hvsph::VonMises(27.6, 0.29)};
  auto particles = hvsph::impact_scene<hvsph::Space>(hvsph::Cylinder{0.8, 0.8},
                                                     hvsph::Plate{0.3, 0.9}, 2.0, al, al, 0.1);
  hvsph::SolverSettings settings;
  settings.reorder_every = 4;
  hvsph::Solver<hvsph::Space, hvsph::CubicBSpline, hvsph::Standard<>, Elastic> solver(
      std::move(particles), {solid, solid}, {}, settings);
  for (int k = 0; k < 12; ++k) solver.step();
  return {solver.particles(), solver.time(), solver.steps()};
}

template <class F>
void check_deterministic(F&& run) {
  const auto first = run();
  const auto again = run();
  check_same(first, again);
#if defined(_OPENMP)
  const auto one = with_threads(1, run);
  const auto two = with_threads(2, run);
  check_same(one, two);
  check_same(first, one);
  MESSAGE(first.particles.size() << " particles, " << first.steps
                                 << " steps: identical twice and with 1 and 2 threads");
#else
  MESSAGE("built without OpenMP: only the repeat is checked");
#endif
}

}  // namespace

TEST_CASE("a 1D Riemann2 shock tube is bit-reproducible, whatever the thread count") {
  check_deterministic(shock_tube_run);
}

TEST_CASE("an RZ two-material impact is bit-reproducible, whatever the thread count") {
  SUBCASE("riemann") { check_deterministic(impact_run<hvsph::RiemannNoCohesion>); }
  SUBCASE("riemann2") { check_deterministic(impact_run<hvsph::Riemann2NoCohesion>); }
  SUBCASE("standard") { check_deterministic(impact_run<hvsph::Standard<>>); }
}

TEST_CASE("a 3D gas cube is bit-reproducible, whatever the thread count (symmetric pass)") {
  SUBCASE("standard") { check_deterministic(cube_run<hvsph::Standard<>>); }
  SUBCASE("riemann") { check_deterministic(cube_run<hvsph::Riemann>); }
  SUBCASE("riemann2") { check_deterministic(cube_run<hvsph::Riemann2>); }
}

TEST_CASE("a 3D impact of solids with strength is bit-reproducible, whatever the thread count") {
  check_deterministic(solid_impact_run);
}

TEST_CASE("the load-aware team reads /proc and leaves the cores that other processes keep busy") {
  using hvsph::detail::free_core_team;
  using hvsph::detail::procs_running;
  using hvsph::detail::running_state;
  CHECK(procs_running("cpu  1 2 3\nctxt 9\nprocs_running 3\nprocs_blocked 0\n") == 3);
  CHECK(procs_running("cpu 1\nprocs_running 12") == 12);
  CHECK_FALSE(procs_running("cpu 1\nxprocs_running 4\n").has_value());
  CHECK_FALSE(procs_running("procs_running x\n").has_value());
  // the name may hold spaces and parentheses: the state follows the last ')'
  CHECK(running_state("4711 (hvsph) run) R 1 4711 4711 0 -1"));
  CHECK_FALSE(running_state("4711 (R) S 1 4711"));
  CHECK_FALSE(running_state("no fields"));
  using hvsph::detail::busy_cores;
  CHECK(busy_cores(std::vector<int>{}) == 0);
  CHECK(busy_cores(std::vector<int>{3}) == 3);
  CHECK(busy_cores(std::vector<int>{0, 0, 3, 0, 0}) == 0);  // a process passing in one sample
  CHECK(busy_cores(std::vector<int>{1, 0, 1, 1, 1}) == 1);  // a busy one, out of sight once
  CHECK(busy_cores(std::vector<int>{1, 0, 1, 0}) == 0);     // half the time: not a busy core
  CHECK(busy_cores(std::vector<int>{2, 3, 2, 2}) == 2);
  CHECK(free_core_team(2, 0) == 2);
  CHECK(free_core_team(2, 1) == 1);
  CHECK(free_core_team(2, 3) == 1);  // never no thread
  CHECK(free_core_team(16, 2) == 14);
#if defined(__linux__) && defined(_OPENMP)
  hvsph::detail::LoadAwareTeam team;
  const int cores = hvsph::detail::LoadAwareTeam::cores();
  if (!team.enabled()) {
    MESSAGE("the load cannot be read here (one core, no /proc/stat or OMP_DYNAMIC=false)");
    return;
  }
  CHECK(hvsph::detail::LoadAwareTeam::own_running() >= 1);
  const pid_t busy = fork();  // a CPU-bound process beside this one
  REQUIRE(busy >= 0);
  if (busy == 0) {
    volatile unsigned long spins = 0;  // a side effect every turn: the loop is not elided
    for (;;) spins = spins + 1;
  }
  for (int k = 0; k < hvsph::detail::LoadAwareTeam::window; ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    team.sample();
  }
  const int limit = hvsph::detail::team_limit().load();
  kill(busy, SIGKILL);
  waitpid(busy, nullptr, 0);
  CAPTURE(cores);
  CHECK(limit <= cores - 1);  // the busy process keeps a core (so may ctest's other tests)
  CHECK(limit >= 1);
  CHECK(hvsph::solver_threads() <= limit);
  team.enable(false);  // back to OpenMP's setting
  CHECK(hvsph::detail::team_limit().load() == std::numeric_limits<int>::max());
  CHECK(hvsph::solver_threads() == omp_get_max_threads());
#endif
}

}  // namespace HVSPH_UNITY_ID

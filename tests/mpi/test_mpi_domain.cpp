// The distributed domain (domain/mpi_domain.hpp), run under `mpirun -n 4`: each case runs its
// scene on the first 1, 2, 3 and 4 ranks (sub-communicators of MPI_COMM_WORLD), gathers every
// particle on rank 0 and compares. In the reproducible mode every particle's x, v, ρ, e and h are
// the same bits at every rank count; the fastest mode agrees with one process to round-off. Ids
// are conserved (no particle lost or held twice), the mass is exact.
#define DOCTEST_CONFIG_IMPLEMENT
#include <doctest/doctest.h>

#include "../bit_identity.hpp"
#include "../jittered_lattice.hpp"

#include <hvsph/dimension/axisymmetric.hpp>
#include <hvsph/dimension/cartesian.hpp>
#include <hvsph/eos/ideal_gas.hpp>
#include <hvsph/eos/mie_gruneisen.hpp>
#include <hvsph/interaction/riemann_contact.hpp>
#include <hvsph/interaction/standard.hpp>
#include <hvsph/kernel/cubic_bspline.hpp>
#include <hvsph/material/library.hpp>
#include <hvsph/mpi.hpp>
#include <hvsph/scene/bodies.hpp>
#include <hvsph/scene/sedov.hpp>
#include <hvsph/solver.hpp>
#include <hvsph/threads.hpp>

#include <algorithm>
#include <bit>
#include <filesystem>
#include <cmath>
#include <limits>
#include <cstdint>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

namespace {

int world_rank() {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  return rank;
}
int world_size() {
  int size = 0;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  return size;
}

//! The largest |Δρ|/ρ and |Δx|/h between two runs of the same particles (both in id order).
template <class D>
double largest_difference(const hvsph::Particles<D>& a, const hvsph::Particles<D>& b) {
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    worst = std::max(worst, std::abs(a.rho[i] - b.rho[i]) / a.rho[i]);
    worst = std::max(worst, (a.x[i] - b.x[i]).norm() / a.h[i]);
  }
  return worst;
}

//! The particles `p` in the order of their ids.
template <class D>
hvsph::Particles<D> in_id_order(hvsph::Particles<D> p) {
  std::vector<std::uint32_t> order(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) order[p.id[i]] = static_cast<std::uint32_t>(i);
  p.permute(order);
  return p;
}

//! A run's end on rank 0: every particle in id order, the mass, and what the domain did.
template <class D>
struct Outcome {
  hvsph::Particles<D> particles;
  double mass = 0.0;
  double time = 0.0;
  std::size_t halo = 0, migrations = 0;
};

//! Runs make_solver(comm) for `steps` steps on the first `ranks` ranks of MPI_COMM_WORLD; the
//! outcome on world rank 0 (empty elsewhere).
//! Calls f(comm) on the first `ranks` ranks of MPI_COMM_WORLD, comm their communicator.
template <class F>
void with_ranks(int ranks, F&& f) {
  MPI_Comm comm = MPI_COMM_NULL;
  MPI_Comm_split(MPI_COMM_WORLD, world_rank() < ranks ? 0 : MPI_UNDEFINED, world_rank(), &comm);
  if (comm == MPI_COMM_NULL) return;
  f(comm);
  MPI_Comm_free(&comm);
}

template <class D, class MakeSolver>
Outcome<D> run_on(int ranks, int steps, MakeSolver&& make_solver) {
  Outcome<D> out;
  with_ranks(ranks, [&](MPI_Comm comm) {
    auto solver = make_solver(comm);
    for (int k = 0; k < steps; ++k) solver.step();
    const auto all = solver.domain().gathered(solver.particles());
    const double mass = solver.budget().mass;
    std::size_t halo = solver.domain().halo(), migrations = solver.domain().migrations();
    MPI_Allreduce(MPI_IN_PLACE, &halo, 1, MPI_UNSIGNED_LONG, MPI_SUM, comm);
    MPI_Allreduce(MPI_IN_PLACE, &migrations, 1, MPI_UNSIGNED_LONG, MPI_MAX, comm);
    if (world_rank() == 0) out = {all, mass, solver.time(), halo, migrations};
  });
  return out;
}

//! The scene on 1 .. 4 ranks in the reproducible mode: the same bits at every rank count, every
//! id once, the mass of the scene; `one_process` (the solver without a domain) agrees to
//! round-off.
template <class D, class MakeSolver>
void check_reproducible(const hvsph::Particles<D>& scene, int steps, MakeSolver&& make_solver,
                        const hvsph::Particles<D>& one_process) {
  double scene_mass = 0.0;
  for (const double m : scene.m) scene_mass += m;
  std::vector<Outcome<D>> outcomes;
  for (int ranks = 1; ranks <= world_size(); ++ranks) {
    outcomes.push_back(run_on<D>(ranks, steps, make_solver));
  }
  if (world_rank() != 0) return;
  const Outcome<D>& first = outcomes.front();
  REQUIRE(first.particles.size() == scene.size());
  for (std::size_t i = 0; i < first.particles.size(); ++i) REQUIRE(first.particles.id[i] == i);
  CHECK(std::abs(first.mass - scene_mass) <= 1e-14 * scene_mass);
  for (std::size_t k = 1; k < outcomes.size(); ++k) {
    CAPTURE(k + 1);
    const Outcome<D>& o = outcomes[k];
    REQUIRE(o.particles.size() == scene.size());
    CHECK(first_difference(first.particles, o.particles) == scene.size());
    CHECK(same_bits(first.mass, o.mass));
    CHECK(same_bits(first.time, o.time));
    CHECK(o.halo > 0);
  }
  const double off = largest_difference(first.particles, one_process);
  CHECK(off < 1e-9);
  MESSAGE(scene.size() << " particles, " << steps << " steps: the same bits at 1 to "
                       << outcomes.size() << " ranks (halo " << outcomes.back().halo
                       << " particles at " << outcomes.size() << " ranks, "
                       << outcomes.back().migrations << " partitions); one process within " << off);
}

//! A 3D gas cube, jittered, with random velocities, densities and energies.
hvsph::Particles<hvsph::Space> gas_cube(int cells) {
  return test_support::lattice<hvsph::Space>(cells, 0.2, 1.0, 11);
}

//! The cube with interaction I; `tolerance` 1 repartitions at every check (every 4 steps).
template <class I>
void check_gas_cube(hvsph::Integrator integrator = hvsph::Integrator::ssp_rk2,
                    double tolerance = 1.10) {
  const auto scene = gas_cube(12);
  hvsph::SolverSettings settings;
  settings.reorder_every = 4;
  settings.integrator = integrator;
  const int steps = 12;
  using Domain = hvsph::MpiDomain<>;
  const auto make = [&](MPI_Comm comm) {
    return hvsph::Solver<hvsph::Space, hvsph::CubicBSpline, I, hvsph::IdealGas, Domain>(
        scene, {hvsph::IdealGas(1.4)}, I{}, settings, {}, {}, Domain(comm, tolerance, 4));
  };
  hvsph::Solver<hvsph::Space, hvsph::CubicBSpline, I, hvsph::IdealGas> alone(
      scene, {hvsph::IdealGas(1.4)}, I{}, settings);
  for (int k = 0; k < steps; ++k) alone.step();
  check_reproducible(scene, steps, make, in_id_order<hvsph::Space>(alone.particles()));
}

}  // namespace

TEST_CASE("a 3D gas cube gives the same bits on 1 to 4 ranks (reproducible mode)") {
  SUBCASE("standard") { check_gas_cube<hvsph::Standard<>>(); }
  SUBCASE("riemann2: a gradient pass, three halo reaches") { check_gas_cube<hvsph::Riemann2>(); }
  SUBCASE("leapfrog, repartitioned every 4 steps: the saved evaluation moves along") {
    check_gas_cube<hvsph::Standard<>>(hvsph::Integrator::leapfrog, 1.0);
  }
}

TEST_CASE("the fastest mode: one process's bits on 1 rank, its results to round-off on 2 to 4") {
  const auto scene = gas_cube(12);
  hvsph::SolverSettings settings;
  settings.reorder_every = 4;
  const int steps = 12;
  using I = hvsph::Standard<>;
  using Domain = hvsph::MpiDomain<hvsph::RankOrder::fastest>;
  const auto make = [&](MPI_Comm comm) {
    return hvsph::Solver<hvsph::Space, hvsph::CubicBSpline, I, hvsph::IdealGas, Domain>(
        scene, {hvsph::IdealGas(1.4)}, I{}, settings, {}, {}, Domain(comm, 1.10, 4));
  };
  hvsph::Solver<hvsph::Space, hvsph::CubicBSpline, I, hvsph::IdealGas> alone(
      scene, {hvsph::IdealGas(1.4)}, I{}, settings);
  for (int k = 0; k < steps; ++k) alone.step();
  const auto one_process = in_id_order<hvsph::Space>(alone.particles());
  for (int ranks = 1; ranks <= world_size(); ++ranks) {
    const auto o = run_on<hvsph::Space>(ranks, steps, make);
    if (world_rank() != 0) continue;
    CAPTURE(ranks);
    REQUIRE(o.particles.size() == scene.size());
    if (ranks == 1) {
      CHECK(first_difference(o.particles, one_process) == scene.size());
      CHECK(o.mass == alone.budget().mass);
    } else {
      const double off = largest_difference(o.particles, one_process);
      CHECK(off < 1e-9);
      MESSAGE(ranks << " ranks: within " << off << " of one process");
      // the budget of each rank's totals, added in rank order: one process's to round-off, within
      // the bound of a sum of n terms in another order, n ε (Higham 2002, §4.2)
      CHECK(std::abs(o.mass / alone.budget().mass - 1.0) <
            static_cast<double>(scene.size()) * std::numeric_limits<double>::epsilon());
    }
  }
}

TEST_CASE("a particle that goes bad on one rank stops every rank, naming it") {
  const auto scene = gas_cube(8);
  using I = hvsph::Standard<>;
  using Domain = hvsph::MpiDomain<>;
  hvsph::Solver<hvsph::Space, hvsph::CubicBSpline, I, hvsph::IdealGas, Domain> solver(
      scene, {hvsph::IdealGas(1.4)}, I{}, {}, {}, {}, Domain(MPI_COMM_WORLD));
  solver.step();
  const std::uint32_t bad_id = 77;
  int owner = -1;
  {
    auto& p = solver.modify_particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.id[i] == bad_id) {
        p.e[i] = std::nan("");
        owner = world_rank();
      }
    }
  }
  MPI_Allreduce(MPI_IN_PLACE, &owner, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  bool stopped = false;
  try {
    solver.step();
  } catch (const hvsph::SimulationFault& fault) {
    stopped = true;
    CHECK(fault.details().particle == bad_id);
    const std::string what = fault.what();
    if (world_rank() == owner) {
      CHECK(what.find("particle id 77") != std::string::npos);
    } else {
      CHECK(what.rfind("rank " + std::to_string(owner) + ": ", 0) == 0);
    }
    CHECK(fault.last_good<hvsph::Space>() != nullptr);
  }
  CHECK(stopped);
}

TEST_CASE("more ranks than particles is refused, naming the ranks") {
  hvsph::Particles<hvsph::Space> two;
  using V = hvsph::Space::Vector;
  two.add(V(0.0, 0.0, 0.0), V::Zero(), 1.0, 1.0, 1.0);
  two.add(V(1.0, 0.0, 0.0), V::Zero(), 1.0, 1.0, 1.0);
  using Domain = hvsph::MpiDomain<>;
  using S =
      hvsph::Solver<hvsph::Space, hvsph::CubicBSpline, hvsph::Standard<>, hvsph::IdealGas, Domain>;
  if (world_size() > 2) {
    CHECK_THROWS_WITH_AS(S(two, {hvsph::IdealGas(1.4)}, {}, {}, {}, {}, Domain(MPI_COMM_WORLD)),
                         doctest::Contains("ranks"), std::invalid_argument);
  }
}

TEST_CASE("every rank writes its piece and rank 0 the .pvtu (read back by check_pvtu.py)") {
  // mpi-output/cube-1.vtu from one rank, mpi-output/cube-<ranks>.pvtu from all of them
  const auto scene = gas_cube(8);
  using I = hvsph::Standard<>;
  using Domain = hvsph::MpiDomain<>;
  const std::filesystem::path dir = "mpi-output";
  if (world_rank() == 0) std::filesystem::create_directories(dir);
  MPI_Barrier(MPI_COMM_WORLD);
  for (const int ranks : {1, world_size()}) {
    with_ranks(ranks, [&](MPI_Comm comm) {
      hvsph::Solver<hvsph::Space, hvsph::CubicBSpline, I, hvsph::IdealGas, Domain> solver(
          scene, {hvsph::IdealGas(1.4)}, I{}, {}, {}, {}, Domain(comm));
      for (int k = 0; k < 5; ++k) solver.step();
      if (ranks == 1) {
        hvsph::write_vtu(dir / "cube-1.vtu", solver.particles(),
                         solver.pressures(solver.particles()));
      } else {
        hvsph::write_distributed_vtu(solver, dir / ("cube-" + std::to_string(ranks) + ".pvtu"));
      }
    });
  }
  if (world_rank() == 0) {
    CHECK(std::filesystem::exists(dir / "cube-1.vtu"));
    CHECK(std::filesystem::exists(dir / ("cube-" + std::to_string(world_size()) + ".pvtu")));
  }
}

TEST_CASE("a checkpoint written on 2 ranks resumes on 1 and on 4 ranks in the same bits") {
  const auto scene = gas_cube(8);
  hvsph::SolverSettings settings;
  settings.integrator = hvsph::Integrator::leapfrog;  // a saved evaluation in the checkpoint
  settings.reorder_every = 3;
  using I = hvsph::Riemann2;
  using Domain = hvsph::MpiDomain<>;
  using S = hvsph::Solver<hvsph::Space, hvsph::CubicBSpline, I, hvsph::IdealGas, Domain>;
  const std::vector<hvsph::IdealGas> gas{hvsph::IdealGas(1.4)};
  const auto make = [&](MPI_Comm comm) {
    return S(scene, gas, I{}, settings, {}, {}, Domain(comm, 1.10, 4));
  };
  const auto straight = run_on<hvsph::Space>(2, 12, make);  // the run not interrupted
  const std::filesystem::path file = "mpi-output/cube.ckp";
  if (world_rank() == 0) std::filesystem::create_directories(file.parent_path());
  MPI_Barrier(MPI_COMM_WORLD);
  with_ranks(2, [&](MPI_Comm comm) {
    S solver = make(comm);
    for (int k = 0; k < 6; ++k) solver.step();
    hvsph::write_distributed_checkpoint(file, solver, true);
    CHECK_THROWS_WITH_AS(hvsph::write_distributed_checkpoint(file, solver),
                         doctest::Contains("already exists"), std::runtime_error);
  });
  for (const int ranks : {1, world_size()}) {
    const auto resumed = run_on<hvsph::Space>(ranks, 6, [&](MPI_Comm comm) {
      return hvsph::restore_solver<S>(hvsph::read_checkpoint<hvsph::Space>(file), gas, I{},
                                      S::EffectList{}, S::UserBoundaries{}, Domain(comm, 1.10, 4));
    });
    if (world_rank() != 0) continue;
    CAPTURE(ranks);
    REQUIRE(resumed.particles.size() == scene.size());
    CHECK(first_difference(straight.particles, resumed.particles) == scene.size());
    CHECK(same_bits(straight.time, resumed.time));
  }
}

//! Sod's tube in 1D, 400 particles on the left, with 8 held at either end.
hvsph::Particles<hvsph::Line> held_tube() {
  using V = hvsph::Line::Vector;
  const int n = 400;
  const double dx = 1.0 / n, gamma = 1.4;
  hvsph::Particles<hvsph::Line> scene;
  for (int i = -8; i < n; ++i) scene.add(V((i + 0.5) * dx - 1.0), V(0.0), dx, 1.0, 2.5, 0, i < 0);
  for (int i = 0; i < n / 8 + 8; ++i) {
    scene.add(V((i + 0.5) * 8.0 * dx), V(0.0), dx, 0.125, 0.1 / ((gamma - 1.0) * 0.125), 1,
              i >= n / 8);
  }
  return scene;
}

TEST_CASE("a 1D shock tube with held ends gives the same bits on 1 to 4 ranks") {
  const auto scene = held_tube();
  const double gamma = 1.4;
  hvsph::SolverSettings settings;
  settings.eta = 1.45;
  using I = hvsph::Riemann2;
  using Domain = hvsph::MpiDomain<>;
  const int steps = 40;
  const auto make = [&](MPI_Comm comm) {
    return hvsph::Solver<hvsph::Line, hvsph::CubicBSpline, I, hvsph::IdealGas, Domain>(
        scene, {hvsph::IdealGas(gamma), hvsph::IdealGas(gamma)}, {}, settings, {}, {},
        Domain(comm, 1.0, 10));
  };
  hvsph::Solver<hvsph::Line, hvsph::CubicBSpline, I, hvsph::IdealGas> alone(
      scene, {hvsph::IdealGas(gamma), hvsph::IdealGas(gamma)}, {}, settings);
  for (int k = 0; k < steps; ++k) alone.step();
  check_reproducible(scene, steps, make, in_id_order<hvsph::Line>(alone.particles()));
}

TEST_CASE("the halo is exchanged with the ranks within reach only (1D: the next shares)") {
  // The tube's shares are segments in a row, each longer than the reach: a rank exchanges with
  // the ranks on either side, an end one with one rank.
  hvsph::SolverSettings settings;
  settings.eta = 1.45;
  using I = hvsph::Riemann2;
  using Domain = hvsph::MpiDomain<>;
  hvsph::Solver<hvsph::Line, hvsph::CubicBSpline, I, hvsph::IdealGas, Domain> solver(
      held_tube(), {hvsph::IdealGas(1.4), hvsph::IdealGas(1.4)}, {}, settings, {}, {},
      Domain(MPI_COMM_WORLD));
  solver.step();
  const auto& domain = solver.domain();
  unsigned long partners = domain.halo_ranks(), total = 0, most = 0;
  MPI_Allreduce(&partners, &total, 1, MPI_UNSIGNED_LONG, MPI_SUM, MPI_COMM_WORLD);
  MPI_Allreduce(&partners, &most, 1, MPI_UNSIGNED_LONG, MPI_MAX, MPI_COMM_WORLD);
  const auto ranks = static_cast<unsigned long>(domain.ranks());
  CHECK(most == std::min(2ul, ranks - 1));
  CHECK(total == 2 * (ranks - 1));
  if (ranks > 1) CHECK(domain.halo() > 0);
}

TEST_CASE(
    "the default team shares the node's cores among its ranks; a count the user sets stands") {
#if defined(_OPENMP)
  const int before = omp_get_max_threads();
  const bool following = hvsph::follows_machine_load();
  hvsph::follow_machine_load(false);  // the team: OpenMP's setting and the share alone
  const char* given = std::getenv("OMP_NUM_THREADS");
  const std::string saved = given ? given : "";
  unsetenv("OMP_NUM_THREADS");
  omp_set_num_threads(omp_get_num_procs());  // OpenMP's default, as if nothing had been set
  MPI_Comm node = MPI_COMM_NULL;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, world_rank(), MPI_INFO_NULL, &node);
  int on_node = 1;
  MPI_Comm_size(node, &on_node);
  MPI_Comm_free(&node);
  const int share = std::max(1, hvsph::detail::LoadAwareTeam::cores() / on_node);
  {
    const hvsph::MpiDomain<> domain(MPI_COMM_WORLD);
    CAPTURE(on_node);
    CHECK(hvsph::solver_threads() == std::min(omp_get_num_procs(), share));
    MESSAGE(on_node << " ranks on " << hvsph::detail::LoadAwareTeam::cores()
                    << " cores: OpenMP's default " << omp_get_num_procs() << ", the team "
                    << hvsph::solver_threads());
    omp_set_num_threads(omp_get_num_procs() + 1);  // the user's count, set afterwards, stands
    CHECK(hvsph::solver_threads() == omp_get_num_procs() + 1);
  }
  omp_set_num_threads(omp_get_num_procs());
  setenv("OMP_NUM_THREADS", "1", 1);  // a count the user gave: no share
  {
    const hvsph::MpiDomain<> domain(MPI_COMM_WORLD);
    CHECK(hvsph::solver_threads() == omp_get_num_procs());
  }
  if (given) {
    setenv("OMP_NUM_THREADS", saved.c_str(), 1);
  } else {
    unsetenv("OMP_NUM_THREADS");
  }
  omp_set_num_threads(before);
  hvsph::follow_machine_load(following);
#endif
}

TEST_CASE("an RZ two-material impact gives the same bits on 1 to 4 ranks (the axis ghosts)") {
  const auto& al2024 = hvsph::find_material("al2024-t4");
  const auto& al6061 = hvsph::find_material("al6061-t6");
  const auto scene = hvsph::impact_scene<hvsph::Axisymmetric>(
      hvsph::Cylinder{3.2, 1.6}, hvsph::Plate{0.8, 3.2}, 6.7, al2024, al6061, 0.1);
  hvsph::SolverSettings settings;
  settings.eta = 1.3;
  using I = hvsph::RiemannNoCohesion;
  const int steps = 24;
  const auto make = [&](MPI_Comm comm) {
    return hvsph::Solver<hvsph::Axisymmetric, hvsph::CubicBSpline, I, hvsph::MieGruneisen,
                         hvsph::MpiDomain<>>(scene, {al2024.eos(), al6061.eos()}, I{}, settings, {},
                                             {}, hvsph::MpiDomain<>(comm, 1.10, 8));
  };
  hvsph::Solver<hvsph::Axisymmetric, hvsph::CubicBSpline, I, hvsph::MieGruneisen> alone(
      scene, {al2024.eos(), al6061.eos()}, I{}, settings);
  for (int k = 0; k < steps; ++k) alone.step();
  check_reproducible(scene, steps, make, in_id_order<hvsph::Axisymmetric>(alone.particles()));
}

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  doctest::Context context(argc, argv);
  if (world_rank() != 0) context.setOption("out", "/dev/null");  // one report, rank 0's
  const int failed = context.run();
  int any = failed;
  MPI_Allreduce(&failed, &any, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  MPI_Finalize();
  return any;
}

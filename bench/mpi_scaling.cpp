// The MPI domain's cost and reproducibility (docs/performance.md, "Across ranks"): run under
// mpirun on the debris cloud 4-1289 (timed after first contact) or the 3D Sedov blast, it times
// `--steps` steps and prints one JSON line (rank 0): the wall time, particle·steps per second,
// per rank the particles, mean halo particles and neighbour pairs (which the scaling model of
// docs/performance.md rests on), the other ranks its halo was exchanged with (the mean over the
// steps and the most), the largest rank's pairs over the mean, the conservation of the
// run (every id once, mass, momentum), and a digest of every particle's final x, v, ρ, e and h in
// id order (the same digest at every rank count in the reproducible mode). bench/mpi-scaling.sh
// runs it interleaved.
//
//   mpirun -n R mpi_scaling [--mode reproducible|fastest|one-process] [--scene cloud|sedov]
//                           [--geometry rz|3d] [--spacing MM] [--steps K]
#include <hvsph/dimension/axisymmetric.hpp>
#include <hvsph/eos/ideal_gas.hpp>
#include <hvsph/interaction/standard.hpp>
#include <hvsph/scene/sedov.hpp>
#include <hvsph/dimension/cartesian.hpp>
#include <hvsph/eos/mie_gruneisen.hpp>
#include <hvsph/interaction/riemann_contact.hpp>
#include <hvsph/kernel/cubic_bspline.hpp>
#include <hvsph/material/library.hpp>
#include <hvsph/mpi.hpp>
#include <hvsph/scene/bodies.hpp>
#include <hvsph/scene/debris_cloud.hpp>
#include <hvsph/solver.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

struct Options {
  std::string mode = "reproducible";
  std::string scene = "cloud";
  std::string geometry = "3d";
  double spacing = 0.4;  // mm, the cloud's (the Sedov blast is SPH-EXA's 50³ lattice)
  int steps = 30;
};

Options parse(int argc, char** argv) {
  Options o;
  for (int k = 1; k < argc; ++k) {
    const std::string key = argv[k];
    if (k + 1 >= argc) throw std::invalid_argument("mpi_scaling: " + key + " needs a value");
    const std::string value = argv[++k];
    if (key == "--mode") {
      o.mode = value;
      if (value != "reproducible" && value != "fastest" && value != "one-process") {
        throw std::invalid_argument(
            "mpi_scaling: --mode must be reproducible, fastest or one-process, got " + value);
      }
    } else if (key == "--scene") {
      o.scene = value;
      if (value != "cloud" && value != "sedov") {
        throw std::invalid_argument("mpi_scaling: --scene must be cloud or sedov, got " + value);
      }
    } else if (key == "--geometry") {
      o.geometry = value;
      if (value != "rz" && value != "3d") {
        throw std::invalid_argument("mpi_scaling: --geometry must be rz or 3d, got " + value);
      }
    } else if (key == "--spacing") {
      o.spacing = std::stod(value);
      if (!(o.spacing > 0.0)) throw std::invalid_argument("mpi_scaling: --spacing must be > 0");
    } else if (key == "--steps") {
      o.steps = std::stoi(value);
      if (o.steps < 1) throw std::invalid_argument("mpi_scaling: --steps must be >= 1");
    } else {
      throw std::invalid_argument("mpi_scaling: unknown option " + key);
    }
  }
  return o;
}

//! Bytes a halo particle costs a stage: one value of every field of the store.
template <class P>
std::size_t bytes_per_particle(const P& p) {
  std::size_t bytes = 0;
  p.for_each_field([&](const char*, const auto& field) { bytes += sizeof(field[0]); });
  return bytes;
}

//! FNV-1a over the bytes of every particle's x, v, ρ, e and h (`p` in id order).
template <class P>
std::uint64_t digest(const P& p) {
  std::uint64_t hash = 1469598103934665603ull;
  const auto add = [&](const void* data, std::size_t bytes) {
    const auto* b = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < bytes; ++k) hash = (hash ^ b[k]) * 1099511628211ull;
  };
  for (std::size_t i = 0; i < p.size(); ++i) {
    add(p.x[i].data(), sizeof(p.x[i]));
    add(p.v[i].data(), sizeof(p.v[i]));
    add(&p.rho[i], sizeof(double));
    add(&p.e[i], sizeof(double));
    add(&p.h[i], sizeof(double));
  }
  return hash;
}

//! Every particle of the run, in id order, on rank 0.
template <class S>
auto all_particles(const S& solver) {
  if constexpr (S::distributed) {
    return solver.domain().gathered(solver.particles());
  } else {
    auto all = solver.particles();
    std::vector<std::uint32_t> order(all.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[all.id[i]] = static_cast<std::uint32_t>(i);
    all.permute(order);
    return all;
  }
}

//! Times o.steps steps of `solver` and prints what the file comment lists (rank 0).
template <class S>
void measure(const Options& o, int rank, int ranks, S& solver) {
  const auto initial = solver.budget();
  unsigned long total = solver.particles().size();
  if constexpr (S::distributed) {
    MPI_Allreduce(MPI_IN_PLACE, &total, 1, MPI_UNSIGNED_LONG, MPI_SUM, MPI_COMM_WORLD);
  }
  std::size_t halo_sum = 0, halo_ranks_sum = 0, halo_ranks_most = 0;
  MPI_Barrier(MPI_COMM_WORLD);
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < o.steps; ++k) {
    solver.step();
    if constexpr (S::distributed) {
      halo_sum += solver.domain().halo();
      halo_ranks_sum += solver.domain().halo_ranks();
      halo_ranks_most = std::max(halo_ranks_most, solver.domain().halo_ranks());
    }
  }
  MPI_Barrier(MPI_COMM_WORLD);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto final = solver.budget();
  const auto all = all_particles(solver);
  // per rank: owned particles, mean halo of the evaluations, directed pairs of the owned
  hvsph::NeighbourBuffer buffer;
  double pairs = 0.0;
  for (std::size_t i = 0; i < solver.particles().size(); ++i) {
    pairs += static_cast<double>(hvsph::neighbours_of(solver.search(), i, buffer).size());
  }
  if constexpr (S::Evaluator::pairs_once) pairs *= 2.0;
  double balance_after = 1.0, rebalances = 0.0;
  if constexpr (S::distributed) {
    balance_after = solver.domain().worst_balance_after_rebalance();
    rebalances = static_cast<double>(solver.domain().migrations()) - 1.0;
  }
  constexpr int columns = 5;
  const double mine[columns] = {
      static_cast<double>(solver.particles().size()), static_cast<double>(halo_sum) / o.steps,
      pairs, static_cast<double>(halo_ranks_sum) / o.steps, static_cast<double>(halo_ranks_most)};
  std::vector<double> per_rank(columns * static_cast<std::size_t>(ranks));
  MPI_Gather(mine, columns, MPI_DOUBLE, per_rank.data(), columns, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  if (rank != 0) return;
  double largest = 0.0, sum = 0.0;
  for (int r = 0; r < ranks; ++r) {
    largest = std::max(largest, per_rank[columns * r + 2]);
    sum += per_rank[columns * r + 2];
  }
  bool ids_once = all.size() == total;
  for (std::size_t i = 0; i < all.size(); ++i) ids_once = ids_once && all.id[i] == i;
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(digest(all)));
  // a momentum of the run: that of its whole energy carried by its whole mass
  const double momentum_scale =
      std::sqrt(2.0 * initial.mass * (initial.kinetic + initial.internal));
  // the axial momentum in RZ (the radial sum of ring momenta is not conserved), else the vector
  const double momentum_change = S::Dim::has_axis
                                     ? std::abs(final.momentum[0] - initial.momentum[0])
                                     : (final.momentum - initial.momentum).norm();
  std::ostringstream out;
  out << "{\"mode\": \"" << o.mode << "\", \"scene\": \"" << o.scene << "\", \"geometry\": \""
      << (o.scene == "sedov" ? "3d" : o.geometry) << "\", \"ranks\": " << ranks
      << ", \"spacing_mm\": " << o.spacing << ", \"particles\": " << total
      << ", \"steps\": " << o.steps << ", \"wall_s\": " << wall
      << ", \"particle_steps_per_s\": " << static_cast<double>(total) * o.steps / wall
      << ", \"halo_bytes_per_particle\": " << bytes_per_particle(solver.particles())
      << ", \"pair_imbalance_at_end\": " << (sum > 0.0 ? largest * ranks / sum : 1.0)
      << ", \"rebalances\": " << rebalances
      << ", \"worst_pair_imbalance_after_rebalance\": " << balance_after
      << ", \"ids_each_once\": " << (ids_once ? "true" : "false")
      << ", \"mass_change\": " << (final.mass - initial.mass) / initial.mass
      << ", \"momentum_change\": " << momentum_change / momentum_scale << ", \"digest\": \"" << hex
      << "\", \"per_rank\": [";
  for (int r = 0; r < ranks; ++r) {
    const double* row = per_rank.data() + columns * r;
    out << (r ? ", " : "") << "{\"particles\": " << row[0] << ", \"halo\": " << row[1]
        << ", \"pairs\": " << row[2] << ", \"halo_ranks\": " << row[3]
        << ", \"most_halo_ranks\": " << row[4] << "}";
  }
  out << "]}";
  std::cout << out.str() << std::endl;
}

//! The solver of a scene: the one-process Solver, or the same on Domain.
template <class D, class I, class E, class Domain, class P>
auto make_solver(P particles, std::vector<E> materials, const hvsph::SolverSettings& settings) {
  if constexpr (Domain::distributed) {
    return hvsph::Solver<D, hvsph::CubicBSpline, I, E, Domain>(
        std::move(particles), std::move(materials), I{}, settings, {}, {}, Domain(MPI_COMM_WORLD));
  } else {
    return hvsph::Solver<D, hvsph::CubicBSpline, I, E>(std::move(particles), std::move(materials),
                                                       I{}, settings);
  }
}

template <class Domain, class D>
void run_cloud(const Options& o, int rank, int ranks) {
  using I = hvsph::RiemannHybridNoCohesion;  // the debris clouds' default scheme
  hvsph::DebrisCloud shot = hvsph::debris_cloud_case("4-1289").scene;
  shot.spacing = o.spacing;
  auto solver = make_solver<D, I, hvsph::MieGruneisen, Domain>(
      hvsph::debris_cloud_particles<D>(shot),
      hvsph::debris_cloud_materials<hvsph::MieGruneisen>(shot), hvsph::debris_cloud_settings());
  solver.run_until(hvsph::debris_cloud_contact_time(shot));  // to first contact, untimed
  measure(o, rank, ranks, solver);
}

template <class Domain>
void run_sedov(const Options& o, int rank, int ranks) {
  using I = hvsph::Standard<>;
  const hvsph::SedovBlast sedov = hvsph::SedovBlast::sphexa_lattice();
  hvsph::SolverSettings settings;
  settings.eta = 1.42;  // about 95 neighbours, as SPH-EXA's test (bench/sedov_side_by_side.cpp)
  auto solver = make_solver<hvsph::Space, I, hvsph::IdealGas, Domain>(sedov.build<hvsph::Space>(),
                                                                      {sedov.eos()}, settings);
  measure(o, rank, ranks, solver);
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rank = 0, ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  int status = 0;
  try {
    const Options o = parse(argc, argv);
    const auto with_domain = [&]<class Domain>() {
      if (o.scene == "sedov") {
        run_sedov<Domain>(o, rank, ranks);
      } else if (o.geometry == "rz") {
        run_cloud<Domain, hvsph::Axisymmetric>(o, rank, ranks);
      } else {
        run_cloud<Domain, hvsph::Space>(o, rank, ranks);
      }
    };
    if (o.mode == "one-process") {
      if (ranks != 1) throw std::invalid_argument("mpi_scaling: --mode one-process runs on 1 rank");
      with_domain.template operator()<hvsph::OneProcess>();
    } else if (o.mode == "fastest") {
      with_domain.template operator()<hvsph::MpiDomain<hvsph::RankOrder::fastest>>();
    } else {
      with_domain.template operator()<hvsph::MpiDomain<>>();
    }
  } catch (const std::exception& e) {
    if (rank == 0) std::cerr << e.what() << '\n';
    status = 1;
  }
  MPI_Finalize();
  return status;
}

#pragma once
// The processes an example program runs on. Built with HVSPH_MPI (the examples then define
// HVSPH_EXAMPLES_MPI and link hvsph::mpi), a program started by `mpirun -n R` runs on R ranks,
// its particles split among them (MpiDomain in its fastest mode: on one rank the bits of a
// build without MPI); started alone it is one rank. Without HVSPH_MPI it is one process, and
// nothing here includes MPI.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <hvsph/io/checkpoint.hpp>
#include <hvsph/io/vtk.hpp>

#ifdef HVSPH_EXAMPLES_MPI
#include <hvsph/mpi.hpp>
#else
#include <hvsph/domain/one_process.hpp>
#endif

namespace hvsph_examples {

#ifdef HVSPH_EXAMPLES_MPI
//! The domain of the programs' solvers.
using ProgramDomain = hvsph::MpiDomain<hvsph::RankOrder::fastest>;

//! MPI for the life of main(): initialised at construction, finalised at destruction (also when
//! main returns early, e.g. after --help).
class ProgramRanks {
 public:
  ProgramRanks(int& argc, char**& argv) {
    // Started alone (no launcher's variables): Open MPI's singleton without the daemon it would
    // fork, whose start took 5 s in a fresh Debian root (every debris_cloud CLI test paid it).
    if (!std::getenv("OMPI_COMM_WORLD_SIZE") && !std::getenv("PMI_SIZE") &&
        !std::getenv("PMIX_RANK")) {
      setenv("OMPI_MCA_ess_singleton_isolated", "1", 0);  // (the user's own setting wins)
    }
    MPI_Init(&argc, &argv);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &ranks_);
  }
  ~ProgramRanks() { MPI_Finalize(); }
  ProgramRanks(const ProgramRanks&) = delete;
  ProgramRanks& operator=(const ProgramRanks&) = delete;

  int rank() const { return rank_; }
  int ranks() const { return ranks_; }
  //! Whether this process writes the run's shared outputs (summary, pictures, the series).
  bool writes() const { return rank_ == 0; }
  //! Before MPI starts: whether this process is the launcher's first (or started alone).
  static bool launched_first() {
    for (const char* rank : {"OMPI_COMM_WORLD_RANK", "PMIX_RANK", "PMI_RANK"}) {
      if (const char* value = std::getenv(rank)) return std::string(value) == "0";
    }
    return true;
  }
  //! `text` of rank 0 on every rank (an error found by rank 0 alone, say).
  static std::string from_first(std::string text) {
    int rank = 0, size = static_cast<int>(text.size());
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Bcast(&size, 1, MPI_INT, 0, MPI_COMM_WORLD);
    text.resize(static_cast<std::size_t>(size));
    MPI_Bcast(text.data(), size, MPI_CHAR, 0, MPI_COMM_WORLD);
    return text;
  }

 private:
  int rank_ = 0, ranks_ = 1;
};
#else
using ProgramDomain = hvsph::OneProcess;

class ProgramRanks {
 public:
  ProgramRanks(int&, char**&) {}
  int rank() const { return 0; }
  int ranks() const { return 1; }
  bool writes() const { return true; }
  static bool launched_first() { return true; }
  static std::string from_first(std::string text) { return text; }
};
#endif

//! A stream that writes nothing: where the ranks but rank 0 send what every rank would print.
inline std::ostream& no_output() {
  static std::ostream nothing(nullptr);
  return nothing;
}

//! The name of output `stem` number k: `<stem>_<kkkk>.vtu`, or on several ranks the
//! `<stem>_<kkkk>.pvtu` that joins their pieces (write_snapshot).
inline std::string snapshot_name(const char* stem, int k, int ranks) {
  char name[64];
  std::snprintf(name, sizeof name, ranks > 1 ? "%s_%04d.pvtu" : "%s_%04d.vtu", stem, k);
  return name;
}

//! The files a snapshot `file` (snapshot_name) is on disk: itself, and on several ranks each
//! rank's piece `<stem>_<rank>.vtu` beside it (hvsph::write_distributed_vtu).
inline std::vector<std::filesystem::path> snapshot_files(const std::filesystem::path& file,
                                                         int ranks) {
  std::vector<std::filesystem::path> files{file};
  for (int r = 0; r < ranks && ranks > 1; ++r) {
    files.push_back(file.parent_path() / (file.stem().string() + "_" + std::to_string(r) + ".vtu"));
  }
  return files;
}

//! The file a rank writes its last good state to.
inline std::string last_good_name(int rank, int ranks) {
  return ranks > 1 ? "last_good_" + std::to_string(rank) + ".vtu" : "last_good.vtu";
}

//! Every rank's particles on rank 0, in id order, when `solver`'s are split over several ranks
//! (a collective call; the other ranks get none); else nothing, and the caller uses the solver's
//! own (in memory order, so that a measurement sums as one process does).
template <class S>
std::optional<typename S::ParticleStore> gathered_if_split(const S& solver) {
  if constexpr (S::distributed) {
    if (solver.domain().ranks() > 1) return solver.domain().gathered(solver.particles());
  }
  return std::nullopt;
}

//! Writes the particles of `solver` to `file` (snapshot_name): one .vtu, or on several ranks
//! each rank's piece and rank 0's .pvtu (a collective call).
template <class S>
void write_snapshot(const S& solver, const std::filesystem::path& file,
                    const hvsph::VtuOptions& options) {
#ifdef HVSPH_EXAMPLES_MPI
  if constexpr (S::distributed) {
    if (solver.domain().ranks() > 1) {
      hvsph::write_distributed_vtu(solver, file, options);
      return;
    }
  }
#endif
  hvsph::write_vtu(file, solver.particles(), solver.pressures(solver.particles()), options);
}

//! Writes the checkpoint of `solver` to `file`: on several ranks every rank's state gathered
//! into one file of the one-process format, which restarts at any rank count (a collective
//! call).
template <class S>
void write_run_checkpoint(const std::filesystem::path& file, const S& solver, bool overwrite) {
#ifdef HVSPH_EXAMPLES_MPI
  if constexpr (S::distributed) {
    hvsph::write_distributed_checkpoint(file, solver, overwrite);
    return;
  }
#endif
  hvsph::write_checkpoint(file, solver, overwrite);
}

//! The sum of `mine` over the ranks of `solver` (a collective call on a distributed solver).
template <class S>
double summed_over_ranks([[maybe_unused]] const S& solver, double mine) {
  if constexpr (S::distributed) {
    return solver.domain().sum_over_ranks(mine);
  } else {
    return mine;
  }
}

//! The largest of `mine` over the ranks of `solver` (a collective call on a distributed solver).
template <class S>
double largest_over_ranks([[maybe_unused]] const S& solver, double mine) {
  if constexpr (S::distributed) {
    return solver.domain().max_over_ranks(mine);
  } else {
    return mine;
  }
}

}  // namespace hvsph_examples

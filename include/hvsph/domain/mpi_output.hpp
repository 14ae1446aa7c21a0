#pragma once
// Output of a distributed run (hvsph/mpi.hpp): each rank writes its own particles as one piece,
// and rank 0 the .pvtu that joins them, which a .pvd series lists like a .vtu; and checkpoints,
// one file of the one-process format, which restart at any rank count.
#include <filesystem>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

#include "hvsph/domain/mpi_domain.hpp"
#include "hvsph/io/checkpoint.hpp"
#include "hvsph/io/vtk.hpp"

namespace hvsph {

//! Writes the particles of `solver` (a Solver on an MpiDomain) as `<stem>_<rank>.vtu` beside
//! `pvtu_file` (stem: its name without the extension) on every rank, then, on rank 0,
//! `pvtu_file`, which joins the pieces (write_pvtu). A collective call: it returns, on every
//! rank, once every piece and the .pvtu are on disk.
template <class S>
void write_distributed_vtu(const S& solver, const std::filesystem::path& pvtu_file,
                           const VtuOptions& options = {}) {
  const auto& domain = solver.domain();
  const auto piece = [&](int rank) {
    std::filesystem::path file = pvtu_file;
    file.replace_filename(pvtu_file.stem().string() + "_" + std::to_string(rank) + ".vtu");
    return file;
  };
  const auto& p = solver.particles();
  const auto declared = write_vtu(piece(domain.rank()), p, solver.pressures(p), options);
  MPI_Barrier(domain.communicator());
  if (domain.rank() == 0) {
    std::vector<std::filesystem::path> pieces;
    for (int r = 0; r < domain.ranks(); ++r) pieces.push_back(piece(r));
    write_pvtu(pvtu_file, pieces, declared);
  }
  MPI_Barrier(domain.communicator());
}

//! Writes the state of `solver` (a Solver on an MpiDomain) to one checkpoint `file`, the format
//! of write_checkpoint: every rank's particles and saved evaluation gathered on rank 0 in the
//! order of ids, which writes it (on one rank: write_checkpoint's file). Read back with
//! read_checkpoint and restore_solver (effects, boundaries and an MpiDomain given), it restarts at
//! any rank count, and in one process. A collective call; throws std::runtime_error on every rank
//! if `file` exists and `overwrite` is false, or if rank 0 cannot write it.
template <class S>
void write_distributed_checkpoint(const std::filesystem::path& file, const S& solver,
                                  bool overwrite = false) {
  const auto& domain = solver.domain();
  if (domain.ranks() == 1) {  // write_checkpoint's file: its memory order continues as it was
    write_checkpoint(file, solver, overwrite);
    return;
  }
  auto particles = solver.particles();
  auto state = solver.state();
  if (state.has_rates()) {
    domain.gather(particles, 0, state.rates.drho, state.rates.dv, state.rates.de, state.signal,
                  state.pressure, state.sound_speed);
  } else {
    domain.gather(particles, 0);
  }
  state.next_order.resize(particles.size());
  std::iota(state.next_order.begin(), state.next_order.end(), 0u);
  std::string error;
  if (domain.rank() == 0) {
    try {
      detail::write_checkpoint_of(file, particles, solver.settings(), state, overwrite);
    } catch (const std::exception& e) {
      error = e.what();
      if (error.empty()) error = "write_checkpoint failed";
    }
  }
  error = domain.shared_text(0, error);
  if (!error.empty()) throw std::runtime_error(error);
}

}  // namespace hvsph

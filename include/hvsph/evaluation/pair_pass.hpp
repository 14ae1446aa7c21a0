#pragma once
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "hvsph/detail/openmp.hpp"

namespace hvsph {

//! Per-thread room for one particle's decoded neighbour indices (coded searches only).
using NeighbourBuffer = std::vector<std::uint32_t>;

//! The neighbours of i as a range of indices: a coded list (CellList) is decoded into
//! `buffer` first, in a loop of its own, so the pair loop runs over plain indices.
template <class S>
decltype(auto) neighbours_of(const S& search, std::size_t i, NeighbourBuffer& buffer) {
  if constexpr (requires { search.neighbours(i).decode_into(buffer); }) {
    return search.neighbours(i).decode_into(buffer);
  } else {
    return search.neighbours(i);
  }
}

//! The pairs the symmetric pass evaluates at i, in `buffer`: i's list when the search lists
//! each pair once (`pairs_once`), else its neighbours j > i (the lists are symmetric).
template <bool pairs_once, class S>
std::span<const std::uint32_t> owned_neighbours_of(const S& search, std::size_t i,
                                                   NeighbourBuffer& buffer) {
  if constexpr (pairs_once) {
    return search.neighbours(i).decode_into(buffer);
  } else if constexpr (requires { search.neighbours(i).decode_into(buffer); }) {
    std::size_t kept = 0;
    // in place, branch-free (later and earlier neighbours alternate): kept ≤ the read position
    for (const std::uint32_t j : search.neighbours(i).decode_into(buffer)) {
      buffer[kept] = j;
      kept += j > i;
    }
    return {buffer.data(), kept};
  } else {
    buffer.clear();
    for (const std::uint32_t j : search.neighbours(i)) {
      if (j > i) buffer.push_back(j);
    }
    return {buffer.data(), buffer.size()};
  }
}

//! How the symmetric pass splits the particles, in memory order: into blocks of equal size, at
//! least the largest |j - i| of the pairs it evaluates at i. A block then writes to itself and
//! its two neighbours only (to the next one only when every j > i), so the blocks of one
//! colour (index modulo 3, or 2) write to disjoint particles and run in parallel. Each particle
//! receives its pairs in an order fixed by the lists alone: the same bits for any number of
//! threads.
struct PassBlocks {
  std::size_t size;     //!< particles a block
  std::size_t colours;  //!< 3, or 2 when every j > i
  //! The blocks of n particles (the last one may be short).
  std::size_t count(std::size_t n) const { return (n + size - 1) / size; }
};

//! The PassBlocks of the n particles of `search`'s last build.
template <bool pairs_once, class S>
PassBlocks pass_blocks(const S& search, std::size_t n) {
  std::size_t forward = 0, backward = 0;               // largest j - i and i - j
  if constexpr (requires { search.index_reach(); }) {  // as the build recorded them
    const auto reach = search.index_reach();
    forward = reach.forward;
    // a full list holds each pair both ways, and the pass takes the j > i of them
    backward = pairs_once ? reach.backward : 0;
  } else {
    HVSPH_PRAGMA(omp parallel reduction(max : forward, backward) HVSPH_TEAM) {
      NeighbourBuffer buffer;
      HVSPH_PRAGMA(omp for schedule(static))
      for (std::size_t i = 0; i < n; ++i) {
        for (const std::uint32_t j : owned_neighbours_of<pairs_once>(search, i, buffer)) {
          forward = std::max<std::size_t>(forward, j > i ? j - i : 0);
          backward = std::max<std::size_t>(backward, j < i ? i - j : 0);
        }
      }
    }
  }
  constexpr std::size_t smallest = 64;
  return {std::max({forward, backward, smallest}), backward > 0 ? std::size_t{3} : std::size_t{2}};
}

//! Calls add_pairs_of(i, buffer) for every particle i < n, in the blocks and colours of
//! pass_blocks(): a call may add to the sums of i and of every j that i owns, and each particle
//! receives its pairs in an order the lists alone fix (the same bits for any thread count).
//! With OpenMP each block is a task, created colour by colour, that depends on the blocks it
//! writes to: two blocks that write to one particle (fewer than three blocks apart) run in the
//! order of their colours, as after a barrier between the colours, but a block need not wait for
//! the blocks of earlier colours that it shares no particle with (on the 10^5 lattice, 2 threads,
//! about half the waiting of the barriers; where a colour has under two blocks, as at 10^4 with
//! the summation density, a thread still waits: docs/performance-notes.md).
template <bool pairs_once, class S, class F>
void for_each_owner_in_blocks(const S& search, std::size_t n, F&& add_pairs_of) {
  const PassBlocks split = pass_blocks<pairs_once>(search, n);
  const std::size_t size = split.size, colours = split.colours;
  const std::size_t blocks = split.count(n);
  const auto add_block = [&](std::size_t b, NeighbourBuffer& buffer) {
    for (std::size_t i = b * size; i < std::min(n, (b + 1) * size); ++i) add_pairs_of(i, buffer);
  };
#if defined(_OPENMP)
  // written[b + 1]: block b's particles, which blocks b - 1 (with three colours), b and b + 1
  // write to
  std::vector<char> written(blocks + 2);
  std::vector<NeighbourBuffer> buffers;  // one decoding buffer per thread
  char* const w = written.data();
  HVSPH_PRAGMA(omp parallel HVSPH_TEAM) {
    HVSPH_PRAGMA(omp single) {
      buffers.resize(static_cast<std::size_t>(omp_get_num_threads()));
      for (std::size_t colour = 0; colour < colours; ++colour) {
        for (std::size_t b = colour; b < blocks; b += colours) {
          const std::size_t first = colours == 3 ? b : b + 1;  // the first block b writes to, + 1
          HVSPH_PRAGMA(omp task firstprivate(b) depend(inout : w[first], w[b + 1], w[b + 2]))
          add_block(b, buffers[static_cast<std::size_t>(omp_get_thread_num())]);
        }
      }
    }  // the single's barrier: every task done
  }
#else
  NeighbourBuffer buffer;
  for (std::size_t colour = 0; colour < colours; ++colour) {
    for (std::size_t b = colour; b < blocks; b += colours) add_block(b, buffer);
  }
#endif
}

}  // namespace hvsph

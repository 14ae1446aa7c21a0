#pragma once
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <numeric>
#include <span>
#include <stdexcept>
#include <vector>

#include "hvsph/concepts.hpp"
#include "hvsph/detail/capacity.hpp"
#include "hvsph/detail/openmp.hpp"
#include "hvsph/neighbour/neighbour_codes.hpp"

namespace hvsph {

//! Compressed neighbour lists: the neighbours of i are indices[offsets[i] .. offsets[i+1]).
struct NeighbourLists {
  std::vector<std::uint64_t> offsets{0};
  std::vector<std::uint32_t> indices;

  std::span<const std::uint32_t> of(std::size_t i) const {
    return {indices.data() + offsets[i], indices.data() + offsets[i + 1]};
  }
};

//! How far in memory order the listed pairs reach: the largest j - i and i - j over every i
//! and every j listed with it (0 if none). The solver's symmetric pass sizes its blocks by it.
struct IndexReach {
  std::size_t forward = 0;
  std::size_t backward = 0;
};

namespace detail {
//! Fills `lists` from a candidate generator: for_each_candidate(i, f) calls f(j) for every j that
//! may lie within reach of i; kept are j ≠ i with |x_j - x_i| < support·max(h_i, h_j). Two
//! parallel passes (count, then fill) keep the result independent of the thread count.
template <class Vector, class Candidates>
void fill_neighbour_lists(NeighbourLists& lists, const std::vector<Vector>& x,
                          const std::vector<double>& h, double support,
                          const Candidates& for_each_candidate) {
  const std::size_t n = x.size();
  std::vector<std::uint64_t> count(n + 1, 0);
  const auto within = [&](std::size_t i, std::size_t j) {
    const double reach = support * std::max(h[i], h[j]);
    return j != i && (x[j] - x[i]).squaredNorm() < reach * reach;
  };
  HVSPH_PARALLEL_FOR_DYNAMIC
  for (std::size_t i = 0; i < n; ++i) {
    std::uint64_t c = 0;
    for_each_candidate(i, [&](std::size_t j) { c += within(i, j); });
    count[i + 1] = c;
  }
  std::partial_sum(count.begin(), count.end(), count.begin());
  lists.offsets.assign(count.begin(), count.end());
  lists.indices.resize(lists.offsets[n]);
  HVSPH_PARALLEL_FOR_DYNAMIC
  for (std::size_t i = 0; i < n; ++i) {
    std::uint64_t k = lists.offsets[i];
    for_each_candidate(i, [&](std::size_t j) {
      if (within(i, j)) lists.indices[k++] = static_cast<std::uint32_t>(j);
    });
  }
}
}  // namespace detail

//! Cell-list neighbour search (Hockney & Eastwood 1988, §8-4) for smoothing lengths that may
//! differ by orders of magnitude (a shock tube of density ratio 1000, expanding debris).
//! Cells have the size support·median(h)/2, and particles are counting-sorted by cell;
//! `cell_order()` is that sort, which the solver applies to the particle arrays so that
//! neighbours are also neighbours in memory. Each particle i scans the cells within support·h_i
//! for the j with h_j ≤ h_i; the pairs where j has the larger h are the transpose of those lists.
//! So a particle of large h costs a wide scan, but it never widens the scan of the others.
//! build_pairs_once() lists each pair once and skips the transpose (the lists of a pass that
//! evaluates each pair once): with the particle of the larger h where the two differ by more than
//! the factor `close_h`, else with the one first in cell order (lists_pair_first). Each particle
//! then scans at support·close_h·h_i, and leaves out the cells at either end of a row that hold
//! no j it lists: a cell before it in cell order whose smallest h is not below h_i/close_h, and a
//! cell after it whose smallest h exceeds close_h·h_i. Where h varies by less than close_h
//! across a kernel, the cells before i are left out: about half of the scan.
//!
//! Cost: one pass over the candidates (each thread appends to its own buffer, and the buffers
//! are joined in particle order, so the lists do not depend on the thread count); the candidates
//! are read from a copy of x and h in cell order, so a scan walks memory forwards; the
//! transpose is merged into the same array in place. Buffers are kept between builds.
//!
//! Storage: the lists are 16-bit codes of index differences (neighbour/neighbour_codes.hpp),
//! about 2 bytes a pair instead of 4 while the particles are in cell order (in a shuffled order
//! most differences need an escape of 6 bytes); neighbours(i) decodes them as it is iterated.
template <Dimension D>
class CellList {
 public:
  using Vector = typename D::Vector;

  CellList() = default;
  //! A search whose codes hold index differences of at most `largest_difference` (1 .. 32767,
  //! the default being the most a code holds): a small value makes most entries escapes, for tests.
  explicit CellList(std::uint32_t largest_difference) : largest_difference_(largest_difference) {
    if (largest_difference < 1 || largest_difference > neighbour_codes::largest_difference) {
      throw std::invalid_argument("CellList: largest_difference must be in 1 .. 32767, got " +
                                  std::to_string(largest_difference));
    }
  }

  //! Finds every pair closer than support·max(h_i, h_j), listed with both particles.
  void build(const std::vector<Vector>& x, const std::vector<double>& h, double support) {
    build(x, h, support, false);
  }

  //! The same pairs, each listed once (with the particle lists_pair_first names). For a pass
  //! that evaluates each pair once for both particles (Solver's symmetric pass): half the codes,
  //! and no transpose.
  void build_pairs_once(const std::vector<Vector>& x, const std::vector<double>& h,
                        double support) {
    build(x, h, support, true);
  }

  //! Smoothing lengths that differ by at most this factor are close: build_pairs_once lists a
  //! pair of close h with the particle first in cell order, else with the one of larger h.
  static constexpr double close_h = 1.0625;
  //! The most cells a scan trims off each end of a row (build_pairs_once).
  static constexpr int trim_cells = 6;
  //! Whether build_pairs_once lists the pair (i, j) with i: h_i the larger by more than close_h,
  //! or the two close and i before j in cell order (`i_first`). Exactly one of (i, j) and (j, i).
  static constexpr bool lists_pair_first(double h_i, double h_j, bool i_first) {
    const bool i_larger = h_i > close_h * h_j, j_larger = h_j > close_h * h_i;
    return i_larger || (!j_larger && i_first);
  }

  //! Whether the last build listed each pair once (build_pairs_once) rather than twice.
  bool pairs_once() const { return pairs_once_; }

  //! Only the first part of build(): the cells and the counting sort of the particles into
  //! them (cell_order() valid; neighbours() empty until the next build).
  void sort_into_cells(const std::vector<Vector>& x, const std::vector<double>& h, double support) {
    order_.resize(x.size());
    clear_lists();
    if (x.empty()) return;
    bin(x, h, support);
    lists_.offsets.assign(x.size() + 1, 0);
    release_scratch();
  }

  //! Neighbours of particle i (valid after build): a range of particle indices, decoded as it
  //! is iterated; the narrow entries in cell order, then the transposed ones in increasing j.
  neighbour_codes::Range neighbours(std::size_t i) const { return lists_.of(i); }
  //! Particle indices in cell order (valid after build).
  std::span<const std::uint32_t> cell_order() const { return order_; }
  //! Number of list entries: directed neighbour pairs (after build_pairs_once, pairs).
  std::size_t pair_count() const { return lists_.entries; }
  //! The largest index distances of the last build's lists (recorded as they were written).
  IndexReach index_reach() const { return reach_; }
  //! Candidates the last build's scan tested for distance (its cost, for the benchmarks).
  std::size_t candidate_count() const { return candidates_; }
  //! Bytes of the search's own arrays (capacity: what a run keeps between builds).
  std::size_t memory_bytes() const {
    const auto bytes = [](const auto& v) { return detail::capacity_bytes(v); };
    std::size_t total = bytes(lists_.offsets) + bytes(lists_.codes) + bytes(cell_of_) +
                        bytes(cell_start_) + bytes(order_) + D::dims * bytes(sorted_x_[0]) +
                        bytes(sorted_h_) + bytes(position_) + bytes(narrow_length_) +
                        bytes(block_count_) + bytes(last_entry_);
    for (const auto& b : buffers_) total += bytes(b);
    for (const auto& r : scratch_) total += bytes(r);
    return total;
  }

 private:
  using Coordinates = std::array<std::int64_t, D::dims>;

  void build(const std::vector<Vector>& x, const std::vector<double>& h, double support,
             bool each_pair_once) {
    const std::size_t n = x.size();
    order_.resize(n);
    pairs_once_ = each_pair_once;
    if (n == 0) {
      clear_lists();
      return;
    }
    bin(x, h, support);
    if (each_pair_once) {
      summarise_cells();
      gather_narrow<true>(x, h, support);
    } else {
      gather_narrow<false>(x, h, support);
      merge_transpose(h);
      // the transposed entries are the narrow pairs reversed
      reach_.forward = reach_.backward = std::max(reach_.forward, reach_.backward);
    }
    release_scratch();
  }

  //! No lists, and what a build records about them reset.
  void clear_lists() {
    lists_ = CodedNeighbourLists{};
    reach_ = {};
    candidates_ = 0;
  }

  //! Particle j's narrow list (its first `length` codes), decoded into `buffer` (merge_transpose).
  std::span<const std::uint32_t> narrow_list(std::size_t j, std::uint64_t length,
                                             std::vector<std::uint32_t>& buffer) const {
    const std::uint16_t* begin = lists_.codes.data() + lists_.offsets[j];
    return neighbour_codes::Range(begin, begin + length).decode_into(buffer);
  }

  //! Cell size, grid, and the counting sort of the particles by linear cell index.
  void bin(const std::vector<Vector>& x, const std::vector<double>& h, double support) {
    const std::size_t n = x.size();
    sorted_h_.assign(h.begin(), h.end());
    std::nth_element(sorted_h_.begin(), sorted_h_.begin() + static_cast<std::ptrdiff_t>(n / 2),
                     sorted_h_.end());
    cell_size_ = 0.5 * support * sorted_h_[n / 2];
    inverse_cell_size_ = 1.0 / cell_size_;
    const double h_max = *std::max_element(h.begin(), h.end());
    if (!(cell_size_ > 0.0) || !std::isfinite(support * h_max)) {
      throw std::invalid_argument("CellList::build: support * h must be finite and > 0");
    }
    lower_ = x[0];
    Vector upper = x[0];
    for (const Vector& p : x) {
      lower_ = lower_.cwiseMin(p);
      upper = upper.cwiseMax(p);
    }
    std::uint64_t cells = 1;
    for (int d = 0; d < D::dims; ++d) {
      extent_[d] = static_cast<std::int64_t>((upper[d] - lower_[d]) / cell_size_) + 1;
      cells *= static_cast<std::uint64_t>(extent_[d]);
    }
    // Cells are 32-bit indices; particles too, and their differences j - i 32-bit signed.
    if (cells >= std::numeric_limits<std::uint32_t>::max() ||
        n > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max())) {
      throw std::invalid_argument(
          "CellList::build: the grid needs " + std::to_string(cells) + " cells for " +
          std::to_string(n) +
          " particles; at most 2^32 - 2 cells and 2^31 - 1 particles are supported");
    }
    cell_of_.resize(n);
    HVSPH_PARALLEL_FOR
    for (std::size_t i = 0; i < n; ++i) {
      cell_of_[i] = static_cast<std::uint32_t>(linear_cell(cell_coordinates(x[i])));
    }
    cell_start_.assign(cells + 1, 0);
    for (std::size_t i = 0; i < n; ++i) ++cell_start_[cell_of_[i] + 1];
    std::partial_sum(cell_start_.begin(), cell_start_.end(), cell_start_.begin());
    // Stable scatter: within a cell, particles keep their index order.
    for (std::size_t i = 0; i < n; ++i)
      order_[cell_start_[cell_of_[i]]++] = static_cast<std::uint32_t>(i);
    // The scatter advanced every start to the next cell's; shift back.
    for (std::uint64_t c = cells; c > 0; --c) cell_start_[c] = cell_start_[c - 1];
    cell_start_[0] = 0;
    for (auto& coordinate : sorted_x_) coordinate.resize(n);
    HVSPH_PARALLEL_FOR
    for (std::size_t k = 0; k < n; ++k) {
      for (int d = 0; d < D::dims; ++d) sorted_x_[static_cast<std::size_t>(d)][k] = x[order_[k]][d];
      sorted_h_[k] = h[order_[k]];
    }
  }

  //! Each non-empty cell's smallest h, by which the scans of build_pairs_once leave out the
  //! cells that hold no j they list, and each particle's position in cell order. Work and pages
  //! touched in proportion to the particles, not the cells (a debris cloud's grid is mostly
  //! empty): an empty cell's entry is never written nor read.
  void summarise_cells() {
    const std::size_t n = order_.size(), cells = cell_start_.size() - 1;
    cell_min_h_ = std::make_unique_for_overwrite<double[]>(cells);  // not zeroed
    position_.resize(n);
    HVSPH_PARALLEL_FOR
    for (std::size_t k = 0; k < n; ++k) {
      position_[order_[k]] = static_cast<std::uint32_t>(k);
      const std::uint32_t c = cell_of_[order_[k]];
      if (k == cell_start_[c]) {  // the cell's first particle sums it
        double min_h = sorted_h_[k];
        for (std::uint32_t q = cell_start_[c] + 1; q < cell_start_[c + 1]; ++q)
          min_h = std::min(min_h, sorted_h_[q]);
        cell_min_h_[c] = min_h;
      }
    }
  }

  //! Narrow lists: for each i the j with h_j ≤ h_i within support·h_i (for pairs_once, the j
  //! that lists_pair_first gives i, within support·max(h_i, h_j)), in one pass over the candidates,
  //! in cell order and coded as one run. Each thread takes a contiguous block of particles and
  //! writes into its own region of the code array, sized from the same block's codes in the last
  //! build (+1/16); the regions are then closed up in block order, so the lists do not depend on
  //! the thread count and need no second array. A block that outgrows its region continues in a
  //! spill buffer.
  template <bool pairs_once>
  void gather_narrow(const std::vector<Vector>& x, const std::vector<double>& h, double support) {
    const std::size_t n = x.size();
    lists_.offsets.resize(n + 1);
    lists_.offsets[0] = 0;
    const std::size_t blocks =
        std::min<std::size_t>(n, static_cast<std::size_t>(detail::team_threads()));
    if (last_block_total_.size() != blocks) last_block_total_.assign(blocks, 0);
    std::vector<std::uint64_t> region_start(blocks + 1, 0);
    for (std::size_t b = 0; b < blocks; ++b) {
      region_start[b + 1] = region_start[b] + last_block_total_[b] + last_block_total_[b] / 16 + 64;
    }
    lists_.codes.resize(region_start[blocks]);
    buffers_.resize(blocks);
    scratch_.resize(blocks);
    std::vector<std::uint64_t> in_region(blocks, 0), spilled(blocks, 0), entries(blocks, 0);
    std::vector<std::uint64_t> candidates(blocks, 0);
    std::vector<IndexReach> reach_of_block(blocks);
    const std::uint32_t largest_difference = largest_difference_;
    HVSPH_PARALLEL_FOR_BLOCKS
    for (std::size_t block = 0; block < blocks; ++block) {
      const std::size_t begin = n * block / blocks;
      const std::size_t end = n * (block + 1) / blocks;
      std::uint16_t* const region = lists_.codes.data() + region_start[block];
      const std::size_t room = region_start[block + 1] - region_start[block];
      std::vector<std::uint16_t>& spill = buffers_[block];
      std::vector<std::uint32_t>& found = scratch_[block];  // i's neighbours
      bool spilling = false;
      std::size_t kept = 0;  // codes written to the region, or to the spill once spilling
      std::uint64_t block_entries = 0, block_candidates = 0;
      IndexReach block_reach;
      const std::uint32_t* order = order_.data();
      const double* sorted_h = sorted_h_.data();
      std::array<const double*, D::dims> sorted_x{};
      for (std::size_t d = 0; d < static_cast<std::size_t>(D::dims); ++d)
        sorted_x[d] = sorted_x_[d].data();
      for (std::size_t i = begin; i < end; ++i) {
        std::size_t count = 0;
        // a copy on purpose: the scan below executes fewer instructions than through x[i]
        const Vector xi = x[i];  // NOLINT(performance-unnecessary-copy-initialization)
        const double hi = h[i];
        const double reach = support * hi;
        const double reach2 = reach * reach;
        const auto self = static_cast<std::uint32_t>(i);  // the lambda reloaded i per candidate
        // pairs_once: i lists j of h up to close_h·h_i (lists_pair_first), which it finds by a
        // scan at support·close_h·h_i, and the cells of j it may list
        [[maybe_unused]] const std::uint32_t i_position = pairs_once ? position_[i] : 0;
        [[maybe_unused]] const double h_above = close_h * hi;
        const auto may_list = [&](std::uint64_t c) {  // cell c may hold a j that i lists
          if (cell_start_[c] == cell_start_[c + 1]) return false;  // empty
          const double min_h = cell_min_h_[c];
          // a cell before i: only j with close_h·h_j < h_i; else any j but those of h_j >
          // close_h·h_i
          return cell_start_[c + 1] <= i_position ? close_h * min_h < hi : min_h <= h_above;
        };
        const double scan_reach = pairs_once ? support * h_above : reach;
        visit_rows(xi, scan_reach, [&](std::uint64_t first_cell, std::uint64_t last_cell) {
          if constexpr (pairs_once) {
            // The row trimmed at each end by at most trim_cells cells that hold no listed j: a
            // kernel's row has a few cells, while a wide scan's row across a sparse grid (a
            // debris cloud in vacuum) has many empty ones, whose candidates cost nothing anyway.
            for (int t = 0; t < trim_cells && first_cell <= last_cell && !may_list(first_cell); ++t)
              ++first_cell;
            if (first_cell > last_cell) return;
            for (int t = 0; t < trim_cells && last_cell > first_cell && !may_list(last_cell); ++t)
              --last_cell;
          }
          const std::uint32_t k_begin = cell_start_[first_cell], k_end = cell_start_[last_cell + 1];
          block_candidates += k_end - k_begin;
          if (found.size() < count + (k_end - k_begin)) {
            found.resize(std::max<std::size_t>(2 * found.size(), count + (k_end - k_begin)));
          }
          // A branch-free compaction of the candidates within reach (r2 summed from its first
          // term, the same bits as from 0).
          std::uint32_t* const out = found.data();
          for (std::uint32_t k = k_begin; k < k_end; ++k) {
            const double first = sorted_x[0][k] - xi[0];
            double r2 = first * first;
            for (std::size_t d = 1; d < static_cast<std::size_t>(D::dims); ++d) {
              const double delta = sorted_x[d][k] - xi[static_cast<Eigen::Index>(d)];
              r2 += delta * delta;
            }
            const std::uint32_t j = order[k];
            const double hj = sorted_h[k];
            out[count] = j;
            if constexpr (pairs_once) {  // i's pair, within support·max(h_i, h_j)
              const double pair_reach = support * std::max(hi, hj);
              count += static_cast<std::size_t>(lists_pair_first(hi, hj, k > i_position)) &
                       static_cast<std::size_t>(r2 < pair_reach * pair_reach);
            } else {
              count += static_cast<std::size_t>(hj <= hi) & static_cast<std::size_t>(r2 < reach2) &
                       static_cast<std::size_t>(j != self);
            }
          }
        });
        // j - i, signed 32-bit (n < 2^31) so that the compiler vectorises the two reductions
        std::int32_t ahead = 0, behind = 0;
        for (std::size_t q = 0; q < count; ++q) {
          const auto d = static_cast<std::int32_t>(found[q] - static_cast<std::uint32_t>(i));
          ahead = std::max(ahead, d);
          behind = std::min(behind, d);
        }
        block_reach.forward =
            std::max<std::size_t>(block_reach.forward, static_cast<std::size_t>(ahead));
        block_reach.backward = std::max<std::size_t>(
            block_reach.backward, static_cast<std::size_t>(-static_cast<std::int64_t>(behind)));
        const std::size_t most = neighbour_codes::escape_size * count;
        if (!spilling && kept + most > room) {  // continue in the spill buffer
          in_region[block] = kept;
          spilling = true;
          kept = 0;
        }
        if (spilling && kept + most > spill.size()) {
          spill.resize(std::max<std::size_t>(spill.size() + spill.size() / 4, kept + most));
        }
        std::uint16_t* const out_begin = (spilling ? spill.data() : region) + kept;
        const std::uint16_t* const out =
            neighbour_codes::put_run(out_begin, found.data(), count, largest_difference);
        const auto written = static_cast<std::size_t>(out - out_begin);
        kept += written;
        block_entries += count;
        lists_.offsets[i + 1] = written;  // a count for now
      }
      if (spilling)
        spilled[block] = kept;
      else
        in_region[block] = kept;
      entries[block] = block_entries;
      candidates[block] = block_candidates;
      reach_of_block[block] = block_reach;
    }
    std::partial_sum(lists_.offsets.begin(), lists_.offsets.end(), lists_.offsets.begin());
    lists_.entries = std::accumulate(entries.begin(), entries.end(), std::size_t{0});
    candidates_ = std::accumulate(candidates.begin(), candidates.end(), std::size_t{0});
    reach_ = {};
    for (const IndexReach& r : reach_of_block) {
      reach_.forward = std::max(reach_.forward, r.forward);
      reach_.backward = std::max(reach_.backward, r.backward);
    }
    // Close up the regions (each moves left: no block outgrew its region) or, after a spill,
    // assemble the lists anew.
    bool any_spill = false;
    for (std::size_t b = 0; b < blocks; ++b) {
      last_block_total_[b] = in_region[b] + spilled[b];
      any_spill = any_spill || spilled[b] > 0;
    }
    if (!any_spill) {
      std::uint64_t at = 0;
      for (std::size_t b = 0; b < blocks; ++b) {
        const auto from = lists_.codes.begin() + static_cast<std::ptrdiff_t>(region_start[b]);
        std::copy(from, from + static_cast<std::ptrdiff_t>(in_region[b]),
                  lists_.codes.begin() + static_cast<std::ptrdiff_t>(at));
        at += in_region[b];
      }
      lists_.codes.resize(at);
    } else {
      std::vector<std::uint16_t> joined;
      joined.reserve(lists_.offsets[n] + lists_.offsets[n] / 16 + 64 * blocks);
      for (std::size_t b = 0; b < blocks; ++b) {
        const auto from = lists_.codes.begin() + static_cast<std::ptrdiff_t>(region_start[b]);
        joined.insert(joined.end(), from, from + static_cast<std::ptrdiff_t>(in_region[b]));
        joined.insert(joined.end(), buffers_[b].begin(),
                      buffers_[b].begin() + static_cast<std::ptrdiff_t>(spilled[b]));
        std::vector<std::uint16_t>().swap(buffers_[b]);
      }
      lists_.codes.swap(joined);
    }
  }

  //! Frees what only a build needs (a few bytes per particle; reallocated by the next build).
  void release_scratch() {
    for (auto& coordinate : sorted_x_) std::vector<double>().swap(coordinate);
    std::vector<double>().swap(sorted_h_);
    std::vector<std::uint32_t>().swap(cell_of_);
    cell_min_h_.reset();
    std::vector<std::uint32_t>().swap(position_);
    std::vector<std::uint32_t>().swap(narrow_length_);
    std::vector<std::uint32_t>().swap(block_count_);
    std::vector<std::uint32_t>().swap(last_entry_);
    for (auto& r : scratch_) std::vector<std::uint32_t>().swap(r);
  }

  //! lists(i) = narrow(i) followed by every j with h_j > h_i that has i in narrow(j), in
  //! increasing j, merged into the same array in place. The j are split into contiguous blocks,
  //! one per thread; each block's entries of i are a run of their own (so a block codes them
  //! without the others': last_entry_ keeps the j each block gave i last), counted, then written
  //! into slots that follow the earlier blocks' (per-block counts), so the lists are the serial
  //! transpose's for any thread count.
  void merge_transpose(const std::vector<double>& h) {
    const std::size_t n = h.size();
    const auto [h_min, h_max] = std::minmax_element(h.begin(), h.end());
    if (*h_min == *h_max) return;  // no pair of unequal h: the narrow lists are complete
    const std::size_t blocks =
        std::min<std::size_t>(n, static_cast<std::size_t>(detail::team_threads()));
    const std::uint32_t largest_difference = largest_difference_;
    // narrow_length_[j]: j's narrow codes (the whole list, until the merge)
    narrow_length_.resize(n);
    HVSPH_PARALLEL_FOR
    for (std::size_t j = 0; j < n; ++j) {
      narrow_length_[j] = static_cast<std::uint32_t>(lists_.offsets[j + 1] - lists_.offsets[j]);
    }
    constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();
    block_count_.assign(blocks * n, 0);    // block_count_[b n + i]: codes of i from block b
    last_entry_.assign(blocks * n, none);  // last_entry_[b n + i]: the last j block b gave i
    std::uint64_t total_entries = 0;
    HVSPH_PRAGMA(omp parallel for schedule(static, 1) reduction(+ : total_entries) HVSPH_TEAM)
    for (std::size_t b = 0; b < blocks; ++b) {
      std::uint32_t* count = block_count_.data() + b * n;
      std::uint32_t* last = last_entry_.data() + b * n;
      std::vector<std::uint32_t>& buffer = scratch_[b];
      for (std::size_t j = n * b / blocks; j < n * (b + 1) / blocks; ++j) {
        const auto jj = static_cast<std::uint32_t>(j);
        for (const std::uint32_t i : narrow_list(j, narrow_length_[j], buffer)) {
          // branch-free: about half the pairs of a real scene are transposed, at random
          const bool transposed = h[j] > h[i];
          const std::uint32_t previous = last[i];
          const auto codes = static_cast<std::uint32_t>(
              neighbour_codes::size(jj, previous, previous == none, largest_difference));
          count[i] += transposed ? codes : 0;
          last[i] = transposed ? jj : previous;
          total_entries += static_cast<std::uint64_t>(transposed);
        }
      }
    }
    if (total_entries == 0) return;  // no pair of unequal h: the narrow lists are complete
    lists_.entries += total_entries;
    // added[i]: codes i gains; block_count_ becomes each block's first slot after i's narrow list
    std::vector<std::uint32_t> added(n);
    std::uint64_t total_added = 0;
    HVSPH_PRAGMA(omp parallel for schedule(static) reduction(+ : total_added) HVSPH_TEAM)
    for (std::size_t i = 0; i < n; ++i) {
      std::uint32_t sum = 0;
      for (std::size_t b = 0; b < blocks; ++b) {
        const std::uint32_t c = block_count_[b * n + i];
        block_count_[b * n + i] = sum;
        sum += c;
      }
      added[i] = sum;
      total_added += sum;
    }
    // Move each narrow list to its final place, last first (final offsets are never smaller).
    const std::size_t narrow_size = lists_.codes.size();
    lists_.codes.resize(narrow_size + total_added);
    std::uint64_t shift = total_added;
    for (std::size_t i = n; i-- > 0;) {
      const std::uint64_t begin = lists_.offsets[i], end = lists_.offsets[i + 1];
      shift -= added[i];
      std::copy_backward(lists_.codes.begin() + static_cast<std::ptrdiff_t>(begin),
                         lists_.codes.begin() + static_cast<std::ptrdiff_t>(end),
                         lists_.codes.begin() + static_cast<std::ptrdiff_t>(end + shift));
      lists_.offsets[i + 1] = end + shift + added[i];
    }
    // The narrow list of j sits at [offsets[j], offsets[j] + narrow_length_[j]); its transposed
    // codes follow, block b's from slot block_count_[b n + i] on.
    std::fill(last_entry_.begin(), last_entry_.end(), none);
    HVSPH_PRAGMA(omp parallel for schedule(static, 1) HVSPH_TEAM)
    for (std::size_t b = 0; b < blocks; ++b) {
      std::uint32_t* slot = block_count_.data() + b * n;
      std::uint32_t* last = last_entry_.data() + b * n;
      std::vector<std::uint32_t>& buffer = scratch_[b];
      for (std::size_t j = n * b / blocks; j < n * (b + 1) / blocks; ++j) {
        const auto jj = static_cast<std::uint32_t>(j);
        for (const std::uint32_t i : narrow_list(j, narrow_length_[j], buffer)) {
          if (h[j] > h[i]) {
            std::uint16_t* const out =
                lists_.codes.data() + lists_.offsets[i] + narrow_length_[i] + slot[i];
            slot[i] += static_cast<std::uint32_t>(
                neighbour_codes::put(out, jj, last[i], last[i] == none, largest_difference) - out);
            last[i] = jj;
          }
        }
      }
    }
  }

  //! The cell of a particle (every particle lies inside the grid; clamped against round-off).
  Coordinates cell_coordinates(const Vector& p) const {
    Coordinates c{};
    for (int d = 0; d < D::dims; ++d)
      c[d] = std::clamp<std::int64_t>(cell_index(p[d], d), 0, extent_[d] - 1);
    return c;
  }

  std::uint64_t linear_cell(const Coordinates& c) const {
    std::uint64_t index = 0;
    for (int d = D::dims - 1; d >= 0; --d) {
      index = index * static_cast<std::uint64_t>(extent_[d]) + static_cast<std::uint64_t>(c[d]);
    }
    return index;
  }

  //! Calls f(first, last) for every row of cells that holds points within `reach` of x: the
  //! cells first .. last differ in the first coordinate only, so they are consecutive in the
  //! linear index and their particles consecutive in cell order. Rows whose distance from x
  //! across the other coordinates exceeds `reach` are skipped, and each row is trimmed to the
  //! cells the remaining reach can touch: the scan covers the sphere, not its bounding box.
  //! The reach is widened by a relative 1e-9, far more than the rounding of the cell bounds, the
  //! square root and scan_index: the rows only ever hold more cells than they need, never fewer.
  template <class F>
  void visit_rows(const Vector& x, double exact_reach, F&& f) const {
    const double reach = exact_reach * (1.0 + 1e-9);
    Coordinates lo{}, hi{};
    for (int d = 0; d < D::dims; ++d) {
      lo[d] = std::max<std::int64_t>(scan_index(x[d] - reach, d), 0);
      hi[d] = std::min<std::int64_t>(scan_index(x[d] + reach, d), extent_[d] - 1);
    }
    const double reach2 = reach * reach;
    Coordinates q = lo;
    while (true) {
      // squared distance from x to the row's cells across coordinates 1 .. dims-1
      double across2 = 0.0;
      for (int d = 1; d < D::dims; ++d) {
        const double cell_lo = lower_[d] + static_cast<double>(q[d]) * cell_size_;
        const double gap = std::max({0.0, cell_lo - x[d], x[d] - (cell_lo + cell_size_)});
        across2 += gap * gap;
      }
      if (across2 < reach2) {
        const double along = std::sqrt(reach2 - across2);
        const std::int64_t first = std::max(lo[0], scan_index(x[0] - along, 0));
        const std::int64_t last = std::min(hi[0], scan_index(x[0] + along, 0));
        if (first <= last) {
          Coordinates row = q;
          row[0] = first;
          const std::uint64_t start = linear_cell(row);
          f(start, start + static_cast<std::uint64_t>(last - first));
        }
      }
      int d = 1;
      while (d < D::dims && ++q[d] > hi[d]) {
        q[d] = lo[d];
        ++d;
      }
      if (d >= D::dims) break;
    }
  }

  //! Cell index of coordinate value v along d, unclamped. It truncates toward 0, which differs
  //! from the floor only below the grid, where every caller clamps the index to 0 anyway.
  std::int64_t cell_index(double v, int d) const {
    return static_cast<std::int64_t>((v - lower_[d]) / cell_size_);
  }
  //! cell_index by a multiplication, which may differ from it by one where v lies within
  //! rounding of a cell bound: for the bounds of a scan only (visit_rows), which has a margin.
  std::int64_t scan_index(double v, int d) const {
    return static_cast<std::int64_t>((v - lower_[d]) * inverse_cell_size_);
  }

  double cell_size_ = 0.0;
  double inverse_cell_size_ = 0.0;
  Vector lower_ = Vector::Zero();
  Coordinates extent_{};
  std::vector<std::uint32_t> cell_of_;
  std::vector<std::uint32_t> cell_start_;
  std::vector<std::uint32_t> order_;
  std::array<std::vector<double>, D::dims> sorted_x_;  //!< x in cell order, by coordinate
  std::vector<double> sorted_h_;                       //!< h in cell order
  std::unique_ptr<double[]> cell_min_h_;  //!< each non-empty cell's smallest h (a build only)
  std::vector<std::uint32_t> position_;   //!< each particle's place in cell order (a build)
  std::vector<std::vector<std::uint16_t>> buffers_;  //!< spill buffers, one per block (rarely used)
  std::vector<std::vector<std::uint32_t>> scratch_;  //!< one particle's neighbours, per block
  std::vector<std::uint64_t> last_block_total_;      //!< each block's count in the last build
  std::vector<std::uint32_t> narrow_length_;  //!< codes of each narrow list (merge_transpose)
  std::vector<std::uint32_t> block_count_;    //!< per block and particle (merge_transpose)
  std::vector<std::uint32_t> last_entry_;     //!< per block and particle (merge_transpose)
  std::uint32_t largest_difference_ = neighbour_codes::largest_difference;
  bool pairs_once_ = false;
  IndexReach reach_;
  std::size_t candidates_ = 0;
  CodedNeighbourLists lists_;
};

//! O(N²) search with the same contract as CellList: the reference for tests.
template <Dimension D>
class BruteForceSearch {
 public:
  using Vector = typename D::Vector;
  void build(const std::vector<Vector>& x, const std::vector<double>& h, double support) {
    order_.resize(x.size());
    std::iota(order_.begin(), order_.end(), 0u);
    detail::fill_neighbour_lists(lists_, x, h, support, [&](std::size_t, auto&& f) {
      for (std::size_t j = 0; j < x.size(); ++j) f(j);
    });
  }
  std::span<const std::uint32_t> neighbours(std::size_t i) const { return lists_.of(i); }
  std::span<const std::uint32_t> cell_order() const { return order_; }
  std::size_t pair_count() const { return lists_.indices.size(); }

 private:
  std::vector<std::uint32_t> order_;
  NeighbourLists lists_;
};

}  // namespace hvsph

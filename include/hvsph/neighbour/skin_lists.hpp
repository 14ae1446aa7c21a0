#pragma once
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numeric>
#include <span>
#include <utility>
#include <vector>

#include "hvsph/concepts.hpp"
#include "hvsph/detail/capacity.hpp"
#include "hvsph/detail/openmp.hpp"
#include "hvsph/neighbour/cell_list.hpp"
#include "hvsph/neighbour/neighbour_codes.hpp"

namespace hvsph {

namespace detail {
//! What the relative-displacement test of SkinLists knows of one cell of its grid: the box of
//! its particles' displacements since the lists were built, the smallest smoothing length they
//! were built with, and the largest growth h/h_built among them.
template <int dims>
struct DisplacementCell {
  std::array<double, dims> low;
  std::array<double, dims> high;
  double smallest_built_h = std::numeric_limits<double>::infinity();
  double largest_growth = 0.0;

  DisplacementCell() {
    low.fill(std::numeric_limits<double>::infinity());
    high.fill(-std::numeric_limits<double>::infinity());
  }
  bool empty() const { return !(largest_growth > 0.0); }
};

//! The diameter of the union of two cells' displacement boxes: a bound of |d_i - d_j| for every
//! i of one and j of the other.
template <int dims>
double union_diameter(const DisplacementCell<dims>& a, const DisplacementCell<dims>& b) {
  double sum = 0.0;
  for (int d = 0; d < dims; ++d) {
    const auto k = static_cast<std::size_t>(d);
    const double extent = std::max(a.high[k], b.high[k]) - std::min(a.low[k], b.low[k]);
    sum += extent * extent;
  }
  return std::sqrt(sum);
}

//! The relative displacement two cells' particles may have without a pair of them coming within
//! reach unlisted: support·max(h_i, h_j) + |d_i - d_j| must stay within the built reach
//! support·(1 + skin)·max(h_built,i, h_built,j). With h ≤ growth·h_built that holds when
//! |d_i - d_j| ≤ support·max(smallest h_built)·(1 + skin - largest growth) over the two cells.
template <int dims>
double displacement_allowance(const DisplacementCell<dims>& a, const DisplacementCell<dims>& b,
                              double support, double skin) {
  const double margin = 1.0 + skin - std::max(a.largest_growth, b.largest_growth);
  return support * std::max(a.smallest_built_h, b.smallest_built_h) * margin;
}
}  // namespace detail

//! Neighbour lists with a skin (Verlet 1967, Phys Rev 159, 98: lists of every pair within the
//! reach plus a skin, kept while no pair can have crossed the skin) that survive rate
//! evaluations while the particles move little *relative to each other*.
//!
//! A fresh build is CellList::build with every h widened by the skin (1 + skin_percent/100):
//! the kept lists hold every pair within support·(1 + skin)·max(h_i, h_j) of the positions x_b
//! and smoothing lengths h_b of that build, each sorted by index (with build_pairs_once, only
//! the j > i). Each later build first tests whether the kept lists still hold every pair within
//! support·max(h_i, h_j) now (still_cover); if not, it builds fresh. It then filters the kept
//! lists to the pairs within reach (r² summed and compared as CellList does it).
//!
//! The lists are then a function of the particles' state alone, not of when the kept lists
//! were built: every pair within reach, in increasing j (build_pairs_once: each pair with its
//! particle of the smaller index). So a run on them gives the same bits for any thread count
//! and across a restart, like one on CellList; but CellList orders each list by its cells (and
//! gives a pair by h and cell order, CellList::lists_pair_first), so the sums of the two differ
//! by round-off.
//! cell_order() is CellList's (the particles are binned as CellList bins them at every build),
//! so Solver::reorder puts the particles in the same memory order.
//!
//! The test is on displacements d = x - x_b relative to each other, not on their size, so a
//! projectile that moves as a block at 6.7 km/s keeps its lists where only its contact front
//! moves relative to the plate (Verlet's absolute test would rebuild every evaluation). The
//! particles are binned into cells of the largest current reach support·max h, so every pair
//! within reach lies in one cell or two adjacent ones; for each such pair of cells the
//! displacements' box bounds |d_i - d_j|, which must stay within
//! detail::displacement_allowance. Where h spans orders of magnitude the cells are wide and the
//! test fails more often: the lists are then built fresh, never wrong. A permutation of the
//! particles (Solver::reorder) moves most of them far in index space, so the next build is fresh.
//!
//! Cost: a fresh build is CellList's full build at (1 + skin)^dims times the pairs, plus a sort
//! of each list; a kept evaluation costs the test (a pass over the particles and their cells),
//! CellList's binning (a counting sort) and the filter (a distance test per kept entry).
//! Memory: the kept lists (coded, about 2 bytes an entry), the filtered ones, x_b and h_b.
template <Dimension D, int skin_percent = 20>
class SkinLists {
  static_assert(skin_percent > 0 && skin_percent <= 100, "SkinLists: skin_percent in 1 .. 100");

 public:
  using Vector = typename D::Vector;
  //! The skin as a fraction of the reach.
  static constexpr double skin = skin_percent / 100.0;

  //! Every pair closer than support·max(h_i, h_j), listed with both particles, by index.
  void build(const std::vector<Vector>& x, const std::vector<double>& h, double support) {
    build(x, h, support, false);
  }
  //! The same pairs, each listed once, with the particle of the smaller index.
  void build_pairs_once(const std::vector<Vector>& x, const std::vector<double>& h,
                        double support) {
    build(x, h, support, true);
  }

  neighbour_codes::Range neighbours(std::size_t i) const { return lists_.of(i); }
  //! CellList's cell order of the last build's particles.
  std::span<const std::uint32_t> cell_order() const { return binning_.cell_order(); }
  std::size_t pair_count() const { return lists_.entries; }
  IndexReach index_reach() const { return reach_; }
  //! Builds so far, and how many of them were fresh (the rest filtered the kept lists).
  std::size_t builds() const { return builds_; }
  std::size_t fresh_builds() const { return fresh_builds_; }
  std::size_t memory_bytes() const {
    const auto bytes = [](const auto& v) { return detail::capacity_bytes(v); };
    return binning_.memory_bytes() + bytes(kept_.offsets) + bytes(kept_.codes) +
           bytes(lists_.offsets) + bytes(lists_.codes) + bytes(built_x_) + bytes(built_h_);
  }

  //! Whether lists built fresh at positions built_x with smoothing lengths built_h (every pair
  //! within support·(1 + skin)·max h_built) still hold every pair within support·max(h_i, h_j)
  //! of x and h: the relative-displacement test above, conservative (false when unsure).
  static bool still_cover(const std::vector<Vector>& built_x, const std::vector<double>& built_h,
                          const std::vector<Vector>& x, const std::vector<double>& h,
                          double support) {
    const std::size_t n = x.size();
    if (built_x.size() != n || built_h.size() != n || h.size() != n) return false;
    if (n == 0) return true;
    const double widest = support * *std::max_element(h.begin(), h.end());
    if (!(widest > 0.0) || !std::isfinite(widest)) return false;
    Vector lower = x[0], upper = x[0];
    for (const Vector& p : x) {
      lower = lower.cwiseMin(p);
      upper = upper.cwiseMax(p);
    }
    std::array<std::int64_t, D::dims> extent{};
    double cells = 1.0;
    for (int d = 0; d < D::dims; ++d) {
      const double across = (upper[d] - lower[d]) / widest;
      if (!std::isfinite(across)) return false;
      extent[static_cast<std::size_t>(d)] = static_cast<std::int64_t>(across) + 1;
      cells *= static_cast<double>(extent[static_cast<std::size_t>(d)]);
    }
    // a grid much sparser than the particles (a few far-apart clusters): unsure, build fresh
    if (cells > 2.0 * static_cast<double>(n) + 64.0) return false;
    using Cell = detail::DisplacementCell<D::dims>;
    std::vector<Cell> grid(static_cast<std::size_t>(cells));
    const auto coordinate = [&](const Vector& p, int d) {
      return std::clamp<std::int64_t>(static_cast<std::int64_t>((p[d] - lower[d]) / widest), 0,
                                      extent[static_cast<std::size_t>(d)] - 1);
    };
    for (std::size_t i = 0; i < n; ++i) {
      std::size_t index = 0;
      for (int d = D::dims - 1; d >= 0; --d) {
        index = index * static_cast<std::size_t>(extent[static_cast<std::size_t>(d)]) +
                static_cast<std::size_t>(coordinate(x[i], d));
      }
      Cell& c = grid[index];
      for (int d = 0; d < D::dims; ++d) {
        const double moved = x[i][d] - built_x[i][d];
        c.low[static_cast<std::size_t>(d)] = std::min(c.low[static_cast<std::size_t>(d)], moved);
        c.high[static_cast<std::size_t>(d)] = std::max(c.high[static_cast<std::size_t>(d)], moved);
      }
      c.smallest_built_h = std::min(c.smallest_built_h, built_h[i]);
      const double growth = h[i] / built_h[i];
      if (!(growth > 0.0) || !std::isfinite(growth)) return false;
      c.largest_growth = std::max(c.largest_growth, growth);
    }
    // every cell against itself and the adjacent cells after it in linear order (each pair of
    // adjacent cells once); 0.999: room for the round-off of r² and of the widened h
    bool covered = true;
    const auto total = static_cast<std::int64_t>(grid.size());
    HVSPH_PRAGMA(omp parallel for schedule(static) reduction(&& : covered) HVSPH_TEAM)
    for (std::int64_t index = 0; index < total; ++index) {
      const Cell& a = grid[static_cast<std::size_t>(index)];
      if (a.empty()) continue;
      std::array<std::int64_t, D::dims> q{};
      std::int64_t rest = index;
      for (int d = 0; d < D::dims; ++d) {
        q[static_cast<std::size_t>(d)] = rest % extent[static_cast<std::size_t>(d)];
        rest /= extent[static_cast<std::size_t>(d)];
      }
      constexpr int offsets = D::dims == 1 ? 3 : D::dims == 2 ? 9 : 27;
      for (int o = 0; o < offsets; ++o) {  // o in base 3: a step of -1, 0 or +1 along each d
        std::int64_t other = index, stride = 1;
        bool inside = true;
        for (int d = 0, code = o; d < D::dims; ++d, code /= 3) {
          const std::int64_t step = code % 3 - 1;
          const std::int64_t c = q[static_cast<std::size_t>(d)] + step;
          inside = inside && c >= 0 && c < extent[static_cast<std::size_t>(d)];
          other += step * stride;
          stride *= extent[static_cast<std::size_t>(d)];
        }
        if (!inside || other < index) continue;
        const Cell& b = grid[static_cast<std::size_t>(other)];
        if (b.empty()) continue;
        covered = covered && detail::union_diameter(a, b) <=
                                 0.999 * detail::displacement_allowance(a, b, support, skin);
      }
    }
    return covered;
  }

 private:
  void build(const std::vector<Vector>& x, const std::vector<double>& h, double support,
             bool each_pair_once) {
    ++builds_;
    const bool fresh = !valid_ || each_pair_once != pairs_once_ || support != support_ ||
                       !still_cover(built_x_, built_h_, x, h, support);
    if (fresh) {
      ++fresh_builds_;
      kept_ = CodedNeighbourLists{};  // (the peak of a fresh build holds the widened lists)
      CellList<D> widened;
      std::vector<double> widened_h(h.size());
      for (std::size_t i = 0; i < h.size(); ++i) widened_h[i] = h[i] * (1.0 + skin);
      widened.build(x, widened_h, support);
      code_lists(kept_, x.size(),
                 [&](std::size_t i, std::vector<std::uint32_t>& found,
                     std::vector<std::uint32_t>& buffer) {
                   for (const std::uint32_t j : widened.neighbours(i).decode_into(buffer)) {
                     if (!each_pair_once || j > i) found.push_back(j);
                   }
                   std::sort(found.begin(), found.end());
                 });
      built_x_ = x;
      built_h_ = h;
      pairs_once_ = each_pair_once;
      support_ = support;
      valid_ = true;
    }
    binning_.sort_into_cells(x, h, support);
    filter(x, h, support);
  }

  //! Each thread takes a contiguous block of particles i and codes what write(i, found, buffer)
  //! puts in `found` (emptied before) into a buffer of its own; the buffers are joined in
  //! particle order into `lists`, so they do not depend on the thread count. Returns the reach.
  template <class Write>
  static IndexReach code_lists(CodedNeighbourLists& lists, std::size_t n, Write&& write) {
    lists.offsets.assign(n + 1, 0);
    const std::size_t blocks =
        std::max<std::size_t>(1, std::min(n, static_cast<std::size_t>(detail::team_threads())));
    std::vector<std::vector<std::uint16_t>> block_codes(blocks);
    std::vector<std::size_t> entries(blocks, 0);
    std::vector<IndexReach> reach_of_block(blocks);
    HVSPH_PARALLEL_FOR_BLOCKS
    for (std::size_t block = 0; block < blocks; ++block) {
      std::vector<std::uint16_t>& codes = block_codes[block];
      std::vector<std::uint32_t> found, buffer;
      IndexReach reach;
      for (std::size_t i = n * block / blocks; i < n * (block + 1) / blocks; ++i) {
        found.clear();
        write(i, found, buffer);
        if (!found.empty()) {  // sorted by index
          if (found.back() > i)
            reach.forward = std::max<std::size_t>(reach.forward, found.back() - i);
          if (found.front() < i)
            reach.backward = std::max<std::size_t>(reach.backward, i - found.front());
        }
        const std::size_t before = codes.size();
        codes.resize(before + neighbour_codes::escape_size * found.size());
        const std::uint16_t* end = neighbour_codes::put_run(
            codes.data() + before, found.data(), found.size(), neighbour_codes::largest_difference);
        codes.resize(static_cast<std::size_t>(end - codes.data()));
        lists.offsets[i + 1] = codes.size() - before;  // a count for now
        entries[block] += found.size();
      }
      reach_of_block[block] = reach;
    }
    std::partial_sum(lists.offsets.begin(), lists.offsets.end(), lists.offsets.begin());
    std::vector<std::uint16_t> joined;
    joined.reserve(lists.offsets[n]);
    IndexReach reach;
    for (std::size_t b = 0; b < blocks; ++b) {
      joined.insert(joined.end(), block_codes[b].begin(), block_codes[b].end());
      std::vector<std::uint16_t>().swap(block_codes[b]);
      reach.forward = std::max(reach.forward, reach_of_block[b].forward);
      reach.backward = std::max(reach.backward, reach_of_block[b].backward);
    }
    lists.codes.swap(joined);
    lists.entries = std::accumulate(entries.begin(), entries.end(), std::size_t{0});
    return reach;
  }

  //! lists_ = the kept lists less every pair at or beyond support·max(h_i, h_j) now.
  void filter(const std::vector<Vector>& x, const std::vector<double>& h, double support) {
    const Vector* const xs = x.data();
    const double* const hs = h.data();
    reach_ = code_lists(
        lists_, x.size(),
        [&](std::size_t i, std::vector<std::uint32_t>& found, std::vector<std::uint32_t>& buffer) {
          const auto kept = kept_.of(i).decode_into(buffer);
          found.resize(kept.size());
          std::uint32_t* const out = found.data();
          const Vector xi = xs[i];  // NOLINT(performance-unnecessary-copy-initialization)
          const double hi = hs[i];
          std::size_t count = 0;
          for (const std::uint32_t j : kept) {  // a branch-free compaction, in order
            const double first = xs[j][0] - xi[0];
            double r2 = first * first;  // summed as CellList sums it
            for (int d = 1; d < D::dims; ++d) {
              const double delta = xs[j][d] - xi[d];
              r2 += delta * delta;
            }
            const double reach = support * std::max(hi, hs[j]);
            out[count] = j;
            count += static_cast<std::size_t>(r2 < reach * reach);
          }
          found.resize(count);
        });
  }

  CellList<D> binning_;        //!< CellList's cells and order at the last build's (x, h)
  CodedNeighbourLists kept_;   //!< the fresh build's lists at the widened reach, by index
  CodedNeighbourLists lists_;  //!< the pairs within reach now, by index
  IndexReach reach_;
  std::vector<Vector> built_x_;
  std::vector<double> built_h_;
  double support_ = 0.0;
  bool pairs_once_ = false;
  bool valid_ = false;
  std::size_t builds_ = 0;
  std::size_t fresh_builds_ = 0;
};

}  // namespace hvsph

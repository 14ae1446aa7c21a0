#pragma once
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <span>
#include <stdexcept>
#include <vector>

#include "hvsph/concepts.hpp"
#include "hvsph/detail/openmp.hpp"

namespace hvsph {

//! Compressed neighbour lists: the neighbours of i are indices[offsets[i] .. offsets[i+1]).
struct NeighbourLists {
  std::vector<std::uint64_t> offsets{0};
  std::vector<std::uint32_t> indices;

  std::span<const std::uint32_t> of(std::size_t i) const {
    return {indices.data() + offsets[i], indices.data() + offsets[i + 1]};
  }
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
//! Cells have the size support·median(h), and particles are counting-sorted by cell;
//! `cell_order()` is that sort, which the solver applies to the particle arrays so that
//! neighbours are also neighbours in memory. Each particle i scans the cells within support·h_i
//! for the j with h_j ≤ h_i; the pairs where j has the larger h are the transpose of those lists.
//! So a particle of large h costs a wide scan, but it never widens the scan of the others.
template <Dimension D>
class CellList {
 public:
  using Vector = typename D::Vector;

  //! Finds every pair closer than support·max(h_i, h_j).
  void build(const std::vector<Vector>& x, const std::vector<double>& h, double support) {
    const std::size_t n = x.size();
    order_.resize(n);
    if (n == 0) {
      lists_ = NeighbourLists{};
      return;
    }
    std::vector<double> sorted_h(h);
    std::nth_element(sorted_h.begin(), sorted_h.begin() + n / 2, sorted_h.end());
    cell_size_ = support * sorted_h[n / 2];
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
    // Counting sort of the particles by linear cell index.
    cell_of_.resize(n);
    for (std::size_t i = 0; i < n; ++i) cell_of_[i] = linear_cell(cell_coordinates(x[i]));
    cell_start_.assign(cells + 1, 0);
    for (std::size_t i = 0; i < n; ++i) ++cell_start_[cell_of_[i] + 1];
    std::partial_sum(cell_start_.begin(), cell_start_.end(), cell_start_.begin());
    std::vector<std::uint64_t> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) order_[fill[cell_of_[i]]++] = static_cast<std::uint32_t>(i);

    // Gather lists: neighbours j of no larger h than i, within support·h_i.
    detail::fill_neighbour_lists(
        narrow_, x, h, support, [&](std::size_t i, auto&& f) {
          const auto radius = static_cast<std::int64_t>(std::ceil(support * h[i] / cell_size_));
          visit_cells(cell_coordinates(x[i]), radius, [&](std::uint64_t cell) {
            for (std::uint64_t k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k) {
              if (h[order_[k]] <= h[i]) f(order_[k]);
            }
          });
        });
    merge_with_transpose(h);
  }

  //! Neighbours of particle i (valid after build).
  std::span<const std::uint32_t> neighbours(std::size_t i) const { return lists_.of(i); }
  //! Particle indices in cell order (valid after build).
  std::span<const std::uint32_t> cell_order() const { return order_; }
  //! Total number of directed neighbour pairs.
  std::size_t pair_count() const { return lists_.indices.size(); }

 private:
  using Coordinates = std::array<std::int64_t, D::dims>;

  //! lists_(i) = narrow_(i) followed by every j with h_j > h_i that has i in narrow_(j), in
  //! increasing j: a serial transpose, so the lists do not depend on the thread count.
  void merge_with_transpose(const std::vector<double>& h) {
    const std::size_t n = h.size();
    std::vector<std::uint64_t> extra(n + 1, 0);
    for (std::size_t j = 0; j < n; ++j) {
      for (const std::uint32_t i : narrow_.of(j)) extra[i + 1] += h[j] > h[i];
    }
    lists_.offsets.assign(n + 1, 0);
    for (std::size_t i = 0; i < n; ++i) {
      lists_.offsets[i + 1] = lists_.offsets[i] + (narrow_.offsets[i + 1] - narrow_.offsets[i]) +
                              extra[i + 1];
    }
    lists_.indices.resize(lists_.offsets[n]);
    std::vector<std::uint64_t> cursor(n);
    for (std::size_t i = 0; i < n; ++i) {
      const auto own = narrow_.of(i);
      std::copy(own.begin(), own.end(), lists_.indices.begin() + lists_.offsets[i]);
      cursor[i] = lists_.offsets[i] + own.size();
    }
    for (std::size_t j = 0; j < n; ++j) {
      for (const std::uint32_t i : narrow_.of(j)) {
        if (h[j] > h[i]) lists_.indices[cursor[i]++] = static_cast<std::uint32_t>(j);
      }
    }
  }

  Coordinates cell_coordinates(const Vector& p) const {
    Coordinates c{};
    for (int d = 0; d < D::dims; ++d) {
      c[d] = std::clamp<std::int64_t>(static_cast<std::int64_t>((p[d] - lower_[d]) / cell_size_),
                                      0, extent_[d] - 1);
    }
    return c;
  }

  std::uint64_t linear_cell(const Coordinates& c) const {
    std::uint64_t index = 0;
    for (int d = D::dims - 1; d >= 0; --d) {
      index = index * static_cast<std::uint64_t>(extent_[d]) + static_cast<std::uint64_t>(c[d]);
    }
    return index;
  }

  //! Calls f(cell) for every existing cell within `radius` cells of c (a box of side 2r + 1).
  template <class F>
  void visit_cells(const Coordinates& c, std::int64_t radius, F&& f) const {
    Coordinates lo{}, hi{}, q{};
    for (int d = 0; d < D::dims; ++d) {
      lo[d] = std::max<std::int64_t>(c[d] - radius, 0);
      hi[d] = std::min<std::int64_t>(c[d] + radius, extent_[d] - 1);
    }
    q = lo;
    while (true) {
      f(linear_cell(q));
      int d = 0;
      while (d < D::dims && ++q[d] > hi[d]) {
        q[d] = lo[d];
        ++d;
      }
      if (d == D::dims) break;
    }
  }

  double cell_size_ = 0.0;
  Vector lower_ = Vector::Zero();
  Coordinates extent_{};
  std::vector<std::uint64_t> cell_of_;
  std::vector<std::uint64_t> cell_start_;
  std::vector<std::uint32_t> order_;
  NeighbourLists narrow_;
  NeighbourLists lists_;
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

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

//! Cell-list neighbour search (Hockney & Eastwood 1988, §8-4): cubic cells of the largest
//! interaction radius, particles counting-sorted by cell; `cell_order()` is that sort, which the
//! solver applies to the particle arrays so that neighbours are also neighbours in memory.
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
    const double h_max = *std::max_element(h.begin(), h.end());
    cell_size_ = support * h_max;
    if (!(cell_size_ > 0.0) || !std::isfinite(cell_size_)) {
      throw std::invalid_argument("CellList::build: support * max(h) must be finite and > 0");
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

    detail::fill_neighbour_lists(lists_, x, h, support, [&](std::size_t i, auto&& f) {
      visit_adjacent(cell_coordinates(x[i]), [&](std::uint64_t cell) {
        for (std::uint64_t k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k) f(order_[k]);
      });
    });
  }

  //! Neighbours of particle i (valid after build).
  std::span<const std::uint32_t> neighbours(std::size_t i) const { return lists_.of(i); }
  //! Particle indices in cell order (valid after build).
  std::span<const std::uint32_t> cell_order() const { return order_; }
  //! Total number of directed neighbour pairs.
  std::size_t pair_count() const { return lists_.indices.size(); }

 private:
  using Coordinates = std::array<std::int64_t, D::dims>;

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

  //! Calls f(cell) for the 3^dims cells around c that exist.
  template <class F>
  void visit_adjacent(const Coordinates& c, F&& f) const {
    Coordinates offset{};
    offset.fill(-1);
    while (true) {
      Coordinates q{};
      bool inside = true;
      for (int d = 0; d < D::dims; ++d) {
        q[d] = c[d] + offset[d];
        inside = inside && q[d] >= 0 && q[d] < extent_[d];
      }
      if (inside) f(linear_cell(q));
      int d = 0;
      while (d < D::dims && ++offset[d] > 1) offset[d++] = -1;
      if (d == D::dims) break;
    }
  }

  double cell_size_ = 0.0;
  Vector lower_ = Vector::Zero();
  Coordinates extent_{};
  std::vector<std::uint64_t> cell_of_;
  std::vector<std::uint64_t> cell_start_;
  std::vector<std::uint32_t> order_;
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

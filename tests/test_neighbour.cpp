// Tests for hvsph::CellList against the O(N²) hvsph::BruteForceSearch: identical neighbour
// sets on random, clustered and degenerate particle sets with spread smoothing lengths, in
// 1, 2 and 3 dimensions; cell_order() is a permutation; the lists obey the contract of
// concepts.hpp (no self, no duplicates, symmetric, exactly the pairs closer than
// support·max(h_i, h_j)); build_pairs_once lists each of those pairs once, with its owner.
#include <doctest/doctest.h>

#include <hvsph/concepts.hpp>
#include <hvsph/dimension/cartesian.hpp>
#include <hvsph/neighbour/cell_list.hpp>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "neighbour_support.hpp"
#include "unity_namespace.hpp"

namespace HVSPH_UNITY_ID {

namespace {

using hvsph::Plane;
using hvsph::Space;

static_assert(hvsph::Dimension<Plane>);
static_assert(hvsph::Dimension<Space>);
static_assert(hvsph::NeighbourSearch<hvsph::CellList<hvsph::Line>, hvsph::Line>);
static_assert(hvsph::NeighbourSearch<hvsph::CellList<Plane>, Plane>);
static_assert(hvsph::NeighbourSearch<hvsph::CellList<Space>, Space>);
static_assert(hvsph::NeighbourSearch<hvsph::BruteForceSearch<Space>, Space>);

template <class D>
struct Cloud {
  std::string name;
  std::vector<typename D::Vector> x;
  std::vector<double> h;
};

template <class S>
std::vector<std::uint32_t> sorted_neighbours(const S& search, std::size_t i) {
  std::vector<std::uint32_t> out = listed_neighbours(search, i);
  std::sort(out.begin(), out.end());
  return out;
}

//! Random point sets of several kinds; smoothing lengths log-uniform over `h_decades` decades.
template <class D>
std::vector<Cloud<D>> clouds(std::uint32_t seed) {
  using Vector = typename D::Vector;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> normal(0.0, 1.0);
  const auto uniform_point = [&](double lo, double hi) {
    Vector p;
    for (int d = 0; d < D::dims; ++d) p[d] = lo + (hi - lo) * unit(rng);
    return p;
  };
  const auto log_uniform = [&](double lo, double decades) {
    return lo * std::pow(10.0, decades * unit(rng));
  };
  // ~ the same mean number of neighbours in each dimension
  const int n = D::dims == 1 ? 600 : (D::dims == 2 ? 900 : 1200);
  const double spacing = 1.0 / std::pow(static_cast<double>(n), 1.0 / D::dims);
  std::vector<Cloud<D>> out;

  {  // uniform, equal h
    Cloud<D> c{"uniform, equal h", {}, {}};
    for (int i = 0; i < n; ++i) {
      c.x.push_back(uniform_point(0.0, 1.0));
      c.h.push_back(1.3 * spacing);
    }
    out.push_back(c);
  }
  // uniform, spread h (over 0.04 decades, a factor 1.096: pairs of close h and of distinct h)
  for (const double decades : {0.04, 0.5, 1.0, 2.0}) {
    Cloud<D> c{"uniform, h over " + std::to_string(decades) + " decades", {}, {}};
    for (int i = 0; i < n; ++i) {
      c.x.push_back(uniform_point(-3.0, 2.0));
      c.h.push_back(log_uniform(0.3 * spacing, decades));
    }
    out.push_back(c);
  }
  {  // clustered: a few tight Gaussian clusters plus a sparse background, h following density
    Cloud<D> c{"clustered", {}, {}};
    std::vector<Vector> centres;
    for (int k = 0; k < 5; ++k) centres.push_back(uniform_point(0.0, 10.0));
    for (int i = 0; i < n; ++i) {
      if (i % 10 == 0) {
        c.x.push_back(uniform_point(0.0, 10.0));
        c.h.push_back(log_uniform(0.5, 0.5));
      } else {
        Vector p = centres[static_cast<std::size_t>(i) % centres.size()];
        for (int d = 0; d < D::dims; ++d) p[d] += 0.05 * normal(rng);
        c.x.push_back(p);
        c.h.push_back(log_uniform(0.01, 1.0));
      }
    }
    out.push_back(c);
  }
  {  // duplicates: every point appears two or three times, with different h
    Cloud<D> c{"duplicates", {}, {}};
    while (static_cast<int>(c.x.size()) < n) {
      const Vector p = uniform_point(0.0, 1.0);
      const int copies = 2 + static_cast<int>(c.x.size() % 2);
      for (int k = 0; k < copies; ++k) {
        c.x.push_back(p);
        c.h.push_back(log_uniform(0.5 * spacing, 1.0));
      }
    }
    out.push_back(c);
  }
  {  // one giant h among small ones (cells sized by the largest)
    Cloud<D> c{"one large h", {}, {}};
    for (int i = 0; i < n; ++i) {
      c.x.push_back(uniform_point(0.0, 1.0));
      c.h.push_back(i == n / 2 ? 0.3 : 0.8 * spacing);
    }
    out.push_back(c);
  }
  // Lattices of spacing 0.25 (exact in binary), every particle on a cell boundary. With
  // h = 0.125 the reach 2h equals the spacing, so no pair qualifies (strict <); with
  // h = 0.1875 nearest and (in 2D, 3D) some diagonal neighbours do.
  for (const double h : {0.125, 0.1875}) {
    Cloud<D> c{"lattice, h = " + std::to_string(h), {}, {}};
    const int side = D::dims == 1 ? 50 : (D::dims == 2 ? 12 : 6);
    int total = 1;
    for (int d = 0; d < D::dims; ++d) total *= side;
    for (int k = 0; k < total; ++k) {
      int rest = k;
      Vector p;
      for (int d = 0; d < D::dims; ++d) {
        p[d] = (rest % side) * 0.25;
        rest /= side;
      }
      c.x.push_back(p);
      c.h.push_back(h);
    }
    out.push_back(c);
  }
  {  // far from the origin and in a thin sheet (degenerate extent in all but one axis)
    Cloud<D> c{"offset, thin", {}, {}};
    for (int i = 0; i < n; ++i) {
      Vector p = Vector::Constant(1e4);
      p[0] += unit(rng);
      c.x.push_back(p);
      c.h.push_back(log_uniform(0.5 / n, 1.0));
    }
    out.push_back(c);
  }
  {  // tiny sets
    Cloud<D> one{"one particle", {uniform_point(0.0, 1.0)}, {0.1}};
    out.push_back(one);
    Cloud<D> two{"two particles", {uniform_point(0.0, 1.0), uniform_point(0.0, 1.0)}, {2.0, 1e-3}};
    out.push_back(two);
  }
  return out;
}

constexpr std::uint32_t neighbour_codes_limit = hvsph::neighbour_codes::largest_difference;

//! The largest j - i and i - j over the lists as decoded: what index_reach() must report.
template <class S>
hvsph::IndexReach decoded_reach(const S& search, std::size_t n) {
  hvsph::IndexReach reach;
  for (std::size_t i = 0; i < n; ++i) {
    for (const std::uint32_t j : search.neighbours(i)) {
      reach.forward = std::max<std::size_t>(reach.forward, j > i ? j - i : 0);
      reach.backward = std::max<std::size_t>(reach.backward, j < i ? i - j : 0);
    }
  }
  return reach;
}

template <class D>
void compare_with_brute_force(std::uint32_t seed) {
  const double support = 2.0;
  for (const Cloud<D>& c : clouds<D>(seed)) {
    CAPTURE(c.name);
    CAPTURE(D::dims);
    hvsph::CellList<D> cells;
    hvsph::BruteForceSearch<D> brute;
    cells.build(c.x, c.h, support);
    brute.build(c.x, c.h, support);
    const std::size_t n = c.x.size();

    // cell_order() is a permutation of 0..n-1
    const auto order_span = cells.cell_order();
    REQUIRE(order_span.size() == n);
    std::vector<std::uint32_t> order(order_span.begin(), order_span.end());
    std::sort(order.begin(), order.end());
    bool permutation = true;
    for (std::size_t k = 0; k < n; ++k) permutation = permutation && order[k] == k;
    CHECK(permutation);

    std::size_t pairs = 0, mismatches = 0, bad_contract = 0;
    std::vector<std::vector<std::uint32_t>> lists(n);
    for (std::size_t i = 0; i < n; ++i) {
      lists[i] = sorted_neighbours(cells, i);
      const std::vector<std::uint32_t> reference = sorted_neighbours(brute, i);
      if (lists[i] != reference) ++mismatches;
      pairs += lists[i].size();
      // contract: no self, no duplicates
      if (std::find(lists[i].begin(), lists[i].end(), i) != lists[i].end()) ++bad_contract;
      if (std::adjacent_find(lists[i].begin(), lists[i].end()) != lists[i].end()) ++bad_contract;
    }
    CHECK(mismatches == 0);
    CHECK(bad_contract == 0);
    CHECK(cells.pair_count() == pairs);
    CHECK(cells.index_reach().forward == decoded_reach(cells, n).forward);
    CHECK(cells.index_reach().backward == decoded_reach(cells, n).backward);

    // symmetric, and exactly the pairs within reach (checked independently of both searches)
    std::size_t asymmetric = 0, wrong = 0;
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = 0; j < n; ++j) {
        if (i == j) continue;
        const double reach = support * std::max(c.h[i], c.h[j]);
        const bool expected = (c.x[j] - c.x[i]).norm() < reach;
        const bool listed = std::binary_search(lists[i].begin(), lists[i].end(), j);
        const bool reverse = std::binary_search(lists[j].begin(), lists[j].end(), i);
        if (listed != reverse) ++asymmetric;
        // ‖·‖ vs the search's squared norm: ignore pairs within 1e-12 of the reach
        if (std::abs((c.x[j] - c.x[i]).norm() - reach) > 1e-12 * reach && listed != expected) {
          ++wrong;
        }
      }
    }
    CHECK(asymmetric == 0);
    CHECK(wrong == 0);
    // Codes that hold differences of at most 1 or 3 escape most entries: the decoded lists must
    // be the default coding's, entry for entry.
    for (const std::uint32_t largest_difference : {1u, 3u}) {
      CAPTURE(largest_difference);
      hvsph::CellList<D> escaping(largest_difference);
      escaping.build(c.x, c.h, support);
      std::size_t differ = 0;
      for (std::size_t i = 0; i < n; ++i) {
        if (listed_neighbours(escaping, i) != listed_neighbours(cells, i)) ++differ;
      }
      CHECK(differ == 0);
      CHECK(escaping.pair_count() == cells.pair_count());
    }
    // Each pair once (build_pairs_once): with the particle of the larger h where the two differ
    // by more than CellList::close_h, else with the one first in cell order; the same pairs
    // otherwise, in a list that does not depend on the coding.
    for (const std::uint32_t largest_difference : {neighbour_codes_limit, 3u}) {
      CAPTURE(largest_difference);
      hvsph::CellList<D> once(largest_difference);
      once.build_pairs_once(c.x, c.h, support);
      CHECK(once.pairs_once());
      CHECK_FALSE(cells.pairs_once());
      CHECK(2 * once.pair_count() == cells.pair_count());
      std::vector<std::size_t> position(n);  // in cell order
      for (std::size_t k = 0; k < n; ++k) position[once.cell_order()[k]] = k;
      std::size_t differ = 0;
      for (std::size_t i = 0; i < n; ++i) {
        std::vector<std::uint32_t> owned;
        for (const std::uint32_t j : lists[i]) {
          const double larger = std::max(c.h[i], c.h[j]), smaller = std::min(c.h[i], c.h[j]);
          const bool close = larger <= hvsph::CellList<D>::close_h * smaller;
          const bool mine = close ? position[i] < position[j] : c.h[i] > c.h[j];
          CHECK(mine ==
                hvsph::CellList<D>::lists_pair_first(c.h[i], c.h[j], position[i] < position[j]));
          if (mine) owned.push_back(j);
        }
        if (sorted_neighbours(once, i) != owned) ++differ;
      }
      CHECK(differ == 0);
      CHECK(once.index_reach().forward == decoded_reach(once, n).forward);
      CHECK(once.index_reach().backward == decoded_reach(once, n).backward);
    }
    // not vacuous: every set but these has pairs
    if (c.name != "one particle" && c.name != "lattice, h = 0.125000") CHECK(pairs > 0);
    if (c.name == "lattice, h = 0.125000") CHECK(pairs == 0);
  }
}

}  // namespace

TEST_CASE("CellList<Line> finds the same neighbours as brute force") {
  for (const std::uint32_t seed : {1u, 20240607u}) compare_with_brute_force<hvsph::Line>(seed);
}

TEST_CASE("CellList in 2D finds the same neighbours as brute force") {
  compare_with_brute_force<Plane>(7u);
}

TEST_CASE("CellList in 3D finds the same neighbours as brute force") {
  compare_with_brute_force<Space>(11u);
}

TEST_CASE("CellList: pairs exactly at the reach are excluded, just inside included") {
  using V = hvsph::Line::Vector;
  hvsph::CellList<hvsph::Line> cells;
  const std::vector<V> x{V(0.0), V(0.25), V(0.5 - 1e-12)};
  const std::vector<double> h{0.125, 0.125, 0.125};
  cells.build(x, h, 2.0);  // reach 0.25
  CHECK(cells.neighbours(0).size() == 0);
  CHECK(cells.neighbours(0).empty());
  CHECK(listed_neighbours(cells, 1) == std::vector<std::uint32_t>{2});
  CHECK(listed_neighbours(cells, 2) == std::vector<std::uint32_t>{1});
}

TEST_CASE("neighbour codes: runs of differences and escapes decode to the indices coded") {
  namespace codes = hvsph::neighbour_codes;
  // two runs, as a list of narrow and transposed entries; steps back and forth, and jumps
  // beyond a code (|d| > 0x7FFF) escape
  std::vector<std::vector<std::uint32_t>> runs{
      {5, 6, 9, 2, 1, 0x7FFF + 1, 13, 70000, 70000 - 0x7FFF, 150000},
      {3, 4, 0x7FFF'FFFF, 0xFFFF'FFFE}};
  std::vector<std::uint16_t> stream(512);
  std::uint16_t* out = stream.data();
  std::vector<std::uint32_t> expected;
  std::size_t predicted = 0;
  const auto put_run = [&](const std::vector<std::uint32_t>& run) {
    for (std::size_t s = 0; s < run.size(); ++s) {
      const std::uint32_t previous = s > 0 ? run[s - 1] : 0;
      predicted += codes::size(run[s], previous, s == 0, codes::largest_difference);
      out = codes::put(out, run[s], previous, s == 0, codes::largest_difference);
      expected.push_back(run[s]);
    }
  };
  for (const auto& run : runs) put_run(run);
  // run 1: an escape (3), six differences (0x8000 - 1 and 13 - 0x8000 are the largest), an
  // escape (70000 - 13), one (-0x7FFF), an escape; run 2: an escape, one, two escapes
  CHECK(out - stream.data() == 3 + 6 + 3 + 1 + 3 + 3 + 1 + 3 + 3);
  // a third run, long enough for the decoder's eight and four codes at a time, with escapes
  // (jumps of 100000) at several positions of its blocks
  std::vector<std::uint32_t> long_run{1000};
  for (std::uint32_t s = 1; s < 60; ++s) {
    const bool jump = s % 9 == 0 || s == 30 || s == 31;
    long_run.push_back(long_run.back() + (jump ? 100000u : 5u) - s % 4);
  }
  put_run(long_run);
  CHECK(static_cast<std::size_t>(out - stream.data()) == predicted);
  // put_run codes a run as put() does index by index, with and without escapes
  for (const auto& run : {runs[0], long_run, std::vector<std::uint32_t>{7, 8, 6, 9}}) {
    for (const std::uint32_t limit : {3u, codes::largest_difference}) {
      std::vector<std::uint16_t> one_by_one(3 * run.size()), whole(3 * run.size());
      std::uint16_t* end_one = one_by_one.data();
      for (std::size_t s = 0; s < run.size(); ++s) {
        end_one = codes::put(end_one, run[s], s > 0 ? run[s - 1] : 0, s == 0, limit);
      }
      const std::uint16_t* end_whole = codes::put_run(whole.data(), run.data(), run.size(), limit);
      CHECK(end_whole - whole.data() == end_one - one_by_one.data());
      CHECK(std::equal(one_by_one.data(), end_one, whole.data()));
    }
  }
  std::vector<std::uint32_t> iterated;
  for (const std::uint32_t j : codes::Range(stream.data(), out)) iterated.push_back(j);
  CHECK(iterated == expected);
  std::vector<std::uint32_t> buffer;
  const auto decoded = codes::Range(stream.data(), out).decode_into(buffer);
  CHECK(std::vector<std::uint32_t>(decoded.begin(), decoded.end()) == expected);
  CHECK(codes::Range(stream.data(), out).size() == expected.size());
  CHECK(codes::Range(stream.data(), stream.data()).empty());
  CHECK(codes::no_escape(0x0001'0002'FFFF'0003u));
  CHECK_FALSE(codes::no_escape(0x0001'0000'FFFF'0003u));
  CHECK_FALSE(codes::no_escape(0x0001'0002'FFFF'0000u));
}

TEST_CASE("CellList: the lists take about 2 bytes a pair") {
  // a 3D lattice at h = 1.2 spacings: about 50 neighbours a particle (fewer at the surface)
  using V = Space::Vector;
  const int side = 24;
  std::vector<V> x;
  for (int a = 0; a < side; ++a) {
    for (int b = 0; b < side; ++b) {
      for (int c = 0; c < side; ++c) x.emplace_back(a, b, c);
    }
  }
  std::vector<double> h(x.size(), 1.2);
  // and with h spread by ±5 %, so that half of every list is transposed entries
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> spread(0.95, 1.05);
  std::vector<double> h_spread(x.size());
  for (double& v : h_spread) v = 1.2 * spread(rng);
  for (const auto* hs : {&h, &h_spread}) {
    hvsph::CellList<Space> cells;
    cells.build(x, *hs, 2.0);
    const double n = static_cast<double>(x.size());
    const double pairs = static_cast<double>(cells.pair_count());
    CAPTURE(pairs / n);
    CAPTURE(static_cast<double>(cells.memory_bytes()) / n);
    CHECK(pairs / n > 45.0);
    // codes 2 bytes a pair (+1/16 slack), escapes 6 and offsets 8 bytes a particle, and the cell
    // order and cells a few more: well below the 4 bytes a pair of 32-bit indices
    CHECK(static_cast<double>(cells.memory_bytes()) < 2.25 * pairs + 32.0 * n);
  }
}

TEST_CASE("CellList: rebuilding with new positions replaces the lists") {
  using V = hvsph::Line::Vector;
  hvsph::CellList<hvsph::Line> cells;
  cells.build({V(0.0), V(0.1)}, {0.1, 0.1}, 2.0);
  CHECK(cells.pair_count() == 2);
  cells.build({V(0.0), V(5.0), V(5.05)}, {0.1, 0.1, 0.1}, 2.0);
  CHECK(cells.neighbours(0).size() == 0);
  CHECK(cells.pair_count() == 2);
  cells.build({}, {}, 2.0);
  CHECK(cells.pair_count() == 0);
  CHECK(cells.cell_order().size() == 0);
}

TEST_CASE("CellList: zero or non-finite smoothing lengths are rejected") {
  using V = hvsph::Line::Vector;
  hvsph::CellList<hvsph::Line> cells;
  CHECK_THROWS_AS(cells.build({V(0.0), V(1.0)}, {0.0, 0.0}, 2.0), std::invalid_argument);
  CHECK_THROWS_AS(cells.build({V(0.0)}, {std::numeric_limits<double>::infinity()}, 2.0),
                  std::invalid_argument);
  CHECK_THROWS_WITH_AS(hvsph::CellList<hvsph::Line>(0u), doctest::Contains("largest_difference"),
                       std::invalid_argument);
  CHECK_THROWS_AS(hvsph::CellList<hvsph::Line>(32768u), std::invalid_argument);
}

// One CellList rebuilt over sets whose pair counts grow and shrink: its blocks' regions are
// sized from the previous build, so this exercises the spill path (a block outgrows its region)
// and the close-up path; the lists must equal brute force's, in the same order for 1 to 3 threads.
TEST_CASE("CellList: a reused search gives the same lists as a fresh one, for any thread count") {
  const std::vector<Cloud<Space>> sets = clouds<Space>(7);
  std::vector<std::size_t> sequence;
  for (std::size_t k = 0; k < sets.size(); ++k) sequence.push_back(k);
  for (std::size_t k = sets.size(); k-- > 0;) sequence.push_back(k);
  std::vector<std::vector<std::uint32_t>> reference;  // flattened lists of the 1-thread pass
  // each cloud's lists by brute force, sorted, computed once (they depend on the cloud alone)
  std::vector<std::vector<std::vector<std::uint32_t>>> brute_lists(sets.size());
  const int threads_before = hvsph::detail::team_threads();  // no solver here sets a limit
  for (int threads = 1; threads <= 3; ++threads) {
#if defined(_OPENMP)
    omp_set_num_threads(threads);
#endif
    hvsph::CellList<Space> reused;
    for (std::size_t step = 0; step < sequence.size(); ++step) {
      const Cloud<Space>& c = sets[sequence[step]];
      CAPTURE(c.name);
      CAPTURE(threads);
      reused.build(c.x, c.h, 2.0);
      std::vector<std::vector<std::uint32_t>>& expected = brute_lists[sequence[step]];
      if (expected.empty()) {
        hvsph::BruteForceSearch<Space> brute;
        brute.build(c.x, c.h, 2.0);
        for (std::size_t i = 0; i < c.x.size(); ++i)
          expected.push_back(sorted_neighbours(brute, i));
      }
      std::vector<std::uint32_t> flat;
      std::size_t mismatches = 0;
      for (std::size_t i = 0; i < c.x.size(); ++i) {
        if (sorted_neighbours(reused, i) != expected[i]) ++mismatches;
        const std::vector<std::uint32_t> list = listed_neighbours(reused, i);
        flat.insert(flat.end(), list.begin(), list.end());
        flat.push_back(std::numeric_limits<std::uint32_t>::max());  // list separator
      }
      // the same search, each pair once, between builds of both entries
      reused.build_pairs_once(c.x, c.h, 2.0);
      for (std::size_t i = 0; i < c.x.size(); ++i) {
        const std::vector<std::uint32_t> list = listed_neighbours(reused, i);
        flat.insert(flat.end(), list.begin(), list.end());
        flat.push_back(std::numeric_limits<std::uint32_t>::max());
      }
      CHECK(mismatches == 0);
      if (threads == 1)
        reference.push_back(flat);
      else
        CHECK(flat == reference[step]);
    }
  }
#if defined(_OPENMP)
  omp_set_num_threads(threads_before);
#else
  (void)threads_before;
#endif
}

}  // namespace HVSPH_UNITY_ID

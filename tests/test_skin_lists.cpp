// Tests for hvsph::SkinLists (neighbour/skin_lists.hpp): after every kind of move (none, a
// translation of the whole set, small and large random moves, h grown, h reordered) its lists
// hold exactly CellList's pairs, in increasing index (each pair once with its smaller index
// after build_pairs_once), the same as a SkinLists built fresh there (the lists do not depend
// on when they were kept), with CellList's cell order; they are kept through a translation of
// any size and built afresh after a shear that could bring unlisted pairs within reach; a
// solver on them runs a shock tube and a block that hits another to the states of a solver on
// CellList within round-off, building fresh lists in only a share of its evaluations, and a
// restart from its state continues the bits of the run that kept its lists, as one thread
// gives the bits of two.
#include <doctest/doctest.h>

#include <hvsph/dimension/cartesian.hpp>
#include <hvsph/eos/ideal_gas.hpp>
#include <hvsph/interaction/standard.hpp>
#include <hvsph/kernel/cubic_bspline.hpp>
#include <hvsph/neighbour/cell_list.hpp>
#include <hvsph/neighbour/skin_lists.hpp>
#include <hvsph/solver.hpp>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "neighbour_support.hpp"
#include "thread_support.hpp"
#include "unity_namespace.hpp"

namespace HVSPH_UNITY_ID {

namespace {

using hvsph::Line;
using hvsph::Plane;
using hvsph::Space;

static_assert(hvsph::NeighbourSearch<hvsph::SkinLists<Space>, Space>);

//! Particles whose list in `skin` is not CellList's at (x, h) in increasing index (with each
//! pair once, only its j > i), and +1 if the cell orders, pair counts or index reaches differ;
//! and every list must be the one a SkinLists built fresh at (x, h) gives, entry for entry.
template <class D>
std::size_t differing(const hvsph::SkinLists<D>& skin, const std::vector<typename D::Vector>& x,
                      const std::vector<double>& h, bool pairs_once) {
  hvsph::CellList<D> cells;
  cells.build(x, h, 2.0);
  hvsph::SkinLists<D> fresh;
  if (pairs_once)
    fresh.build_pairs_once(x, h, 2.0);
  else
    fresh.build(x, h, 2.0);
  std::size_t differ = 0;
  hvsph::IndexReach reach;
  for (std::size_t i = 0; i < x.size(); ++i) {
    std::vector<std::uint32_t> expected;
    for (const std::uint32_t j : listed_neighbours(cells, i)) {
      if (!pairs_once || j > i) expected.push_back(j);
    }
    std::sort(expected.begin(), expected.end());
    differ += listed_neighbours(skin, i) != expected || listed_neighbours(fresh, i) != expected;
    for (const std::uint32_t j : expected) {
      reach.forward = std::max<std::size_t>(reach.forward, j > i ? j - i : 0);
      reach.backward = std::max<std::size_t>(reach.backward, j < i ? i - j : 0);
    }
  }
  const auto a = skin.cell_order(), b = cells.cell_order();
  const std::size_t directed = pairs_once ? 2 * skin.pair_count() : skin.pair_count();
  const bool same = std::equal(a.begin(), a.end(), b.begin(), b.end()) &&
                    directed == cells.pair_count() && skin.index_reach().forward == reach.forward &&
                    skin.index_reach().backward == reach.backward;
  return differ + (same ? 0 : 1);
}

template <class D>
void check_exact_pairs(std::uint32_t seed) {
  using Vector = typename D::Vector;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int n = D::dims == 1 ? 400 : (D::dims == 2 ? 700 : 900);
  const double spacing = 1.0 / std::pow(static_cast<double>(n), 1.0 / D::dims);
  for (const bool pairs_once : {false, true}) {
    CAPTURE(pairs_once);
    CAPTURE(D::dims);
    std::vector<Vector> x;
    std::vector<double> h;
    for (int i = 0; i < n; ++i) {
      Vector p;
      for (int d = 0; d < D::dims; ++d) p[d] = unit(rng);
      x.push_back(p);
      h.push_back(spacing * std::pow(10.0, 0.5 * unit(rng)));  // h over half a decade
    }
    hvsph::SkinLists<D> skin;
    const auto build = [&] {
      if (pairs_once)
        skin.build_pairs_once(x, h, 2.0);
      else
        skin.build(x, h, 2.0);
    };
    const auto jitter = [&](double size) {
      for (std::size_t i = 0; i < x.size(); ++i) {
        for (int d = 0; d < D::dims; ++d) x[i][d] += size * h[i] * (2.0 * unit(rng) - 1.0);
      }
    };
    build();
    CHECK(differing(skin, x, h, pairs_once) == 0);
    CHECK(skin.pair_count() > 0);
    const std::vector<std::string> moves{"translation", "small",   "h shuffled",
                                         "small",       "h grown", "large"};
    for (const std::string& move : moves) {
      CAPTURE(move);
      if (move == "translation") {
        for (Vector& p : x) p += Vector::Constant(7.25);
      } else if (move == "small") {
        jitter(0.005);
      } else if (move == "h shuffled") {  // neighbours' h swap order: pairs change owner
        for (double& hi : h) hi *= 1.0 + 0.004 * unit(rng);
      } else if (move == "h grown") {
        for (double& hi : h) hi *= 1.02;
      } else {
        jitter(0.5);
      }
      build();
      CHECK(differing(skin, x, h, pairs_once) == 0);
    }
    // the translation, the small moves and the changes of h kept the lists; the large move did not
    CHECK(skin.builds() == 7);
    CHECK(skin.fresh_builds() == 2);
  }
}

}  // namespace

TEST_CASE("SkinLists hold CellList's pairs by index, whatever the history, after every move") {
  check_exact_pairs<Line>(3u);
  check_exact_pairs<Plane>(5u);
  check_exact_pairs<Space>(9u);
}

TEST_CASE("SkinLists test relative displacement: kept through a translation, fresh after a shear") {
  using V = Space::Vector;
  std::vector<V> x;
  const int side = 8;
  for (int k = 0; k < side * side * side; ++k) {
    x.emplace_back(0.25 * (k % side), 0.25 * ((k / side) % side), 0.25 * (k / (side * side)));
  }
  const std::vector<double> h(x.size(), 0.3);
  std::vector<V> moved = x;
  for (V& p : moved) p += V(40.0, -3.0, 1.0);  // 130 h: far beyond any skin
  CHECK(hvsph::SkinLists<Space>::still_cover(x, h, moved, h, 2.0));
  // a shear of 0.05 h per spacing: neighbours two cells apart move 0.6 h relative to each other
  for (std::size_t i = 0; i < x.size(); ++i) moved[i][0] += 0.06 * x[i][1] / 0.25;
  CHECK_FALSE(hvsph::SkinLists<Space>::still_cover(x, h, moved, h, 2.0));
  // and a growth of h by more than the skin
  std::vector<double> grown = h;
  for (double& g : grown) g *= 1.25;
  CHECK_FALSE(hvsph::SkinLists<Space>::still_cover(x, h, x, grown, 2.0));
  CHECK(hvsph::SkinLists<Space>::still_cover(x, h, x, h, 2.0));
}

namespace {

template <class D, class S>
using StandardSolver = hvsph::Solver<D, hvsph::CubicBSpline, hvsph::Standard<>, hvsph::IdealGas, S>;

//! Largest |a - b| / scale over the particles, matched by id, of ρ, e and every component of v.
template <class P>
double largest_relative_difference(const P& a, const P& b) {
  std::vector<std::size_t> at(a.size());
  for (std::size_t i = 0; i < b.size(); ++i) at[b.id[i]] = i;
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::size_t k = at[a.id[i]];
    worst = std::max(worst, std::abs(a.rho[i] - b.rho[k]) / std::abs(b.rho[k]));
    worst = std::max(worst, std::abs(a.e[i] - b.e[k]) / std::abs(b.e[k]));
    worst = std::max(worst, (a.v[i] - b.v[k]).norm() / (1.0 + b.v[k].norm()));
  }
  return worst;
}

//! Sod's tube of equal masses on [-1, 1]: ρ 1 | 0.125, p 1 | 0.1, γ = 1.4, 320 | 40 particles.
hvsph::Particles<Line> sod_tube() {
  hvsph::Particles<Line> p;
  const int left = 320, right = 40;
  for (int i = 0; i < left; ++i) {
    p.add(Line::Vector(-1.0 + (i + 0.5) / left), Line::Vector(0.0), 1.0 / left, 1.0, 2.5);
  }
  for (int i = 0; i < right; ++i) {
    p.add(Line::Vector((i + 0.5) / right), Line::Vector(0.0), 1.0 / left, 0.125, 2.0);
  }
  return p;
}

}  // namespace

TEST_CASE("a solver on SkinLists gives CellList's states to round-off, with fewer fresh builds") {
  SUBCASE("Sod's shock tube, 1D") {
    const hvsph::Particles<Line> p = sod_tube();
    StandardSolver<Line, hvsph::CellList<Line>> cells(p, {hvsph::IdealGas(1.4)});
    StandardSolver<Line, hvsph::SkinLists<Line>> skin(p, {hvsph::IdealGas(1.4)});
    cells.run_until(0.15);
    skin.run_until(0.15);
    CHECK(skin.steps() == cells.steps());
    const double difference = largest_relative_difference(skin.particles(), cells.particles());
    CAPTURE(difference);
    CHECK(difference < 1e-10);
    CAPTURE(skin.search().builds());
    CAPTURE(skin.search().fresh_builds());
    CHECK(skin.search().fresh_builds() * 3 < skin.search().builds());
  }
  SUBCASE("Sod's shock tube, 1D, restarted: the bits of the run that was not") {
    const hvsph::Particles<Line> p = sod_tube();
    using Solver = StandardSolver<Line, hvsph::SkinLists<Line>>;
    Solver run(p, {hvsph::IdealGas(1.4)});
    for (int k = 0; k < 37; ++k) run.step();  // between re-sortings (every 16 steps)
    Solver resumed(run.particles(), {hvsph::IdealGas(1.4)}, {}, run.settings(), run.state());
    for (int k = 0; k < 30; ++k) {
      run.step();
      resumed.step();
    }
    CHECK(largest_relative_difference(run.particles(), resumed.particles()) == 0.0);
    CHECK(run.search().fresh_builds() < run.search().builds());  // the run kept lists
    // and one thread gives the bits of two
    const auto run_with = [&](int threads) {
      return with_threads(threads, [&] {
        Solver tube(p, {hvsph::IdealGas(1.4)});
        for (int k = 0; k < 67; ++k) tube.step();
        return tube.particles();
      });
    };
    CHECK(largest_relative_difference(run_with(1), run_with(2)) == 0.0);
  }
  SUBCASE("a block hitting another at Mach 3, 2D") {
    hvsph::Particles<Plane> p;
    const double dx = 0.05;
    const auto block = [&](int nx, int ny, double x0, double vx) {
      for (int k = 0; k < nx * ny; ++k) {
        const Plane::Vector x(x0 + (k % nx + 0.5) * dx, (k / nx + 0.5) * dx);
        p.add(x, Plane::Vector(vx, 0.0), dx * dx, 1.0, 2.5);
      }
    };
    block(10, 10, -0.5 - 0.5 * dx, 3.5);  // c = 1.18: Mach 3 into the target at rest
    block(20, 20, 0.0, 0.0);
    StandardSolver<Plane, hvsph::CellList<Plane>> cells(p, {hvsph::IdealGas(1.4)});
    StandardSolver<Plane, hvsph::SkinLists<Plane>> skin(p, {hvsph::IdealGas(1.4)});
    for (int k = 0; k < 60; ++k) {
      cells.step();
      skin.step();
    }
    const double difference = largest_relative_difference(skin.particles(), cells.particles());
    CAPTURE(difference);
    CHECK(difference < 1e-10);
    CAPTURE(skin.search().builds());
    CAPTURE(skin.search().fresh_builds());
    CHECK(skin.search().fresh_builds() * 2 < skin.search().builds());
  }
}

}  // namespace HVSPH_UNITY_ID

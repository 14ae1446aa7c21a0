// The symmetric pair pass (Solver, Cartesian geometry): each pair evaluated once for both
// particles gives the rates of a per-particle gather over all neighbours, computed here
// independently (brute-force neighbours, interaction.rate() per directed pair), for every scheme
// without gradients, with CellList (each pair listed once) and with BruteForceSearch (both
// entries, the later ones taken); Riemann2 (both entries, gradients) agrees between the two
// searches. Momentum is exchanged pair by pair, so Σ m dv/dt vanishes to round-off. The rate
// evaluator, used on its own, gives the solver's rates bit for bit. The pass's blocks hand each
// particle its pairs in the order of their colours, for any thread count.
#include <doctest/doctest.h>

#include <hvsph/hvsph.hpp>

#include "bit_identity.hpp"
#include "jittered_lattice.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <type_traits>
#include <vector>

#include "unity_namespace.hpp"

namespace HVSPH_UNITY_ID {

namespace {

//! Jittered (unequal h, so the pairs are listed with either particle), moving, ρ and e random.
template <class D>
hvsph::Particles<D> lattice(int cells, std::uint32_t seed) {
  return test_support::lattice<D>(cells, 0.25, 0.5, seed);
}

struct Mismatch {
  double worst = 0.0;  //!< largest |solver - gather| / scale over particles and components
  std::size_t pairs = 0;
};

//! The solver's rates against Σ_j interaction.rate(i, j) over every j within support·max(h_i, h_j).
template <class D, class I, class S>
Mismatch against_gather(S& solver) {
  using State = hvsph::PairState<D>;
  const auto& rates = solver.evaluate_rates();
  const auto& p = solver.particles();
  const I& interaction = solver.interaction();
  const std::size_t n = p.size();
  const auto state = [&](std::size_t k) {
    State s;
    s.x = p.x[k];
    s.v = p.v[k];
    s.mass = p.m[k];
    s.rho = p.rho[k];
    s.inverse_rho = 1.0 / p.rho[k];
    s.e = p.e[k];
    s.p = solver.pressure(k);
    s.c = solver.sound_speed(k);
    return s;
  };
  Mismatch out;
  for (std::size_t i = 0; i < n; ++i) {
    const State a = state(i);
    hvsph::PairRate<D> sum, scale;
    double scale_v = 0.0;
    for (std::size_t j = 0; j < n; ++j) {
      const typename D::Vector dx = p.x[j] - p.x[i];
      const double r = dx.norm();
      if (j == i || !(r > 0.0) || r >= hvsph::CubicBSpline::support * std::max(p.h[i], p.h[j])) {
        continue;
      }
      hvsph::PairGeometry<D> g;
      g.r = r;
      g.e_ij = dx / r;
      g.h_ij = 0.5 * (p.h[i] + p.h[j]);
      g.dwdr = 0.5 * (hvsph::CubicBSpline::gradient<D::dims>(r / p.h[i], p.h[i]) +
                      hvsph::CubicBSpline::gradient<D::dims>(r / p.h[j], p.h[j]));
      const hvsph::PairRate<D> term = interaction.rate(a, state(j), g);
      sum.drho += term.drho;
      sum.dv += term.dv;
      sum.de += term.de;
      scale.drho += std::abs(term.drho);
      scale_v += term.dv.norm();
      scale.de += std::abs(term.de);
      ++out.pairs;
    }
    const auto excess = [](double difference, double size) {
      return size > 0.0 ? std::abs(difference) / size : std::abs(difference);
    };
    out.worst = std::max({out.worst, excess(rates.drho[i] - sum.drho, scale.drho),
                          excess((rates.dv[i] - sum.dv).norm(), scale_v),
                          excess(rates.de[i] - sum.de, scale.de)});
  }
  return out;
}

template <class D, class I>
void check_against_gather(int cells) {
  CAPTURE(D::dims);
  hvsph::Solver<D, hvsph::CubicBSpline, I, hvsph::IdealGas> cell_list(lattice<D>(cells, 3),
                                                                      {hvsph::IdealGas(1.4)});
  const Mismatch listed_once = against_gather<D, I>(cell_list);
  hvsph::Solver<D, hvsph::CubicBSpline, I, hvsph::IdealGas, hvsph::BruteForceSearch<D>> brute(
      lattice<D>(cells, 3), {hvsph::IdealGas(1.4)});
  const Mismatch listed_twice = against_gather<D, I>(brute);
  CHECK(listed_once.pairs > 0);
  CHECK(listed_once.pairs == cell_list.pair_count());  // directed pairs, though listed once
  CHECK(listed_twice.pairs == brute.pair_count());
  // the same sums in another order, the kernel slope factorised: round-off
  CHECK(listed_once.worst <= 1e-12);
  CHECK(listed_twice.worst <= 1e-12);
}

template <class D>
typename D::Vector total_momentum_rate(const hvsph::Particles<D>& p, const hvsph::Rates<D>& rates,
                                       double& scale) {
  typename D::Vector total = D::Vector::Zero();
  scale = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    total += p.m[i] * rates.dv[i];
    scale += p.m[i] * rates.dv[i].norm();
  }
  return total;
}

}  // namespace

TEST_CASE_TEMPLATE("the symmetric pass gives the rates of a per-particle gather (1D, 3D)", I,
                   hvsph::Standard<>, hvsph::StandardNoHeatFlux, hvsph::StandardNoDissipation,
                   hvsph::Riemann, hvsph::RiemannKinematic, hvsph::RiemannNoCohesion) {
  check_against_gather<hvsph::Line, I>(300);
  check_against_gather<hvsph::Space, I>(9);
}

TEST_CASE("Riemann2: the symmetric pass agrees between CellList and brute-force lists") {
  using D = hvsph::Space;
  hvsph::Solver<D, hvsph::CubicBSpline, hvsph::Riemann2, hvsph::IdealGas> cells(
      lattice<D>(9, 5), {hvsph::IdealGas(1.4)});
  hvsph::Solver<D, hvsph::CubicBSpline, hvsph::Riemann2, hvsph::IdealGas,
                hvsph::BruteForceSearch<D>>
      brute(lattice<D>(9, 5), {hvsph::IdealGas(1.4)});
  const hvsph::Rates<D> a = cells.evaluate_rates();
  const hvsph::Rates<D> b = brute.evaluate_rates();
  // CellList keeps the particles in cell order, BruteForceSearch in creation order
  std::vector<std::size_t> in_brute(a.dv.size());
  for (std::size_t k = 0; k < a.dv.size(); ++k) in_brute[brute.particles().id[k]] = k;
  double worst = 0.0, scale = 0.0;
  const D::Vector momentum = total_momentum_rate(cells.particles(), a, scale);
  for (std::size_t i = 0; i < a.dv.size(); ++i) {
    const std::size_t k = in_brute[cells.particles().id[i]];
    worst = std::max({worst, (a.dv[i] - b.dv[k]).norm() / (a.dv[i].norm() + 1.0),
                      std::abs(a.de[i] - b.de[k]) / (std::abs(a.de[i]) + 1.0),
                      std::abs(a.drho[i] - b.drho[k]) / (std::abs(a.drho[i]) + 1.0)});
  }
  CHECK(worst <= 1e-12);
  CHECK(momentum.norm() <= 1e-14 * scale);  // pair by pair
}

namespace {

//! Riemann2's kernel-corrected gradients are exact for linear fields (Randles & Libersky 1996,
//! eq. 23): p = p0 + b·x and v = v0 + A x give ∇p = b and ∇v = A at every particle, whether the
//! sums run each pair once (CellList) or over both entries (BruteForceSearch), at the free
//! surface too; the solver keeps ∇v's symmetric part ½(A + Aᵀ) (A is not symmetric here). The
//! sums gather each pair into both particles, so this checks j's half.
template <class D, class Search>
void check_linear_fields_exact(int cells) {
  CAPTURE(D::dims);
  constexpr double gamma = 1.4;
  hvsph::Particles<D> p = test_support::lattice<D>(cells, 0.25, 0.0, 7);
  typename D::Vector slope_p;
  Eigen::Matrix<double, D::dims, D::dims> slope_v;
  for (int a = 0; a < D::dims; ++a) {
    slope_p[a] = 0.3 + 0.2 * a;
    for (int b = 0; b < D::dims; ++b) slope_v(a, b) = 0.1 * (a + 1) - 0.25 * b;
  }
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double pressure = 1.0 + slope_p.dot(p.x[i]);
    p.e[i] = pressure / ((gamma - 1.0) * p.rho[i]);  // p = (γ - 1) ρ e
    p.v[i] = D::Vector::Constant(0.2) + slope_v * p.x[i];
  }
  hvsph::Solver<D, hvsph::CubicBSpline, hvsph::Riemann2, hvsph::IdealGas, Search> solver(
      p, {hvsph::IdealGas(gamma)});
  solver.evaluate_rates();
  const Eigen::Matrix<double, D::dims, D::dims> strain_rate = 0.5 * (slope_v + slope_v.transpose());
  double worst_p = 0.0, worst_v = 0.0;
  for (std::size_t i = 0; i < solver.particles().size(); ++i) {
    worst_p = std::max(worst_p, (solver.pressure_gradient(i) - slope_p).norm() / slope_p.norm());
    worst_v = std::max(worst_v, (solver.strain_rate(i) - strain_rate).norm() / strain_rate.norm());
  }
  CHECK(worst_p <= 1e-10);
  CHECK(worst_v <= 1e-10);
}

}  // namespace

TEST_CASE("Riemann2: the symmetric gradient pass is exact for linear fields (1D, 3D)") {
  check_linear_fields_exact<hvsph::Line, hvsph::CellList<hvsph::Line>>(200);
  check_linear_fields_exact<hvsph::Line, hvsph::BruteForceSearch<hvsph::Line>>(200);
  check_linear_fields_exact<hvsph::Space, hvsph::CellList<hvsph::Space>>(8);
  check_linear_fields_exact<hvsph::Space, hvsph::BruteForceSearch<hvsph::Space>>(8);
}

// (where the build contracts FMAs, to round-off: the two inline the pass into different code)
TEST_CASE("the rate evaluator on its own gives the solver's rates, bit for bit") {
  using D = hvsph::Space;
  using I = hvsph::Riemann2;
  using Evaluator =
      hvsph::RateEvaluator<D, hvsph::CubicBSpline, I, hvsph::IdealGas, hvsph::CellList<D>,
                           hvsph::Boundaries<hvsph::HeldLayers>, hvsph::Effects<>>;
  hvsph::Solver<D, hvsph::CubicBSpline, I, hvsph::IdealGas> solver(lattice<D>(6, 11),
                                                                   {hvsph::IdealGas(1.4)});
  static_assert(std::is_same_v<decltype(solver)::Evaluator, Evaluator>);
  hvsph::Particles<D> p = solver.particles();  // (in the solver's memory order)
  Evaluator f(I{}, solver.settings().eta, {}, {});
  const hvsph::Rates<D>& mine = f.evaluate(p, {hvsph::IdealGas(1.4)});
  const hvsph::Rates<D>& theirs = solver.evaluate_rates();
  bool same = mine.drho.size() == theirs.drho.size();
  // each rate's largest magnitude: the scale of its round-off
  double scale_rho = 0.0, scale_v = 0.0, scale_e = 0.0;
  for (std::size_t i = 0; same && i < p.size(); ++i) {
    scale_rho = std::max(scale_rho, std::abs(theirs.drho[i]));
    scale_v = std::max(scale_v, theirs.dv[i].norm());
    scale_e = std::max(scale_e, std::abs(theirs.de[i]));
  }
  for (std::size_t i = 0; same && i < p.size(); ++i) {
    same = same_up_to_contraction(mine.drho[i], theirs.drho[i], scale_rho) &&
           same_up_to_contraction(mine.de[i], theirs.de[i], scale_e);
    for (int d = 0; d < D::dims; ++d)
      same = same && same_up_to_contraction(mine.dv[i][d], theirs.dv[i][d], scale_v);
  }
  CHECK(same);
  CHECK(f.pair_count() == solver.pair_count());
}

namespace {

//! Who adds to each particle, in order, when the symmetric pass visits the owners of `search`
//! (pair_pass.hpp): the owner i itself, then i at each j it owns.
template <bool pairs_once, class S>
std::vector<std::vector<std::uint32_t>> arrivals_in_blocks(const S& search, std::size_t n) {
  std::vector<std::vector<std::uint32_t>> arrivals(n);
  hvsph::for_each_owner_in_blocks<pairs_once>(
      search, n, [&](std::size_t i, hvsph::NeighbourBuffer& buffer) {
        arrivals[i].push_back(static_cast<std::uint32_t>(i));
        for (const std::uint32_t j : hvsph::owned_neighbours_of<pairs_once>(search, i, buffer))
          arrivals[j].push_back(static_cast<std::uint32_t>(i));
      });
  return arrivals;
}

}  // namespace

TEST_CASE(
    "the pass's blocks: each particle receives its pairs in colour order, for any thread count") {
  using Space = hvsph::Cartesian<3>;
  // 8000 particles in memory order, h over a factor 1.56: blocks of one colour run at once
  const hvsph::Particles<Space> p = lattice<Space>(20, 11);
  const std::size_t n = p.size();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> spread(0.8, 1.25);  // beyond CellList::close_h
  std::vector<double> h(n);
  for (double& value : h) value = 1.2 / 20 * spread(rng);
  const auto check = [&]<bool pairs_once>(const auto& search, std::size_t colours) {
    const hvsph::PassBlocks split = hvsph::pass_blocks<pairs_once>(search, n);
    CHECK(split.colours == colours);
    const std::size_t blocks = split.count(n);
    REQUIRE(blocks >= 2 * colours);  // blocks of one colour that run at once
    // the order the colours fix, stated independently: colour after colour, block after block
    std::vector<std::vector<std::uint32_t>> expected(n);
    hvsph::NeighbourBuffer buffer;
    for (std::size_t colour = 0; colour < split.colours; ++colour) {
      for (std::size_t b = colour; b < blocks; b += split.colours) {
        for (std::size_t i = b * split.size; i < std::min(n, (b + 1) * split.size); ++i) {
          expected[i].push_back(static_cast<std::uint32_t>(i));
          for (const std::uint32_t j : hvsph::owned_neighbours_of<pairs_once>(search, i, buffer))
            expected[j].push_back(static_cast<std::uint32_t>(i));
        }
      }
    }
    for (int threads = 1; threads <= 3; ++threads) {
      CAPTURE(threads);
#if defined(_OPENMP)
      omp_set_num_threads(threads);
#endif
      for (int repeat = 0; repeat < 3; ++repeat)
        CHECK(arrivals_in_blocks<pairs_once>(search, n) == expected);
    }
  };
  [[maybe_unused]] const int threads_before = hvsph::detail::team_threads();
  hvsph::CellList<Space> once, both;
  once.build_pairs_once(p.x, h, 2.0);  // some pairs listed with the earlier particle: 3 colours
  check.template operator()<true>(once, 3);
  both.build(p.x, h, 2.0);  // each pair both ways, the later j taken: 2 colours
  check.template operator()<false>(both, 2);
#if defined(_OPENMP)
  omp_set_num_threads(threads_before);
#endif
}

}  // namespace HVSPH_UNITY_ID

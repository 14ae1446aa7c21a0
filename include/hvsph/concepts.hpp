#pragma once
#include <concepts>
#include <cstdint>
#include <ranges>
#include <span>
#include <vector>

namespace hvsph {

//! A geometry: `D::dims` (int), `D::Vector` (Eigen fixed-size column), `D::has_geometric_sources`,
//! `D::has_axis`, `D::kernel_mass(m, x)` (mass in the kernel sums) and `D::volume(m, rho, x)`.
//! A geometry with sources (RZ) also has `D::pair_mass(m_j, x_i, h_i, x_j, h_j)`, the mass of j in
//! i's pair sums, a per-particle accumulator `D::HoopSum` filled by `D::add_to_hoop_sum(...)` over
//! the pairs, and `D::add_geometric_sources(state, h, hoop_sum, rate)`, which the solver calls once
//! per particle after its pair sums; one with an axis has `D::radial` (the index of r) and
//! `D::mirror(x)`, the reflection in the axis.
template <class D>
concept Dimension = requires(double m, const typename D::Vector& x) {
  typename D::Vector;
  { D::dims } -> std::convertible_to<int>;
  { D::has_geometric_sources } -> std::convertible_to<bool>;
  { D::has_axis } -> std::convertible_to<bool>;
  { D::kernel_mass(m, x) } -> std::convertible_to<double>;
  { D::volume(m, m, x) } -> std::convertible_to<double>;
};

//! A smoothing kernel: `K::support` (radius in units of h), `K::value<dims>(q, h)` = W and
//! `K::gradient<dims>(q, h)` = dW/dr (≤ 0), with q = r/h; the gradient also factorised as
//! `K::gradient_scale<dims>(h) * K::shape_slope(q)`, so that a pair loop evaluates the
//! h-dependent factor once per particle and no division per pair.
template <class K, class D>
concept Kernel = Dimension<D> && requires(double q, double h) {
  { K::support } -> std::convertible_to<double>;
  { K::template value<D::dims>(q, h) } -> std::convertible_to<double>;
  { K::template gradient<D::dims>(q, h) } -> std::convertible_to<double>;
  { K::template gradient_scale<D::dims>(h) } -> std::convertible_to<double>;
  { K::shape_slope(q) } -> std::convertible_to<double>;
};

//! Pressure and sound speed returned together by every equation of state.
struct EosState {
  double pressure;
  double sound_speed;
};

//! An equation of state p(ρ, e) and c(ρ, e): `eos.state(rho, e)` → EosState.
template <class E>
concept EquationOfState = requires(const E& eos, double rho, double e) {
  { eos.state(rho, e) } -> std::same_as<EosState>;
};

//! A range of neighbour indices: a std::span, or a list decoded as it is iterated.
template <class R>
concept NeighbourRange = std::ranges::input_range<R> &&
    std::convertible_to<std::ranges::range_reference_t<R>, std::uint32_t>;

//! A neighbour search: `build(x, h, support)` finds every pair closer than support·max(h_i, h_j);
//! `neighbours(i)` lists the j of particle i (never i itself), a NeighbourRange; `cell_order()` is
//! a permutation that puts particles in memory order of the search (identity if it has none);
//! `pair_count()` the number of directed pairs found. Optional: `build_pairs_once(x, h, support)`,
//! the same pairs each listed once (`pair_count()` then counts pairs), for the solver's symmetric
//! pass.
template <class S, class D>
concept NeighbourSearch = Dimension<D> &&
    requires(S s, const S& cs, const std::vector<typename D::Vector>& x,
             const std::vector<double>& h, double support, std::size_t i) {
  s.build(x, h, support);
  { cs.neighbours(i) } -> NeighbourRange;
  { cs.cell_order() } -> std::convertible_to<std::span<const std::uint32_t>>;
  { cs.pair_count() } -> std::convertible_to<std::size_t>;
};

}  // namespace hvsph

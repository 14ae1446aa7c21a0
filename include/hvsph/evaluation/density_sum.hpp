#pragma once
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "hvsph/detail/openmp.hpp"
#include "hvsph/evaluation/pair_pass.hpp"

namespace hvsph {

//! S(η) = Σ_{k ∈ Z^d} W(|k|Δ, ηΔ) Δ^d, the kernel sum of a particle of the cubic lattice of
//! spacing Δ over the lattice (itself included) with h = ηΔ, the smoothing rule's h on it; it does
//! not depend on Δ. The summation density divides by it, so that a lattice starts at its set-up
//! density (interaction/density_update.hpp).
template <class K, int Dims>
double lattice_kernel_sum(double eta) {
  const int reach = static_cast<int>(std::ceil(K::support * eta));
  double sum = 0.0;
  const auto add = [&](double r2) { sum += K::template value<Dims>(std::sqrt(r2) / eta, eta); };
  for (int a = -reach; a <= reach; ++a) {
    if constexpr (Dims == 1) {
      add(double(a) * a);
    } else {
      for (int b = -reach; b <= reach; ++b) {
        if constexpr (Dims == 2) {
          add(double(a) * a + double(b) * b);
        } else {
          for (int c = -reach; c <= reach; ++c) add(double(a) * a + double(b) * b + double(c) * c);
        }
      }
    }
  }
  return sum;
}

//! The summation density of the interactions that ask for it (I::DensityUpdate::summation):
//! ρ_i = Σ_j m_j W(r_ij, h_i) / S over the particles (of i's own material where the policy says
//! `per_material`) and their ghosts, i itself included (interaction/density_update.hpp); with
//! HybridDensity only where the own material's
//! Shepard sum Σ_j (m_j/ρ_j) W_ij / S reaches full_support; the others keep their continuity ρ,
//! but not below their own sum. Held particles keep their ρ.
//! Run by RateEvaluator (Ev) after the neighbour build and before the EOS; `summed[i]` says
//! whose ρ it set. In Cartesian geometry each pair once for both particles, in the blocks of the
//! pair pass (the same bits for any thread count); with ghosts or RZ a gather.
template <class Ev>
struct DensitySumPass {
  using D = typename Ev::Dim;
  using K = typename Ev::KernelType;

  template <class P, class Update>
  static void run(Ev& ev, P& p, const Update& update, double lattice_sum, std::vector<double>& sum,
                  std::vector<double>& shepard, std::vector<std::uint8_t>& summed) {
    const std::size_t n = p.size();
    sum.assign(n, 0.0);
    if constexpr (Update::hybrid) shepard.assign(n, 0.0);
    const auto kernel = [&ev](std::size_t i, double r) {
      return K::template value<D::dims>(r * ev.inverse_h_[i], ev.search_smoothing()[i]);
    };
    if constexpr (Ev::symmetric_pass) {
      ev.for_each_owner_in_blocks([&](std::size_t i, NeighbourBuffer& buffer) {
        double sum_i = 0.0, shepard_i = 0.0;
        const double mass_i = D::kernel_mass(p.m[i], p.x[i]);
        for (const std::uint32_t j : ev.owned_neighbours_of(i, buffer)) {
          if (Update::per_material && p.material[j] != p.material[i]) continue;
          const double r = (p.x[j] - p.x[i]).norm();
          const double mass_j = D::kernel_mass(p.m[j], p.x[j]);
          const double w_i = kernel(i, r), w_j = kernel(j, r);
          sum_i += mass_j * w_i;
          sum[j] += mass_i * w_j;
          if constexpr (Update::hybrid) {
            shepard_i += mass_j / p.rho[j] * w_i;
            shepard[j] += mass_i / p.rho[i] * w_j;
          }
        }
        sum[i] += sum_i;
        if constexpr (Update::hybrid) shepard[i] += shepard_i;
      });
    } else {
      const auto& x = ev.search_positions();
      HVSPH_PRAGMA(omp parallel HVSPH_TEAM) {  // one decoding buffer per thread
        NeighbourBuffer buffer;
        HVSPH_PRAGMA(omp for schedule(dynamic, 256))
        for (std::size_t i = 0; i < n; ++i) {
          double sum_i = 0.0, shepard_i = 0.0;
          for (const std::uint32_t j : neighbours_of(ev.search_, i, buffer)) {
            const std::size_t k = ev.source_of(j);
            if (Update::per_material && p.material[k] != p.material[i]) continue;
            // a ghost's planar mass is its source's (RZ: per particle, no division per pair)
            double mass_j = p.m[k];
            if constexpr (D::has_geometric_sources) mass_j = ev.kernel_mass_[k];
            const double w = kernel(i, (x[j] - p.x[i]).norm());
            sum_i += mass_j * w;
            if constexpr (Update::hybrid) shepard_i += mass_j / p.rho[k] * w;
          }
          sum[i] = sum_i;
          if constexpr (Update::hybrid) shepard[i] = shepard_i;
        }
      }
    }
    summed.resize(n);
    const double inverse_lattice_sum = 1.0 / lattice_sum;
    HVSPH_PARALLEL_FOR
    for (std::size_t i = 0; i < n; ++i) {
      const double mass_i = D::kernel_mass(p.m[i], p.x[i]);
      const double w_self = kernel(i, 0.0);
      bool take = true;
      if constexpr (Update::hybrid) {
        take =
            (shepard[i] + mass_i / p.rho[i] * w_self) * inverse_lattice_sum >= update.full_support;
      }
      if (p.held[i]) {  // a held layer keeps its state, ρ too (boundary/held_layers.hpp)
        summed[i] = 0;
        continue;
      }
      summed[i] = take;
      const double rho_sum = (sum[i] + mass_i * w_self) * inverse_lattice_sum;
      // a partial kernel sum is a lower bound of the density it samples: where the continuity ρ
      // of a hybrid particle has fallen below it (a fragment expanding freely), the sum holds it
      p.rho[i] = take ? rho_sum : std::max(p.rho[i], rho_sum);
    }
  }
};

}  // namespace hvsph

#pragma once
#include <Eigen/Core>
#include <Eigen/LU>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "hvsph/detail/openmp.hpp"
#include "hvsph/detail/symmetric_matrix.hpp"
#include "hvsph/evaluation/pair_pass.hpp"
#include "hvsph/interaction/pair.hpp"

namespace hvsph {

//! Kernel-corrected SPH gradients of p and v, exact for linear fields:
//! ∇q_i = (Σ_j V_j (q_j - q_i) ⊗ ∇_i W_ij) M_i⁻¹, M_i = Σ_j V_j (x_j - x_i) ⊗ ∇_i W_ij
//! (Randles & Libersky 1996, Comput Methods Appl Mech Eng 139, eq. 23), for the interactions
//! that reconstruct (I::needs_gradients). Of ∇v only its symmetric part is kept (the strain
//! rate), which is all the reconstruction reads. Run by RateEvaluator (Ev) on its own arrays.
template <class Ev>
struct GradientPass {
  using D = typename Ev::Dim;
  using Vector = typename D::Vector;
  using Matrix = Eigen::Matrix<double, D::dims, D::dims>;
  using SymmetricMatrix = detail::PackedSymmetric<D::dims>;

  static void run(Ev& ev) {
    if constexpr (Ev::symmetric_pass)
      each_pair_once(ev);
    else
      per_particle(ev);
  }

  //! M_i⁻¹, or zero where M_i is singular (too few neighbours to fit a gradient): then the
  //! gradients are zero, first order at that particle.
  static Matrix correction_inverse(const Matrix& m) {
    Matrix inverse = Matrix::Zero();
    bool invertible = false;
    if constexpr (D::dims == 1) {
      invertible = std::abs(m(0, 0)) > 0.0;
      if (invertible) inverse(0, 0) = 1.0 / m(0, 0);
    } else {
      double determinant = 0.0;
      m.computeInverseAndDetWithCheck(inverse, determinant, invertible, 1e-12 * m.norm());
    }
    return invertible ? inverse : Matrix::Zero();
  }

  //! Where the symmetric gradient pass keeps M_i and then M_i⁻¹ (symmetric, packed): in the
  //! rate and signal arrays, which nothing reads between the evaluation's start and the pair
  //! pass that overwrites them; 48 bytes a particle in 3D that need no array of their own. The
  //! first dims components are rates.dv[i], the others rates.drho[i], rates.de[i], signal[i].
  static SymmetricMatrix correction(const Ev& ev, std::size_t i) {
    constexpr int beyond_dv = SymmetricMatrix::SizeAtCompileTime - D::dims;
    static_assert(beyond_dv <= 3, "the rate and signal arrays hold the packed matrix");
    SymmetricMatrix m;
    m.template head<D::dims>() = ev.rates_.dv[i];
    if constexpr (beyond_dv > 0) m[D::dims] = ev.rates_.drho[i];
    if constexpr (beyond_dv > 1) m[D::dims + 1] = ev.rates_.de[i];
    if constexpr (beyond_dv > 2) m[D::dims + 2] = ev.signal_[i];
    return m;
  }
  static void set_correction(Ev& ev, std::size_t i, const SymmetricMatrix& m) {
    constexpr int beyond_dv = SymmetricMatrix::SizeAtCompileTime - D::dims;
    ev.rates_.dv[i] = m.template head<D::dims>();
    if constexpr (beyond_dv > 0) ev.rates_.drho[i] = m[D::dims];
    if constexpr (beyond_dv > 1) ev.rates_.de[i] = m[D::dims + 1];
    if constexpr (beyond_dv > 2) ev.signal_[i] = m[D::dims + 2];
  }
  static void add_to_correction(Ev& ev, std::size_t i, const SymmetricMatrix& m) {
    set_correction(ev, i, correction(ev, i) + m);
  }

  //! In Cartesian geometry, each pair once for both particles, in the blocks of the pair pass
  //! (the same bits for any thread count). Seen from j the pair's terms are i's with the volumes
  //! swapped: (x_i - x_j) ⊗ ∇_j W_ji = (x_j - x_i) ⊗ ∇_i W_ij and (q_i - q_j) ∇_j W_ji =
  //! (q_j - q_i) ∇_i W_ij. Two passes: M_i, inverted; then the sums with M_i⁻¹ applied to each
  //! term (the sums are linear in it), so that only ∇p and the symmetric part of ∇v are summed.
  static void each_pair_once(Ev& ev) {
    const auto& p = ev.particles();
    const std::size_t n = p.size();
    ev.rates_.resize(n);  // zero: the sums of M (correction)
    ev.signal_.assign(n, 0.0);
    ev.for_each_owner_in_blocks([&ev, &p](std::size_t i, NeighbourBuffer& buffer) {
      const double volume_i = p.m[i] * ev.inverse_density_[i];  // Cartesian m/ρ
      SymmetricMatrix sum = SymmetricMatrix::Zero();
      PairGeometry<D> g;
      for (const std::uint32_t j : ev.owned_neighbours_of(i, buffer)) {
        if (!ev.geometry(i, j, g)) continue;
        const double volume_j = p.m[j] * ev.inverse_density_[j];
        // (x_j - x_i) ⊗ ∇_i W_ij = -r W' e_ij ⊗ e_ij
        const SymmetricMatrix outer =
            detail::symmetric_outer<D::dims>(g.e_ij, -(g.r * g.dwdr) * g.e_ij);
        sum += volume_j * outer;
        add_to_correction(ev, j, volume_i * outer);
      }
      add_to_correction(ev, i, sum);
    });
    HVSPH_PARALLEL_FOR
    for (std::size_t i = 0; i < n; ++i) {
      const SymmetricMatrix inverse = detail::symmetric_part<D::dims>(
          correction_inverse(detail::unpack<D::dims>(correction(ev, i))));
      set_correction(ev, i, inverse);
    }
    ev.grad_p_.assign(n, Vector::Zero());
    ev.strain_rate_.assign(n, SymmetricMatrix::Zero());
    ev.for_each_owner_in_blocks([&ev, &p](std::size_t i, NeighbourBuffer& buffer) {
      const double volume_i = p.m[i] * ev.inverse_density_[i];  // Cartesian m/ρ
      const Matrix inverse_i = detail::unpack<D::dims>(correction(ev, i));
      Vector sum_p = Vector::Zero();
      SymmetricMatrix sum_v = SymmetricMatrix::Zero();
      PairGeometry<D> g;
      for (const std::uint32_t j : ev.owned_neighbours_of(i, buffer)) {
        if (!ev.geometry(i, j, g)) continue;
        const double volume_j = p.m[j] * ev.inverse_density_[j];
        const Vector grad_w = -g.dwdr * g.e_ij;  // ∇_i W_ij
        const Vector w_i = volume_j * (inverse_i * grad_w);
        const Vector w_j = volume_i * (detail::unpack<D::dims>(correction(ev, j)) * grad_w);
        const double dp = ev.pressure_[j] - ev.pressure_[i];
        const Vector dv = p.v[j] - p.v[i];
        sum_p += dp * w_i;
        sum_v += detail::symmetric_outer<D::dims>(dv, w_i);
        ev.grad_p_[j] += dp * w_j;
        ev.strain_rate_[j] += detail::symmetric_outer<D::dims>(dv, w_j);
      }
      ev.grad_p_[i] += sum_p;
      ev.strain_rate_[i] += sum_v;
    });
  }

  //! As a gather over each particle's neighbours and ghosts (RZ, walls).
  static void per_particle(Ev& ev) {
    const auto& p = ev.particles();
    const std::size_t n = p.size();
    ev.grad_p_.resize(n);
    ev.strain_rate_.resize(n);
    HVSPH_PRAGMA(omp parallel HVSPH_TEAM) {  // one decoding buffer per thread
      NeighbourBuffer buffer;
      HVSPH_PRAGMA(omp for schedule(dynamic, 256))
      for (std::size_t i = 0; i < n; ++i) {
        Matrix m = Matrix::Zero();
        Vector gp = Vector::Zero();
        Matrix gv = Matrix::Zero();
        PairGeometry<D> g;
        for (const std::uint32_t j : neighbours_of(ev.search_, i, buffer)) {
          if (!ev.geometry(i, j, g)) continue;
          const std::size_t k = ev.source_of(j);
          const double volume = D::volume(p.m[k], p.rho[k], p.x[k]);
          const Vector v_j = ev.neighbour_velocity(j);
          const Vector grad_w = -g.dwdr * g.e_ij;  // ∇_i W_ij
          m += (volume * g.r) * g.e_ij * grad_w.transpose();
          gp += (volume * (ev.pressure_[k] - ev.pressure_[i])) * grad_w;
          gv += volume * (v_j - p.v[i]) * grad_w.transpose();
        }
        const Matrix inverse = correction_inverse(m);
        ev.grad_p_[i] = inverse.transpose() * gp;
        ev.strain_rate_[i] = detail::symmetric_part<D::dims>(gv * inverse);
      }
    }
  }
};

}  // namespace hvsph

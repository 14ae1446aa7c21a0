#pragma once
#include <cmath>

#include "hvsph/detail/checks.hpp"

namespace hvsph {

// How an interaction's particles get their density (docs/physics.md §6, which says what each
// conserves). Each policy says whether the pair pass computes a continuity rate (`kinematic`:
// through the particles' velocities, else through the contact velocity U*), with which weights
// (`mass_weighted`: m_j, else the volumes m_j/ρ_j), and whether the rate evaluator sets ρ from the
// kernel sum (`summation`, `hybrid`), over the own material only (`per_material`).

//! What a density policy says, all false: a policy derives from it and sets what it does.
struct DensityUpdateFlags {
  static constexpr bool kinematic = false;
  static constexpr bool mass_weighted = false;
  static constexpr bool summation = false;
  static constexpr bool hybrid = false;
  static constexpr bool per_material = false;
};

//! Continuity through the contact velocity, seed eq. (11) as the project read it before issue
//! 18: dρ_i/dt = -2ρ_i Σ (m_j/ρ_j)(U_i - U*) W'/h. U* carries the pressure term
//! -(p_j - p_i)/(Z_i + Z_j), a diffusion of density that moves no particle: behind a strong shock
//! ρ stays below what the particles' spacing says (docs/validation.md, "density update").
struct ContactContinuity : DensityUpdateFlags {};

//! Continuity through the particles' own velocities with the neighbours' volumes,
//! dρ_i/dt = ρ_i Σ (m_j/ρ_j)(v_i - v_j)·∇_i W_ij (seed eq. 4 with m_j ρ_j/ρ_j read as m_j ρ_i/ρ_j,
//! the form of standard SPH here): where ρ runs low by a factor f the divergence it sums runs high
//! by 1/f, which feeds an expansion into vacuum.
struct KinematicContinuity : DensityUpdateFlags {
  static constexpr bool kinematic = true;
};

//! Continuity with mass weights, dρ_i/dt = Σ m_j (v_i - v_j)·∇_i W_ij: seed eq. (4) read
//! literally (m_j ρ_j/ρ_j = m_j), the time derivative of the kernel sum at fixed h. No volume of a
//! neighbour enters, so a density deficit does not feed on itself; ρ starts from the set-up's
//! values, so free surfaces keep their density.
struct MassContinuity : DensityUpdateFlags {
  static constexpr bool kinematic = true;
  static constexpr bool mass_weighted = true;
};

//! Summation density at every rate evaluation: ρ_i = Σ_j m_j W(r_ij, h_i) / S over all particles,
//! i itself included (Monaghan 1992, ARA&A 30, eq. 2.3): two gases in contact are one fluid to
//! it (summed per material, each would read the other as vacuum, and the pressure at the contact
//! would halve), with h_i from the ρ of the last
//! evaluation by the smoothing rule (Price 2012, J Comput Phys 231, eq. 10). S = Σ_k W(|k|Δ, ηΔ)Δ^d
//! is the same sum over the cubic lattice that every body of the project starts on, so a body at
//! rest starts at exactly its set-up density (p = 0 for a solid at ρ0); without it the 1D
//! lattice of the plate impacts (η = 1.45) would start 0.45 % dense, 0.33 GPa in aluminium. Mass is
//! exact; ρ follows the particles wherever they go, but a free surface reads the empty half of its
//! kernel as low density (use HybridDensity for solids with free surfaces). The pair pass computes
//! no rate.
struct SummationDensity : MassContinuity {
  static constexpr bool summation = true;
};

//! Summation where the kernel support is full of the particle's own material, mass-weighted
//! continuity (MassContinuity) elsewhere: near a free surface or another material (beyond the
//! seed; after the hybrid of Spheral's HybridSumDensity). Full means that the Shepard sum of the
//! own material, Σ_j (m_j/ρ_j) W_ij / S, is at least `full_support` (so a summed particle has no
//! other material within reach, and the sum is its own material's, as Spheral sums with
//! sumMassDensityOverAllNodeLists off: across a steel/aluminium interface a sum would mix the
//! densities of both). A continuity ρ never falls
//! below the particle's own kernel sum, a lower bound of the density there: the mass-weighted
//! rate does not vanish with ρ, and would take a freely expanding fragment below zero.
struct HybridDensity : SummationDensity {
  static constexpr bool hybrid = true;
  static constexpr bool per_material = true;
  double full_support = 0.999;

  HybridDensity() = default;
  explicit HybridDensity(double full_support_) : full_support(full_support_) {
    detail::require(std::isfinite(full_support) && full_support > 0.0 && full_support <= 1.0,
                    "HybridDensity", "full_support", "in (0, 1]", full_support);
  }
};

}  // namespace hvsph

#pragma once

namespace hvsph {

// How a Riemann-contact pair turns its contact solution into momentum and energy rates
// (docs/physics.md §7 has the proofs).

//! The seed's fluxes, eqs. (12)-(13): dv_i/dt = 2 Σ m_j p*/(ρ_i ρ_j) W' e_ij and
//! de_i/dt = -2 Σ m_j p*/(ρ_i ρ_j) (U_i - U*) W'. Energy-exact with the momentum equation
//! (the two halves of the pair's work meet at U*); its entropy production is ≥ 0 per particle
//! with the seed's own continuity only, and has no sign with a density that follows the particles.
struct SeedEnergyFlux {
  static constexpr bool compatible = false;
  static constexpr bool dissipates_in_expansion = true;
  static constexpr bool conducts = false;
};

//! The compatible flux (beyond the seed): the contact pressure split as p* = p̄_Z + p_d, p̄_Z the
//! impedance-weighted mean (Z_j p_i + Z_i p_j)/(Z_i + Z_j) that p* has without a velocity jump and
//! p_d = p* - p̄_Z the part that the jump adds (Z_iZ_j/(Z_i + Z_j)(U_i - U_j) for the acoustic
//! solver); then
//!   dv_i/dt = Σ m_j (p_i/ρ_i² + p_j/ρ_j² + p_d (1/ρ_i² + 1/ρ_j²)) W' e_ij,
//!   de_i/dt = Σ m_j (p_i/ρ_i² + ½ p_d (1/ρ_i² + 1/ρ_j²)) (v_i - v_j)·∇_i W_ij,
//! with the mass-weighted continuity dρ_i/dt = Σ m_j (v_i - v_j)·∇_i W_ij. Total energy is exact
//! pair by pair, and each particle's entropy production per pair is
//! ½ m_j p_d (1/ρ_i² + 1/ρ_j²)(v_i - v_j)·∇_i W_ij, ≥ 0 because p_d is kept with the sign of the
//! closing velocity (set to 0 where a reconstructed state would give it the other sign). It is
//! the variational SPH momentum equation (Price 2012, J Comput Phys 231, §2.4-2.5) with the
//! contact solver as its dissipation, as in Monaghan 1997 (J Comput Phys 136, §4) with
//! K v_sig/ρ̄ replaced by the solver's impedance.
struct CompatibleEnergyFlux {
  static constexpr bool compatible = true;
  static constexpr bool dissipates_in_expansion = true;
  static constexpr bool conducts = false;
};

//! The compatible flux with p_d = 0 for pairs that move apart: dissipation in compression only,
//! as an artificial viscosity has it (Monaghan 1997, §4), so that a smooth release is
//! isentropic. The acoustic solver's p_d < 0 of a separating pair heats the released material,
//! and with a Grüneisen Γ0 ≈ 2 that heat pushes a free surface 0.8-1.3 % too fast at 6.7-10 km/s
//! (docs/validation.md). Without it violent expansions (debris clouds in RZ) are less robust.
struct CompatibleCompressionFlux {
  static constexpr bool compatible = true;
  static constexpr bool dissipates_in_expansion = false;
  static constexpr bool conducts = false;
};

//! The compatible flux with Price's artificial conductivity added (Price 2008, J Comput Phys 227,
//! eq. 28, α_u = 1, v_sig = sqrt(|p_i - p_j|/ρ̄): ArtificialConductivity of heat_flux.hpp): heat
//! flows from the hotter particle of a pair to the colder where their pressures differ, so the
//! pressure blip that a contact set up sharp leaves behind diffuses away, and a contact in
//! pressure balance is left alone. Energy stays exact pair by pair; the pair's entropy grows
//! (heat flows down the gradient of e), though not each particle's.
struct CompatibleConductingFlux {
  static constexpr bool compatible = true;
  static constexpr bool dissipates_in_expansion = true;
  static constexpr bool conducts = true;
};

}  // namespace hvsph

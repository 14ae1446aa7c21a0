// docs/architecture.md, "Adding an interaction": a user-defined pair interaction (the listing
// there, verbatim), run on the seed's shock tube against the exact solution.
#include <cstdio>
#include <hvsph/hvsph.hpp>
#include <hvsph/scene/shock_tube_run.hpp>

//! Standard SPH in the p/ρ² form, no viscosity (Monaghan 1992, ARA&A 30).
//! dv_i/dt = -Σ_j m_j (p_i/ρ_i² + p_j/ρ_j²) ∇_i W_ij, de_i/dt = (p_i/ρ_i²) Σ_j m_j v_ij·∇_i W_ij.
struct PressureOverRhoSquared {
  static constexpr bool needs_gradients = false;  // no gradient pass, plain PairState
  template <hvsph::Dimension D>
  using State = hvsph::PairState<D>;

  template <hvsph::Dimension D>
  hvsph::PairRate<D> rate(const State<D>& i, const State<D>& j,
                          const hvsph::PairGeometry<D>& g) const {
    // ∇_i W_ij = -dW/dr e_ij, so v_ij·∇_i W_ij = -dW/dr (U_i - U_j)
    const double v_dot_grad = -g.dwdr * (hvsph::axial_velocity(i, g) - hvsph::axial_velocity(j, g));
    const double pi = i.p / (i.rho * i.rho), pj = j.p / (j.rho * j.rho);
    hvsph::PairRate<D> out;
    out.drho = j.mass * i.rho / j.rho * v_dot_grad;   // continuity, seed eq. (4)
    out.dv = (j.mass * (pi + pj) * g.dwdr) * g.e_ij;  // momentum
    out.de = j.mass * pi * v_dot_grad;                // energy
    return out;
  }
  template <hvsph::Dimension D>
  double signal_velocity(const State<D>& i, const State<D>& j,
                         const hvsph::PairGeometry<D>& g) const {
    return hvsph::monaghan_signal_velocity(i, j, g);
  }
};
static_assert(hvsph::PairInteraction<PressureOverRhoSquared, hvsph::Axisymmetric>);

int main() {
  hvsph::ShockTube tube = hvsph::shock_tube_case("seed-kbar").tube;
  tube.particles = 200;
  hvsph::SolverSettings settings;
  settings.eta = 1.45;  // the tubes' smoothing rule (docs/tube-settings.md)
  const hvsph::ShockTubeResult r =
      hvsph::simulate_shock_tube(tube, PressureOverRhoSquared{}, settings);
  std::printf(
      "seed-kbar, %d particles, p/rho^2 SPH without viscosity: L1 rho %.3e, L1 u %.3e, "
      "L1 p %.3e, energy drift %.1e\n",
      tube.particles, r.l1_rho, r.l1_u, r.l1_p, r.energy_drift);
}

// docs/architecture.md, "Adding an effect": a user-written effect (the listing there, verbatim),
// added to a solver by its type alone: a gas slab moving through a resistive medium slows down
// and heats up, with the total energy kept.
#include <cmath>
#include <cstdio>
#include <hvsph/hvsph.hpp>

//! Linear drag with frictional heating: dv/dt = -v/τ and de/dt = |v|²/τ, so that the kinetic
//! energy the drag takes goes into the internal energy (d/dt (½|v|² + e) = 0 per particle).
//! The drag relaxes v over τ: to follow it to about 1e-3 over a few τ, it votes dt ≤ τ/10.
template <hvsph::Dimension D>
struct FrictionHeating {
  double tau = 1.0;  //!< relaxation time of the velocity

  static const char* name() { return "friction_heating"; }
  void validate() const {
    if (!(std::isfinite(tau) && tau > 0.0)) {
      throw std::invalid_argument("FrictionHeating: tau must be > 0, got " + std::to_string(tau));
    }
  }
  void add_rates(const hvsph::Particles<D>& p, hvsph::Rates<D>& r) const {
    for (std::size_t i = 0; i < p.size(); ++i) {
      r.dv[i] -= p.v[i] / tau;
      r.de[i] += p.v[i].squaredNorm() / tau;
    }
  }
  hvsph::TimeStepVote time_step(const hvsph::Particles<D>&, const hvsph::Rates<D>&) const {
    return {0.1 * tau, 0};
  }
};
static_assert(hvsph::Effect<FrictionHeating<hvsph::Line>, hvsph::Line>);

int main() {
  using D = hvsph::Line;
  using Drag = hvsph::Effects<FrictionHeating<D>>;
  using Slab = hvsph::Solver<D, hvsph::CubicBSpline, hvsph::Riemann, hvsph::IdealGas, Drag>;
  hvsph::Particles<D> p;  // ρ = 1, p = 0.4 (e = 1, γ = 1.4), moving at 1 along +x
  for (int i = 0; i < 200; ++i)
    p.add(D::Vector(0.005 * (i + 0.5)), D::Vector(1.0), 0.005, 1.0, 1.0);
  const double tau = 0.008;  // (the Courant step is about 0.0012: the effect's vote limits)
  Slab slab(std::move(p), {hvsph::IdealGas(1.4)}, {}, {}, Drag{{FrictionHeating<D>{tau}}});
  const hvsph::Budget<D> before = slab.budget();
  std::size_t limited = 0;  // steps that the effect's vote limited
  slab.run_until(2.0 * tau, [&](const Slab&, const hvsph::TimeStepInfo& step) {
    limited += step.limit == hvsph::TimeStepLimit::effect;
  });
  const hvsph::Budget<D> after = slab.budget();
  // the centre of mass slows as exp(-t/τ): the pair forces cancel in the sum
  const double velocity = after.momentum[0] / after.mass;
  std::printf("mean velocity %.9f (exp(-t/tau) %.9f, excess %.3e)\n", velocity, std::exp(-2.0),
              velocity / std::exp(-2.0) - 1.0);
  std::printf("kinetic %.6f -> %.6f, internal %.6f -> %.6f\n", before.kinetic, after.kinetic,
              before.internal, after.internal);
  std::printf("energy change %.3e\n",
              hvsph::relative_change(before.total_energy(), after.total_energy()));
  std::printf("steps %zu, %zu limited by %s\n", slab.steps(), limited, FrictionHeating<D>::name());
}

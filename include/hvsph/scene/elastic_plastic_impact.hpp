//! \file elastic_plastic_impact.hpp
//! The plate impact of PlateImpact with strength: both plates of one library material, with a
//! strength model (von Mises with G0 and Y0 by default, or Steinberg-Guinan), run with any
//! interaction of the plate impacts, and measured against the exact two-wave solution of
//! analysis/elastic_plastic.hpp: the elastic precursor's speed and stress, the plastic wave's
//! speed and stress (docs/physics.md §8).
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "hvsph/analysis/conservation.hpp"
#include "hvsph/analysis/elastic_plastic.hpp"
#include "hvsph/interaction/standard.hpp"
#include "hvsph/material/library.hpp"
#include "hvsph/material/solid.hpp"
#include "hvsph/material/steinberg_guinan.hpp"
#include "hvsph/scene/plate_impact.hpp"

namespace hvsph {

//! Outcome of a plate impact with strength; NaN where nothing was left to measure.
struct TwoWaveResult {
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  //! km/s and GPa (σ_x = p - S_xx, compression > 0), measured: the precursor's speed (of its
  //! half-amplitude point, between two profiles) and the median stress behind it; the same of
  //! the plastic wave (its point halfway between the two stresses). Below the HEL there is no
  //! plastic wave: its two stay NaN.
  double elastic_precursor_speed = nan;
  double elastic_precursor_stress = nan;
  double plastic_wave_speed = nan;
  double plastic_stress = nan;
  ElasticPlasticImpact exact{};
  double longitudinal_sound_speed = 0.0;  //!< c_L = √((K + 4G/3)/ρ0), K = ρ0 c0² (eq. S5)
  double hugoniot_elastic_limit = 0.0;    //!< (K + 4G/3) Y/(2G), small strain (eq. S7)
  //! The plastic shock's speed in the laboratory from the exact solution: through material
  //! compressed to η1 and moving at u1.
  double exact_plastic_wave_speed = 0.0;
  double profile_times[2] = {0.0, 0.0};  //!< µs, the two profiles measured
  int flyer_particles = 0;
  int target_particles = 0;
  std::size_t steps = 0;
  double wall_seconds = 0.0;
  double energy_drift = 0.0;  //!< |E(t_end) - E(0)|/E(0)
};

namespace detail {
//! The profile of σ_x = p - S_xx (in `p`) of a 1D solver with strength.
template <class S>
LineProfile longitudinal_stress_profile(const S& solver) {
  const auto& deviator = solver.particles().fields.template get<DeviatoricStress>();
  LineProfile f = line_profile(solver);
  for (std::size_t k = 0; k < f.x.size(); ++k) f.p[k] -= deviator[f.index[k]][0];  // S_xx
  return f;
}
//! Median of the profile's `p` over x in [from, to] (NaN when none is there).
inline double median_between(const LineProfile& f, double from, double to) {
  std::vector<double> kept;
  for (std::size_t k = 0; k < f.x.size(); ++k) {
    if (f.x[k] >= from && f.x[k] <= to) kept.push_back(f.p[k]);
  }
  return median(std::move(kept));
}
}  // namespace detail

//! Runs `setup` (flyer and target of one library material, so that the exact solution is the
//! symmetric one) with strength and measures the two waves. Profiles at t2 = 0.8 min(the
//! precursor reaching the target's rear, the flyer's elastic release reaching the interface)
//! and t1 = t2/2 (both at c_L: the first to arrive). Throws std::invalid_argument for two
//! materials or one without strength data.
template <class Interaction = Standard<>, Kernel<Line> K = CubicBSpline, class Strength = VonMises>
TwoWaveResult simulate_elastic_plastic_impact(
    const PlateImpact& setup, SolverSettings settings = PlateImpact::recommended_settings(),
    Interaction interaction = {}) {
  setup.validate();
  settings.validate();
  const std::string flyer = setup.flyer.name, target = setup.target.name;
  if (flyer != target) {
    throw std::invalid_argument(
        "PlateImpact: strength needs one material for flyer and target "
        "(the exact two-wave solution is the symmetric impact's), got '" +
        flyer + "' and '" + target + "'");
  }
  const Material& m = setup.target;
  using Elastic = Solid<MieGruneisen, Strength>;
  const Elastic solid = material_model<Elastic>(m);
  const auto start = std::chrono::steady_clock::now();
  TwoWaveResult r;
  if constexpr (std::is_same_v<Strength, VonMises>) {
    r.exact = elastic_plastic_impact(m.eos(), m.shear_modulus(), m.yield_stress(), setup.velocity);
  } else {  // G and Y of the state (eq. S7 with the model's own G and Y)
    r.exact = elastic_plastic_impact(m.eos(), solid.strength, setup.velocity);
  }
  const double k = m.rho0 * m.c0 * m.c0;
  r.longitudinal_sound_speed = std::sqrt((k + 4.0 * m.shear_modulus() / 3.0) / m.rho0);
  r.hugoniot_elastic_limit =
      (k + 4.0 * m.shear_modulus() / 3.0) * m.yield_stress() / (2.0 * m.shear_modulus());
  r.exact_plastic_wave_speed =
      r.exact.plastic.wave_speed * (1.0 - r.exact.elastic.strain) + r.exact.elastic.velocity;
  r.flyer_particles = setup.flyer_particles();
  r.target_particles = setup.particles;
  const double flyer_thickness = r.flyer_particles * setup.spacing();
  const double arrival =
      std::min(setup.target_thickness, 2.0 * flyer_thickness) / r.longitudinal_sound_speed;
  r.profile_times[1] = setup.t_end ? *setup.t_end : 0.8 * arrival;
  r.profile_times[0] = 0.5 * r.profile_times[1];

  Solver<Line, K, Interaction, Elastic> solver(setup.build(), {solid, solid}, interaction,
                                               settings);
  const Budget<Line> before = solver.budget();
  solver.run_until(r.profile_times[0]);
  const detail::LineProfile early = detail::longitudinal_stress_profile(solver);
  solver.run_until(r.profile_times[1]);
  const detail::LineProfile late = detail::longitudinal_stress_profile(solver);
  r.steps = solver.steps();
  r.energy_drift = relative_change(before.total_energy(), solver.budget().total_energy());
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const double dt = r.profile_times[1] - r.profile_times[0];
  const bool plastic = !r.exact.elastic_only;
  const double precursor = plastic ? r.exact.elastic.stress : r.exact.plastic.stress;
  const double x2 = detail::target_front(late, 0.5 * precursor);
  r.elastic_precursor_speed = (x2 - detail::target_front(early, 0.5 * precursor)) / dt;
  // the interface: the profile's first target particle (material 1)
  const auto first_target = std::find(late.material.begin(), late.material.end(), 1);
  const double interface = late.x[static_cast<std::size_t>(first_target - late.material.begin())];
  const double plastic_level = 0.5 * (r.exact.elastic.stress + r.exact.plastic.stress);
  const double back = plastic ? detail::target_front(late, plastic_level) : interface;
  // the middle 40 % of each plateau, away from both of its fronts
  r.elastic_precursor_stress =
      detail::median_between(late, x2 - 0.7 * (x2 - back), x2 - 0.3 * (x2 - back));
  if (plastic) {
    r.plastic_wave_speed = (back - detail::target_front(early, plastic_level)) / dt;
    r.plastic_stress = detail::median_between(late, back - 0.7 * (back - interface),
                                              back - 0.3 * (back - interface));
  }
  return r;
}

//! A compiled interaction of the plate impacts with strength under its run-time name
//! (PlateImpactInteractions, hvsph/interaction/named.hpp).
struct ElasticPlasticScheme {
  const char* name;
  const char* description;
  TwoWaveResult (*run)(const PlateImpact&, const SolverSettings&);
};

namespace detail {
template <class Strength>
struct RunElasticPlasticImpact {
  template <class Interaction>
  static TwoWaveResult of(const PlateImpact& setup, const SolverSettings& settings) {
    return simulate_elastic_plastic_impact<Interaction, CubicBSpline, Strength>(setup, settings);
  }
};
}  // namespace detail

//! The interactions the plate-impact example compiles with Steinberg-Guinan plates: the standard
//! one and the default Riemann scheme (each strength model is one more solver per interaction).
using SteinbergGuinanPlateInteractions = InteractionList<Standard<>, RiemannHybridCompression>;

//! The strength models the plate-impact example runs: "von-mises, steinberg-guinan".
inline std::string elastic_plastic_model_names() {
  return std::string(VonMises::name()) + ", " + SteinbergGuinan::name();
}

//! Every interaction the plate-impact example runs with strength model `model` (von Mises:
//! PlateImpactInteractions; Steinberg-Guinan: SteinbergGuinanPlateInteractions; or other
//! InteractionLists). Throws std::invalid_argument naming an unknown model and the known ones.
//! A template, so that only a translation unit that calls it compiles the runs.
template <class VonMisesInteractions = PlateImpactInteractions,
          class SteinbergGuinanInteractions = SteinbergGuinanPlateInteractions>
const std::vector<ElasticPlasticScheme>& elastic_plastic_schemes(
    const std::string& model = VonMises::name()) {
  static const std::vector<ElasticPlasticScheme> von_mises =
      scheme_table<ElasticPlasticScheme, detail::RunElasticPlasticImpact<VonMises>>(
          VonMisesInteractions{});
  static const std::vector<ElasticPlasticScheme> steinberg_guinan =
      scheme_table<ElasticPlasticScheme, detail::RunElasticPlasticImpact<SteinbergGuinan>>(
          SteinbergGuinanInteractions{});
  if (model == VonMises::name()) return von_mises;
  if (model == SteinbergGuinan::name()) return steinberg_guinan;
  throw std::invalid_argument("unknown strength model '" + model +
                              "' (known: " + elastic_plastic_model_names() + ")");
}

//! The scheme called `name` with strength model `model`; throws std::invalid_argument listing
//! the known names.
template <class VonMisesInteractions = PlateImpactInteractions,
          class SteinbergGuinanInteractions = SteinbergGuinanPlateInteractions>
const ElasticPlasticScheme& elastic_plastic_scheme(const std::string& name,
                                                   const std::string& model = VonMises::name()) {
  return detail::find_named(
      elastic_plastic_schemes<VonMisesInteractions, SteinbergGuinanInteractions>(model), name,
      "interaction");
}

}  // namespace hvsph

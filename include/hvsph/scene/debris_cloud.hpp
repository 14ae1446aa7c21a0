#pragma once
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "hvsph/analysis/conservation.hpp"
#include "hvsph/analysis/debris_cloud.hpp"
#include "hvsph/detail/checks.hpp"
#include "hvsph/detail/named.hpp"
#include "hvsph/eos/mie_gruneisen.hpp"
#include "hvsph/interaction/named.hpp"
#include "hvsph/kernel/cubic_bspline.hpp"
#include "hvsph/material/library.hpp"
#include "hvsph/scene/bodies.hpp"
#include "hvsph/solver.hpp"

namespace hvsph {

//! A projectile striking a plate normally (seed §5), in mm, µs, km/s.
struct DebrisCloud {
  std::string projectile_shape = "sphere";  //!< sphere, cylinder, rod or disk
  double diameter = 9.6;                    //!< projectile diameter
  double length = 0.0;                      //!< cylinder length (rod, disk); unused for a sphere
  double plate_thickness = 0.8;
  double plate_radius = 0.0;  //!< 0: the default, see resolved_plate_radius()
  double velocity = 6.68;
  double t_end = 7.2;    //!< after first contact
  double spacing = 0.2;  //!< lattice spacing (the seed's particle size)
  std::string projectile_material = "al2024-t4";
  std::string plate_material = "al6061-t6";
  //! The strength model of a run with strength (DebrisCloudSolid): von-mises or
  //! steinberg-guinan (steinberg_guinan_model_names); unused without strength.
  std::string strength_model = "von-mises";

  //! The plate radius used: the given one, or 1.5 projectile diameters (at least D/2 + 5 mm),
  //! wide enough that the plate's cut-off edge stays outside the cloud at 7.2 µs.
  double resolved_plate_radius() const {
    return plate_radius > 0.0 ? plate_radius : std::max(1.5 * diameter, 0.5 * diameter + 5.0);
  }

  //! Where the cloud's points are measured: in a tube of half the projectile's radius about
  //! the shot line (docs/validation.md, "Characteristic points").
  CloudPointDefinition cloud_point_definition() const {
    CloudPointDefinition def;
    def.tube_radius = 0.25 * diameter;
    return def;
  }

  //! The projectile's shape as the builders take it.
  ProjectileShape shape() const {
    if (projectile_shape == "sphere") return Sphere{diameter};
    return Cylinder{diameter, length};
  }

  //! Throws naming the first bad parameter (sizes against the spacing come from the builders).
  void validate() const {
    const char* where = "DebrisCloud";
    detail::require(projectile_shape == "sphere" || projectile_shape == "cylinder" ||
                        projectile_shape == "rod" || projectile_shape == "disk",
                    where, "projectile", "sphere, cylinder, rod or disk", projectile_shape);
    detail::require_positive(where, "diameter", diameter);
    if (projectile_shape != "sphere") detail::require_positive(where, "length", length);
    detail::require_positive(where, "plate_thickness", plate_thickness);
    detail::require(std::isfinite(plate_radius) && plate_radius >= 0.0, where, "plate_radius",
                    ">= 0 (0: default)", plate_radius);
    detail::require(plate_radius == 0.0 || plate_radius >= 0.5 * diameter, where, "plate_radius",
                    ">= the projectile radius " + detail::to_text(0.5 * diameter), plate_radius);
    detail::require_positive(where, "velocity", velocity);
    detail::require_positive(where, "t_end", t_end);
    detail::require_positive(where, "spacing", spacing);
    find_material(projectile_material);
    find_material(plate_material);
    detail::require(strength_model == "von-mises" || strength_model == "steinberg-guinan", where,
                    "strength_model", steinberg_guinan_model_names(), strength_model);
    shape().validate(spacing);
    Plate{plate_thickness, resolved_plate_radius()}.validate(spacing);
  }
};

//! Experimental and seed values of a case's characteristic velocities (km/s), where known.
struct CloudReference {
  double front;
  double centre;
  double rear;
};

//! A preset of seed §5, with what the seed says of it.
struct DebrisCloudCase {
  const char* name;
  const char* description;
  DebrisCloud scene;
  int snapshots;  //!< pictures over the run (the formation case shows a sequence)
  std::optional<CloudReference> experiment;  //!< Piekutowski 1993, seed Table 1
  std::optional<CloudReference> seed_sph;    //!< the seed's own SPH, seed Table 1
};

namespace detail {
inline DebrisCloud sphere_on_plate(double diameter, double plate, double velocity) {
  DebrisCloud s;
  s.diameter = diameter;
  s.plate_thickness = plate;
  s.velocity = velocity;
  return s;
}
inline DebrisCloud cylinder_on_plate(const char* shape, double diameter, double length,
                                     double velocity) {
  DebrisCloud s = sphere_on_plate(diameter, 2.0, velocity);
  s.projectile_shape = shape;
  s.length = length;
  return s;
}
}  // namespace detail

//! Every case of seed §5 (a 9.6 mm 2024-T4 sphere unless said; 6061-T6 plates; 7.2 µs).
inline const std::vector<DebrisCloudCase>& debris_cloud_cases() {
  using detail::cylinder_on_plate;
  using detail::sphere_on_plate;
  static const std::vector<DebrisCloudCase> cases{
      {"formation", "seed §5.1, Fig. 3: 9.6 mm sphere, 2 mm plate, 8 km/s, formation sequence",
       sphere_on_plate(9.6, 2.0, 8.0), 9, std::nullopt, std::nullopt},
      {"4-1289", "seed §5.2, Fig. 4a, Table 1: 0.8 mm plate, 6.68 km/s",
       sphere_on_plate(9.6, 0.8, 6.68), 5, CloudReference{6.6, 6.4, 4.9},
       CloudReference{6.8, 6.4, 4.7}},
      {"4-1291", "seed §5.2, Fig. 4b, Table 1: 1.6 mm plate, 6.71 km/s",
       sphere_on_plate(9.6, 1.6, 6.71), 5, CloudReference{6.3, 6.1, 3.9},
       CloudReference{6.3, 6.3, 3.9}},
      {"4-1353", "seed §5.2, Fig. 4c: 4.0 mm plate, 6.68 km/s (scattered fragments)",
       sphere_on_plate(9.6, 4.0, 6.68), 5, std::nullopt, std::nullopt},
      {"v3", "seed §5.3, Fig. 5: 2 mm plate, 3 km/s (plugging)", sphere_on_plate(9.6, 2.0, 3.0), 5,
       std::nullopt, std::nullopt},
      {"v8", "seed §5.3, Fig. 5: 2 mm plate, 8 km/s", sphere_on_plate(9.6, 2.0, 8.0), 5,
       std::nullopt, std::nullopt},
      {"v10", "seed §5.3, Fig. 5: 2 mm plate, 10 km/s", sphere_on_plate(9.6, 2.0, 10.0), 5,
       std::nullopt, std::nullopt},
      {"sphere", "seed §5.4, Fig. 6 (shot 4-1515): 5.6 mm sphere, 2 mm plate, 4.98 km/s",
       sphere_on_plate(5.6, 2.0, 4.98), 5, std::nullopt, std::nullopt},
      {"cylinder", "seed §5.4, Fig. 6 (shot 4-1553): 5 x 5 mm cylinder, 2 mm plate, 5.22 km/s",
       cylinder_on_plate("cylinder", 5.0, 5.0, 5.22), 5, std::nullopt, std::nullopt},
      {"rod", "seed §5.4, Fig. 6 (shot 4-1554): 4 x 14 mm rod, 2 mm plate, 4.97 km/s",
       cylinder_on_plate("rod", 4.0, 14.0, 4.97), 5, std::nullopt, std::nullopt},
      {"disk", "seed §5.4, Fig. 6 (shot 4-1511): 14 x 0.6 mm disk, 2 mm plate, 5.01 km/s",
       cylinder_on_plate("disk", 14.0, 0.6, 5.01), 5, std::nullopt, std::nullopt},
  };
  return cases;
}

//! The case called `name`; throws std::invalid_argument listing the known names.
inline const DebrisCloudCase& debris_cloud_case(const std::string& name) {
  return detail::find_named(debris_cloud_cases(), name, "case");
}

//! What a debris-cloud run measured.
template <Dimension D>
struct DebrisCloudResult {
  CloudVelocities velocities;        //!< u_c1, u_c2, u_c4 and the mass centres
  std::vector<CloudPoints> samples;  //!< points over the fitting window
  Budget<D> initial, final;
  std::size_t particles = 0;
  std::size_t steps = 0;
  double wall_seconds = 0.0;
  double fit_from = 0.0;  //!< the fitting window [fit_from, t_end] after contact
};

//! Solver settings of the debris clouds: the defaults with η = 1.3 (about 21 neighbours in 2D,
//! 45 in 3D).
inline SolverSettings debris_cloud_settings() {
  SolverSettings s;
  s.eta = 1.3;
  return s;
}

//! The interactions the debris_cloud example compiles, by their names of
//! hvsph/interaction/named.hpp; its default is `riemann-nc` (RiemannNoCohesion).
using DebrisCloudInteractions =
    InteractionList<Standard<>, RiemannNoCohesion, RiemannKinematicNoCohesion, Riemann2NoCohesion,
                    Riemann, RiemannHybridNoCohesion>;

//! The interactions the debris_cloud example compiles with strength: the standard interaction
//! and its default Riemann scheme (docs/physics.md §8, eqs. S4 and S10).
using DebrisCloudSolidInteractions = InteractionList<Standard<>, RiemannHybridNoCohesion>;

//! The materials of a debris cloud with strength (docs/physics.md §8): Steinberg-Guinan, whose
//! parameters DebrisCloud::strength_model picks, the library's or the elastic-perfectly plastic
//! G0 and Y0 (von Mises, the same bits as VonMises): one solid type compiled for both.
using DebrisCloudSolid = Solid<MieGruneisen, SteinbergGuinan>;
//! The same with spall that stays (PersistentSpall).
using DebrisCloudSpallingSolid = Solid<MieGruneisen, SteinbergGuinan, PersistentSpall>;

namespace detail {
//! Library material m as material model M of a debris cloud: with the scene's strength model
//! where M is a Steinberg-Guinan solid (DebrisCloudSolid), else material_model<M>(m).
template <class M>
M debris_cloud_material(const Material& m, [[maybe_unused]] const DebrisCloud& scene) {
  if constexpr (requires { requires std::is_same_v<decltype(M::strength), SteinbergGuinan>; }) {
    return material_model<M>(m, scene.strength_model);
  } else {
    return material_model<M>(m);
  }
}
}  // namespace detail

//! The particles of `scene` at its spacing: the projectile half a spacing before the plate
//! (impact_scene; time is counted from first contact, debris_cloud_contact_time after the start).
template <BodyDimension D>
Particles<D> debris_cloud_particles(const DebrisCloud& scene) {
  return impact_scene<D>(scene.shape(), Plate{scene.plate_thickness, scene.resolved_plate_radius()},
                         scene.velocity, find_material(scene.projectile_material),
                         find_material(scene.plate_material), scene.spacing, 0.5 * scene.spacing);
}

//! When the projectile of debris_cloud_particles touches the plate.
inline double debris_cloud_contact_time(const DebrisCloud& scene) {
  return 0.5 * scene.spacing / scene.velocity;
}

//! The materials of `scene` as material model M: the projectile's (material 0), the plate's.
template <class M>
std::vector<M> debris_cloud_materials(const DebrisCloud& scene) {
  return {detail::debris_cloud_material<M>(find_material(scene.projectile_material), scene),
          detail::debris_cloud_material<M>(find_material(scene.plate_material), scene)};
}

//! The solver of a debris cloud: on one process, the Solver without options; on a distributed
//! Domain (MpiDomain, hvsph/mpi.hpp), the same with that domain.
template <class D, class I, class M, class Domain>
using DebrisCloudSolver =
    std::conditional_t<Domain::distributed, Solver<D, CubicBSpline, I, M, Domain>,
                       Solver<D, CubicBSpline, I, M>>;

//! Runs `scene` in geometry D with interaction I and material model M (MieGruneisen, or
//! DebrisCloudSolid for strength). Time is counted from first contact (the
//! projectile starts half a spacing before the plate). on_snapshot(solver, time_after_contact,
//! index) is called at `snapshots` evenly spaced times in (0, t_end] and at t = 0; the cloud's
//! points are sampled 21 times over the last 30 % of the run and fitted for their velocities.
//! On a distributed `domain` every rank runs it (on_snapshot sees each rank's solver), the cloud
//! is sampled from every rank's particles on rank 0, and only rank 0's result has velocities.
template <class D, class I, class M = MieGruneisen, class Domain = OneProcess, class OnSnapshot>
DebrisCloudResult<D> simulate_debris_cloud(const DebrisCloud& scene, int snapshots,
                                           OnSnapshot&& on_snapshot,
                                           const SolverSettings& settings = debris_cloud_settings(),
                                           I interaction = {}, Domain domain = {}) {
  scene.validate();
  detail::require(snapshots >= 1, "simulate_debris_cloud", "snapshots", ">= 1", snapshots);
  settings.validate();
  Particles<D> particles = debris_cloud_particles<D>(scene);
  const auto start = std::chrono::steady_clock::now();
  const std::size_t count = particles.size();
  std::vector<M> materials = debris_cloud_materials<M>(scene);
  const auto make_solver = [&] {
    if constexpr (Domain::distributed) {
      return DebrisCloudSolver<D, I, M, Domain>(std::move(particles), std::move(materials),
                                                interaction, settings, {}, {}, std::move(domain));
    } else {
      return DebrisCloudSolver<D, I, M, Domain>(std::move(particles), std::move(materials),
                                                interaction, settings);
    }
  };
  auto solver = make_solver();
  const double contact = debris_cloud_contact_time(scene);
  DebrisCloudResult<D> result;
  result.initial = solver.budget();
  result.particles = count;
  result.fit_from = 0.7 * scene.t_end;
  solver.run_until(contact);
  on_snapshot(solver, 0.0, 0);
  constexpr int fit_samples = 21;
  int next_snapshot = 1, next_sample = 0;
  const auto snapshot_time = [&](int k) { return scene.t_end * k / snapshots; };
  const auto sample_time = [&](int k) {
    return result.fit_from + (scene.t_end - result.fit_from) * k / (fit_samples - 1);
  };
  constexpr double never = std::numeric_limits<double>::infinity();
  while (next_snapshot <= snapshots || next_sample < fit_samples) {
    const double t_snap = next_snapshot <= snapshots ? snapshot_time(next_snapshot) : never;
    const double t_sample = next_sample < fit_samples ? sample_time(next_sample) : never;
    const double t_next = std::min(t_snap, t_sample);
    solver.run_until(contact + t_next);
    if (t_sample <= t_next) {
      const auto sample = [&](const auto& particles) {
        result.samples.push_back(cloud_points(particles, t_next, scene.plate_thickness, 0,
                                              scene.cloud_point_definition()));
      };
      if constexpr (Domain::distributed) {  // every rank's particles, on rank 0
        if (solver.domain().ranks() == 1) {
          sample(solver.particles());  // (in memory order: the sums of one process)
        } else {
          const auto all = solver.domain().gathered(solver.particles());
          if (solver.domain().rank() == 0) sample(all);
        }
      } else {
        sample(solver.particles());
      }
      ++next_sample;
    }
    if (t_snap <= t_next) {
      on_snapshot(solver, t_next, next_snapshot);
      ++next_snapshot;
    }
  }
  if (!result.samples.empty()) result.velocities = cloud_velocities(result.samples);
  result.final = solver.budget();
  result.steps = solver.steps();
  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace hvsph

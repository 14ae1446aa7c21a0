#pragma once
// From a checked Scene to the library's builders: the command-line overrides (--coarsen,
// --end-time), the builders' own checks (sizes against spacings, the set-ups' domains) as
// located issues, and the particles and materials of the run.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include <hvsph/dimension/axisymmetric.hpp>
#include <hvsph/dimension/cartesian.hpp>
#include <hvsph/eos/ideal_gas.hpp>
#include <hvsph/eos/mie_gruneisen.hpp>
#include <hvsph/interaction/standard.hpp>
#include <hvsph/material/library.hpp>
#include <hvsph/material/solid.hpp>
#include <hvsph/material/steinberg_guinan.hpp>
#include <hvsph/particles.hpp>
#include <hvsph/scene/bodies.hpp>
#include <hvsph/scene/debris_cloud.hpp>
#include <hvsph/scene/noh.hpp>
#include <hvsph/scene/sedov.hpp>
#include <hvsph/scene/shock_tube.hpp>
#include <hvsph/solver.hpp>

#include "scene.hpp"

namespace runner {

//! The solver settings a scene asks for.
inline hvsph::SolverSettings settings_of(const Scene& s) {
  hvsph::SolverSettings out;
  out.courant = s.courant;
  out.acceleration = s.acceleration;
  out.eta = s.eta;
  out.min_dt_fraction = s.min_dt_fraction;
  out.reorder_every = s.reorder_every;
  out.integrator = s.integrator;
  return out;
}

//! The debris-cloud description of an impact scene (projectile and target sizes, spacing,
//! velocity, end time), whose cloud_point_definition() the summary uses.
inline hvsph::DebrisCloud debris_cloud_of(const Scene& s) {
  const BodySpec& p = s.bodies[s.impact->projectile];
  const BodySpec& t = s.bodies[s.impact->target];
  hvsph::DebrisCloud c;
  c.projectile_shape = p.shape;
  c.diameter = p.diameter;
  c.length = p.length;
  c.plate_thickness = t.thickness;
  c.plate_radius = t.radius;
  c.velocity = p.velocity;
  c.t_end = s.end_time;
  c.spacing = p.spacing;
  c.projectile_material = s.materials[p.material].name;
  c.plate_material = s.materials[t.material].name;
  return c;
}

//! The gap between the projectile's front and the target's base (default half a spacing).
inline double impact_gap(const Scene& s) {
  return s.impact->gap.value_or(0.5 * s.bodies[s.impact->projectile].spacing);
}

//! The axial length of a body's shape.
inline double axial_extent(const BodySpec& b) {
  if (b.shape == "sphere") return b.diameter;
  if (b.shape == "plate") return b.thickness;
  return b.length;
}

//! The smallest size of a body's shape (each must be at least its spacing).
inline double smallest_size(const BodySpec& b) {
  if (b.shape == "sphere") return b.diameter;
  if (b.shape == "cylinder") return std::min(b.diameter, b.length);
  if (b.shape == "plate") return b.radius > 0.0 ? std::min(b.thickness, b.radius) : b.thickness;
  return b.length;
}

//! z of each body's base: the given one, or for an impact's projectile its front `gap` before
//! the target's base.
inline double base_of(const Scene& s, std::size_t k) {
  const BodySpec& b = s.bodies[k];
  if (b.z) return *b.z;
  return *s.bodies[s.impact->target].z - impact_gap(s) - axial_extent(b);
}

//! The ShockTube of a shock-tube set-up.
inline hvsph::ShockTube shock_tube_of(const Scene& s) {
  const SetupSpec& u = *s.setup;
  hvsph::ShockTube t;
  t.left = {u.left.density, u.left.velocity, u.left.pressure};
  t.right = {u.right.density, u.right.velocity, u.right.pressure};
  t.gamma_left = s.materials[u.left.material].gamma;
  t.gamma_right = s.materials[u.right.material].gamma;
  t.x0 = u.x0;
  t.domain_lo = u.domain_lo;
  t.domain_hi = u.domain_hi;
  t.t_end = s.end_time;
  t.particles = u.particles;
  t.pressure_ramp = u.pressure_ramp;
  return t;
}

inline hvsph::SedovBlast sedov_of(const Scene& s) {
  const SetupSpec& u = *s.setup;
  hvsph::SedovBlast b;
  b.gamma = s.materials[u.material].gamma;
  b.density = u.density;
  b.blast_energy = u.blast_energy;
  b.ambient_energy = u.energy;
  b.end_time = s.end_time;
  b.extent = u.extent;
  b.spacing = u.spacing;
  b.deposit_radius = u.deposit_radius;
  return b;
}

inline hvsph::NohImplosion noh_of(const Scene& s) {
  const SetupSpec& u = *s.setup;
  hvsph::NohImplosion n;
  n.gamma = s.materials[u.material].gamma;
  n.density = u.density;
  n.speed = u.speed;
  n.energy = u.energy;
  n.end_time = s.end_time;
  n.extent = u.extent;
  n.axial_length = u.axial_length;
  n.spacing = u.spacing;
  n.held_end_layers = u.held_end_layers;
  return n;
}

//! --coarsen F: every spacing times F (and Sedov's deposit radius; a shock tube: its particle
//! count over F, at least 20). --end-time T: the end time; times given as {"count": N} are
//! spread over the new end time, listed times beyond T are dropped (T is always an output time).
//! Returns a note for each other thing it changed (a Sedov or Noh set-up's extent, grown; a body's
//! spacing, capped at its smallest size).
inline std::vector<std::string> apply_overrides(Scene& s, std::optional<double> coarsen,
                                                std::optional<double> end_time) {
  std::vector<std::string> notes;
  if (coarsen) {
    s.coarsen = *coarsen;
    for (BodySpec& b : s.bodies) b.spacing *= *coarsen;
    if (s.setup) {
      s.setup->spacing *= *coarsen;
      s.setup->deposit_radius *= *coarsen;
      s.setup->particles =
          std::max(20, static_cast<int>(std::lround(s.setup->particles / *coarsen)));
    }
  }
  if (end_time) {
    const double t = *end_time;
    const auto respread = [t](std::vector<double>& times, const std::optional<int>& count) {
      if (count) {
        times = detail::evenly_spaced(t, *count);
      } else {
        std::erase_if(times, [t](double x) { return x > t; });
      }
    };
    respread(s.output_times, s.output_count);
    respread(s.checkpoint_times, s.checkpoint_count);
    if (s.output_times.empty() || s.output_times.back() != t) s.output_times.push_back(t);
    s.end_time = t;
  }
  // A body thinner than its coarsened spacing keeps one spacing across: the spacing is capped at
  // the body's smallest size (without --coarsen such a body stays an error).
  if (coarsen) {
    for (std::size_t k = 0; k < s.bodies.size(); ++k) {
      BodySpec& b = s.bodies[k];
      const double least = smallest_size(b);
      if (b.spacing > least && least > 0.0) {
        notes.push_back("--coarsen " + hvsph::detail::to_text(*coarsen) + ": bodies[" +
                        std::to_string(k) + "].spacing capped at " + hvsph::detail::to_text(least) +
                        ", the body's smallest size, instead of " +
                        hvsph::detail::to_text(b.spacing));
        b.spacing = least;
      }
    }
  }
  // A coarser lattice needs room: a Sedov or Noh set-up's extent grows to what its checks ask
  // (Sedov: beyond the shock by more than 4 spacings; Noh: at least 4 spacings), one spacing
  // more; bodies keep their sizes (a plate thinner than the spacing stays an error).
  if (coarsen && s.setup && (s.setup->type == "sedov" || s.setup->type == "noh")) {
    SetupSpec& u = *s.setup;
    const bool sedov = u.type == "sedov";
    const double least = sedov ? sedov_of(s).shock_radius() + 4.0 * u.spacing : 4.0 * u.spacing;
    if (sedov ? !(u.extent > least) : !(u.extent >= least)) {
      const double grown = least + u.spacing;
      notes.push_back("--coarsen " + hvsph::detail::to_text(*coarsen) +
                      ": setup.extent grown from " + hvsph::detail::to_text(u.extent) + " to " +
                      hvsph::detail::to_text(grown) + " to hold the set-up on the coarser lattice");
      u.extent = grown;
    }
  }
  return notes;
}

//! Calls f(shape) with the library shape of a body (2d, rz, 3d).
template <class F>
void with_shape(const BodySpec& b, F&& f) {
  if (b.shape == "sphere") {
    f(hvsph::Sphere{b.diameter});
  } else if (b.shape == "cylinder") {
    f(hvsph::Cylinder{b.diameter, b.length});
  } else {
    f(hvsph::Plate{b.thickness, b.radius});
  }
}

//! The builders' own checks, after the overrides, each as an issue at its place; throws
//! SceneError with all of them.
inline void check_buildable(const Scene& s) {
  std::vector<Issue> issues;
  // the spacings a message quotes are the scene's times --coarsen's factor: say so
  const std::string coarsened = s.coarsen == 1.0
                                    ? ""
                                    : " (with --coarsen " + hvsph::detail::to_text(s.coarsen) +
                                          ": every spacing is " +
                                          hvsph::detail::to_text(s.coarsen) + " times the scene's)";
  const auto check = [&](const std::string& where, auto&& f) {
    try {
      f();
    } catch (const std::invalid_argument& e) {
      issues.push_back({where, std::string(e.what()) + coarsened});
    }
  };
  for (std::size_t k = 0; k < s.bodies.size(); ++k) {
    const BodySpec& b = s.bodies[k];
    const std::string where = "bodies[" + std::to_string(k) + "]";
    if (b.shape == "slab") {
      check(where, [&] { hvsph::detail::require_resolved("Slab", "length", b.length, b.spacing); });
      continue;
    }
    with_shape(b, [&](const auto& shape) {
      check(where, [&] {
        hvsph::Body<std::decay_t<decltype(shape)>>{shape, 0.0, b.density, b.velocity, b.energy, 0}
            .validate(b.spacing);
      });
    });
  }
  if (s.setup) {
    if (s.setup->type == "shock-tube") check("setup", [&] { shock_tube_of(s).validate(); });
    if (s.setup->type == "sedov") check("setup", [&] { sedov_of(s).validate(); });
    if (s.setup->type == "noh") check("setup", [&] { noh_of(s).validate(); });
  }
  if (!issues.empty()) throw SceneError(std::move(issues));
}

//! The interaction of type I with the scene's parameters.
template <class I>
I make_interaction(const InteractionSpec& spec) {
  I out{};
  if constexpr (requires { out.viscosity.alpha; }) {
    out.viscosity = hvsph::MonaghanViscosity(spec.alpha, spec.beta);
  }
  if constexpr (requires { out.heat_flux.alpha_u; }) {
    out.heat_flux = hvsph::ArtificialConductivity(spec.heat_flux_alpha);
  }
  return out;
}

//! The scene's materials as equations of state of type E (all of one kind, checked).
template <class E>
std::vector<E> make_materials(const Scene& s) {
  std::vector<E> out;
  for (const MaterialSpec& m : s.materials) {
    if constexpr (std::is_same_v<E, hvsph::MieGruneisen>) {
      out.emplace_back(m.rho0, m.c0, m.s, m.gamma0, m.p_min, m.fragments);
    } else if constexpr (std::is_same_v<
                             E, hvsph::Solid<hvsph::MieGruneisen, hvsph::SteinbergGuinan>>) {
      const hvsph::MieGruneisen eos(m.rho0, m.c0, m.s, m.gamma0, m.p_min, m.fragments);
      out.push_back(E{eos, hvsph::SteinbergGuinan(
                               eos, m.strength == "steinberg-guinan"
                                        ? hvsph::find_material(m.library).steinberg_guinan
                                        : hvsph::SteinbergGuinanParameters::perfectly_plastic(
                                              m.shear_modulus, m.yield_stress))});
    } else {
      out.emplace_back(m.gamma);
    }
  }
  return out;
}

//! The particles of a 1d slab: n = round(length/Δ) equal cells (at least 1).
inline std::size_t slab_cells(const BodySpec& b) {
  return static_cast<std::size_t>(std::max(1.0, std::round(b.length / b.spacing)));
}

//! A 1d plate impact: two solid slabs in contact (the first's top at the second's base, to
//! 1e-9 of the spacing), the first (the flyer) closing on the second (the target).
struct SlabImpact {
  std::size_t flyer, target;  //!< body indices
};

//! The plate impact of a 1d scene, if it is one (SlabImpact).
inline std::optional<SlabImpact> slab_impact(const Scene& s) {
  if (s.dimension != "1d" || s.setup || s.bodies.size() != 2 || s.material_model() == "ideal-gas") {
    return std::nullopt;
  }
  const bool first_below = *s.bodies[0].z < *s.bodies[1].z;
  const SlabImpact out{first_below ? 0u : 1u, first_below ? 1u : 0u};
  const BodySpec &f = s.bodies[out.flyer], &t = s.bodies[out.target];
  const bool touching = std::abs(*f.z + f.length - *t.z) <= 1e-9 * std::min(f.spacing, t.spacing);
  if (!touching || !(f.velocity > t.velocity)) return std::nullopt;
  return out;
}

//! A scene's material as the library's Hugoniot needs it (rho0, c0, s, Γ0, p_min).
inline hvsph::Material hugoniot_material(const MaterialSpec& m) {
  hvsph::Material out{};
  out.name = m.name.c_str();
  out.description = "";
  out.source = "";
  out.rho0 = m.rho0;
  out.c0 = m.c0;
  out.s = m.s;
  out.gamma0 = m.gamma0;
  out.p_min = m.p_min;
  return out;
}

//! "bodies[k] 'name'", or "bodies[k]" for a body without a name.
inline std::string body_label(const Scene& s, std::size_t k) {
  const std::string& name = s.bodies[k].name;
  return "bodies[" + std::to_string(k) + "]" + (name.empty() ? "" : " '" + name + "'");
}

//! The particles of a scene in geometry D. Set-ups build their own (their material 0, and 1 for
//! a tube's right side, renamed to the scene's materials); bodies are filled in their order.
template <class D>
hvsph::Particles<D> build_particles(const Scene& s) {
  hvsph::Particles<D> p;
  if (s.setup) {
    const SetupSpec& u = *s.setup;
    std::vector<std::uint16_t> rename{static_cast<std::uint16_t>(u.material)};
    if constexpr (std::is_same_v<D, hvsph::Line>) {
      if (u.type == "shock-tube") {
        p = shock_tube_of(s).build(s.eta, u.held_layers);
        rename = {static_cast<std::uint16_t>(u.left.material),
                  static_cast<std::uint16_t>(u.right.material)};
      } else {
        p = noh_of(s).build<D>();
      }
    } else if constexpr (std::is_same_v<D, hvsph::Plane>) {
      throw std::logic_error("hvsph-run: a 2d scene with a set-up (parse() refuses it)");
    } else {
      p = u.type == "sedov" ? sedov_of(s).build<D>() : noh_of(s).build<D>();
    }
    for (std::uint16_t& m : p.material) m = rename[m];
    return p;
  }
  std::vector<std::size_t> starts;  // the first particle of each body
  for (std::size_t k = 0; k < s.bodies.size(); ++k) {
    const BodySpec& b = s.bodies[k];
    const std::size_t before = p.size();
    starts.push_back(before);
    const double z = base_of(s, k);
    const auto material = static_cast<std::uint16_t>(b.material);
    if constexpr (std::is_same_v<D, hvsph::Line>) {
      // A slab [z, z + length] of n = round(length/Δ) equal cells, one particle at each centre.
      const std::size_t n = slab_cells(b);
      const double dx = b.length / static_cast<double>(n);
      for (std::size_t i = 0; i < n; ++i) {
        p.add(hvsph::Line::Vector(z + (static_cast<double>(i) + 0.5) * dx),
              hvsph::Line::Vector(b.velocity), b.density * dx, b.density, b.energy, material);
      }
    } else {
      with_shape(b, [&](const auto& shape) {
        const hvsph::Body<std::decay_t<decltype(shape)>> body{shape,      z,        b.density,
                                                              b.velocity, b.energy, material};
        try {
          hvsph::add_body(p, body, b.spacing);
        } catch (const std::invalid_argument&) {
          // add_body found an earlier body's particle inside this one: say, by name, whose
          for (std::size_t i = 0; i < before; ++i) {
            if (shape.contains(p.x[i][0] - z, hvsph::detail::axis_distance<D>(p.x[i]))) {
              const auto j = static_cast<std::size_t>(
                  std::upper_bound(starts.begin(), starts.end(), i) - starts.begin() - 1);
              throw std::invalid_argument(
                  body_label(s, k) + " overlaps " + body_label(s, j) +
                  " (bodies must not overlap): " + body_label(s, j) + " has a particle at " +
                  hvsph::detail::position_text<D>(p.x[i]) + ", inside " + body_label(s, k));
            }
          }
          throw;  // another of its checks
        }
      });
    }
    if (b.held) std::fill(p.held.begin() + static_cast<std::ptrdiff_t>(before), p.held.end(), 1);
  }
  return p;
}

}  // namespace runner

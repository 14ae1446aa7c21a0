#pragma once
// Geometry builders for impact scenes: the seed's projectiles (spheres and cylinders; a long
// rod and a disk are both cylinders) and the plate they strike, filled with particles on a
// regular lattice of spacing Δ (the seed uses Δ = 0.2 mm), in RZ (Axisymmetric), in 2D planar
// (Plane) and in 3D (Space). Units: mm, mg, µs (ρ in mg/mm³ = g/cm³, v in mm/µs = km/s, e in
// mm²/µs² = MJ/kg).
//
// Conventions. Every shape is symmetric about the impact axis z, which is coordinate 0 in every
// geometry: a position is (z, r) in RZ, (z, y) in 2D and (z, x, y) in 3D. In 2D planar a shape
// is its section through the axis, a prism of unit depth (plane strain): a sphere is a disk (an
// infinite circular cylinder lying across the plane), a cylinder and a plate are rectangles, and
// masses are per unit depth. A shape's own origin is the
// point of its base (its face or pole of smallest z) on the axis, so `contains(z_rel, r)` takes
// z_rel ∈ [0, axial_extent()] and a Body is placed by the z of its base. In `impact_scene` the
// projectile moves in +z toward a plate whose struck face (its base) is at z = 0; the
// projectile's base is its rear.
#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "hvsph/concepts.hpp"
#include "hvsph/detail/checks.hpp"
#include "hvsph/dimension/axisymmetric.hpp"
#include "hvsph/dimension/cartesian.hpp"
#include "hvsph/material/library.hpp"
#include "hvsph/particles.hpp"

namespace hvsph {

namespace detail {

//! Throws unless the size `parameter` of the shape `where` is finite, > 0 and at least one
//! lattice spacing (a body thinner than Δ cannot be resolved): "Plate: thickness must be >=
//! spacing 0.2, got 0.1".
inline void require_resolved(const char* where, const char* parameter, double size,
                             double spacing) {
  require_positive(where, "spacing", spacing);
  require_positive(where, parameter, size);
  require(size >= spacing, where, parameter, ">= spacing " + to_text(spacing), size);
}

}  // namespace detail

//! A solid sphere of the given diameter (mm); its origin is the pole of smallest z, its centre
//! at z_rel = diameter/2.
struct Sphere {
  double diameter = 0.0;  //!< mm

  //! "Sphere", for messages.
  const char* name() const { return "Sphere"; }
  //! Length along z: the diameter.
  double axial_extent() const { return diameter; }
  //! Largest distance from the axis: the radius.
  double radial_extent() const { return 0.5 * diameter; }
  //! π D³/6.
  double volume() const { return std::numbers::pi * diameter * diameter * diameter / 6.0; }
  //! Area of the section through the axis (2D planar: the disk's), π D²/4.
  double section_area() const { return 0.25 * std::numbers::pi * diameter * diameter; }
  //! Whether (z_rel, r), z_rel from the base pole, lies in the closed ball.
  bool contains(double z_rel, double r) const {
    const double radius = radial_extent(), dz = z_rel - radius;
    return dz * dz + r * r <= radius * radius;
  }
  //! Throws unless spacing > 0 and the diameter is finite and >= spacing.
  void validate(double spacing) const {
    detail::require_resolved(name(), "diameter", diameter, spacing);
  }
};

//! A solid circular cylinder, axis along z, of the given diameter and length (mm); its origin
//! is the centre of its base (face of smallest z). A long rod (length > diameter) and a disk
//! (length < diameter) are both cylinders.
struct Cylinder {
  double diameter = 0.0;  //!< mm
  double length = 0.0;    //!< along z, mm

  //! "Cylinder", for messages.
  const char* name() const { return "Cylinder"; }
  //! Length along z.
  double axial_extent() const { return length; }
  //! Largest distance from the axis: the radius.
  double radial_extent() const { return 0.5 * diameter; }
  //! π D² L/4.
  double volume() const { return 0.25 * std::numbers::pi * diameter * diameter * length; }
  //! Area of the section through the axis (2D planar: the rectangle's), D L.
  double section_area() const { return diameter * length; }
  //! Whether (z_rel, r), z_rel from the base, lies in the closed cylinder.
  bool contains(double z_rel, double r) const {
    return z_rel >= 0.0 && z_rel <= length && r <= radial_extent();
  }
  //! Throws unless spacing > 0 and diameter and length are finite and >= spacing.
  void validate(double spacing) const {
    detail::require_resolved(name(), "diameter", diameter, spacing);
    detail::require_resolved(name(), "length", length, spacing);
  }
};

//! A circular target plate, normal to z, of the given thickness and radius (mm); its origin is
//! the centre of its base (face of smallest z: the struck face in `impact_scene`, where the
//! plate spans [0, thickness]). In 3D it is a disk, not a square slab.
struct Plate {
  double thickness = 0.0;  //!< along z, mm
  double radius = 0.0;     //!< mm

  //! "Plate", for messages.
  const char* name() const { return "Plate"; }
  //! Thickness along z.
  double axial_extent() const { return thickness; }
  //! Largest distance from the axis: the radius.
  double radial_extent() const { return radius; }
  //! π R² t.
  double volume() const { return std::numbers::pi * radius * radius * thickness; }
  //! Area of the section through the axis (2D planar: the strip's), 2 R t.
  double section_area() const { return 2.0 * radius * thickness; }
  //! Whether (z_rel, r), z_rel from the base, lies in the closed plate.
  bool contains(double z_rel, double r) const {
    return z_rel >= 0.0 && z_rel <= thickness && r <= radius;
  }
  //! Throws unless spacing > 0 and thickness and radius are finite and >= spacing.
  void validate(double spacing) const {
    detail::require_resolved(name(), "thickness", thickness, spacing);
    detail::require_resolved(name(), "radius", radius, spacing);
  }
};

//! A shape a Body can have: axisymmetric about z, origin on the axis at its base (smallest z),
//! with `contains(z_rel, r)`, `volume()`, `section_area()`, `axial_extent()`, `radial_extent()`,
//! `name()` and `validate(spacing)`.
template <class S>
concept BodyShape = requires(const S& s, double z_rel, double r) {
  { s.contains(z_rel, r) } -> std::same_as<bool>;
  { s.volume() } -> std::convertible_to<double>;
  { s.section_area() } -> std::convertible_to<double>;
  { s.axial_extent() } -> std::convertible_to<double>;
  { s.radial_extent() } -> std::convertible_to<double>;
  { s.name() } -> std::convertible_to<std::string>;
  s.validate(r);
};

//! A projectile shape chosen at run time: a Sphere or a Cylinder (rod or disk), with the shapes'
//! common interface (each member forwards to the alternative held). Converts implicitly from
//! either, so `impact_scene<Axisymmetric>(Sphere{9.6}, ...)` works.
struct ProjectileShape {
  std::variant<Sphere, Cylinder> shape;  //!< the alternative held

  //! A spherical projectile.
  ProjectileShape(const Sphere& sphere) : shape(sphere) {}  // NOLINT: implicit on purpose
  //! A cylindrical projectile (rod or disk).
  ProjectileShape(const Cylinder& cylinder) : shape(cylinder) {}  // NOLINT: implicit on purpose

  //! "Sphere" or "Cylinder".
  const char* name() const {
    return std::visit([](const auto& s) { return s.name(); }, shape);
  }
  //! Length along z of the shape held.
  double axial_extent() const {
    return std::visit([](const auto& s) { return s.axial_extent(); }, shape);
  }
  //! Radius of the shape held.
  double radial_extent() const {
    return std::visit([](const auto& s) { return s.radial_extent(); }, shape);
  }
  //! Volume of the shape held.
  double volume() const {
    return std::visit([](const auto& s) { return s.volume(); }, shape);
  }
  //! Section area of the shape held.
  double section_area() const {
    return std::visit([](const auto& s) { return s.section_area(); }, shape);
  }
  //! Whether (z_rel, r), z_rel from the base, lies in the shape held.
  bool contains(double z_rel, double r) const {
    return std::visit([z_rel, r](const auto& s) { return s.contains(z_rel, r); }, shape);
  }
  //! Validates the shape held.
  void validate(double spacing) const {
    std::visit([spacing](const auto& s) { s.validate(spacing); }, shape);
  }
};

//! A homogeneous body: a shape placed on the z axis by the z of its base, of one material
//! (ρ0, e) moving along z at one velocity.
template <BodyShape S>
struct Body {
  S shape;                     //!< the body's shape
  double z = 0.0;              //!< z of the base (smallest z; a projectile's rear), mm
  double density = 0.0;        //!< initial density ρ0, mg/mm³ = g/cm³
  double velocity = 0.0;       //!< initial axial velocity v_z, mm/µs = km/s
  double energy = 0.0;         //!< initial specific internal energy, mm²/µs² = MJ/kg
  std::uint16_t material = 0;  //!< index into the solver's material table

  //! z of the top (largest z; a projectile's front).
  double front() const { return z + shape.axial_extent(); }
  //! Analytic mass ρ0 V of the body; the lattice mass approaches it as Δ → 0 (RZ, 3D).
  double mass() const { return density * shape.volume(); }
  //! Analytic mass per unit depth ρ0 A of the body in 2D planar (A its section_area).
  double mass_per_depth() const { return density * shape.section_area(); }

  //! Throws naming the first bad value: the shape's sizes against the spacing, then z,
  //! density, velocity and energy ("Body (Sphere): density must be > 0, got 0").
  void validate(double spacing) const {
    shape.validate(spacing);
    const std::string where = std::string("Body (") + shape.name() + ")";
    detail::require(std::isfinite(z), where, "z", "finite", z);
    detail::require_positive(where, "density", density);
    detail::require(std::isfinite(velocity), where, "velocity", "finite", velocity);
    detail::require(std::isfinite(energy), where, "energy", "finite", energy);
  }
};

//! The geometries bodies can be built in: RZ (Axisymmetric), 2D planar (Plane) and 3D (Space),
//! each with the impact axis z as coordinate 0.
template <class D>
concept BodyDimension = Dimension<D> &&
    (std::same_as<D, Axisymmetric> || std::same_as<D, Plane> || std::same_as<D, Space>);

namespace detail {

//! The axial layers of a body of length `extent` on a lattice of spacing Δ: n = round(extent/Δ)
//! layers (at least 1) at z_rel = (k + ½)Δ + offset, k = 0 … n-1, with offset = (extent - nΔ)/2
//! so that they are symmetric about the body's mid-plane (a sphere's centre). When extent is a
//! multiple of Δ (to 1e-9 relative) offset is exactly 0 and the layers are the cell centres
//! (k + ½)Δ; otherwise |offset| ≤ Δ/4, so the outer layers lie between Δ/4 and 3Δ/4 inside
//! the end faces.
struct AxialLayers {
  std::size_t count;  //!< n
  double offset;      //!< of the layers from (k + ½)Δ
};

//! The axial layers of a body of length `extent` at spacing Δ (see AxialLayers).
inline AxialLayers axial_layers(double extent, double spacing) {
  const double ratio = extent / spacing;
  const double n = std::max(1.0, std::round(ratio));
  const bool multiple = std::abs(ratio - n) <= 1e-9 * n;
  return {static_cast<std::size_t>(n), multiple ? 0.0 : 0.5 * (extent - n * spacing)};
}

//! Calls visit(position, mass) for every lattice cell of `body` whose centre lies inside its
//! shape. Axial layers: AxialLayers. RZ: rings at r_l = (l + ½)Δ of mass 2π r ρ Δ², the exact
//! mass of the annular cell [r - Δ/2, r + Δ/2] × Δ since π((r + Δ/2)² - (r - Δ/2)²) = 2π r Δ
//! (Axisymmetric::ring_mass). 2D planar: a square lattice y = (j + ½)Δ, symmetric under y → -y,
//! each particle of mass ρ Δ² per unit depth. 3D: a simple cubic lattice (x, y) = ((i + ½)Δ,
//! (j + ½)Δ), so no particle sits on the axis and the lattice is symmetric under x → -x and
//! y → -y, each particle of mass ρ Δ³. Every body is thus a midpoint-rule quadrature of its
//! volume (2D: its section): exact in RZ and 2D for a cylinder or plate whose radius and length
//! are multiples of Δ.
template <BodyDimension D, BodyShape S, class Visit>
void for_each_cell(const Body<S>& body, double spacing, Visit&& visit) {
  const AxialLayers layers = axial_layers(body.shape.axial_extent(), spacing);
  const double reach = body.shape.radial_extent();
  // Cells per side: enough that every centre within `reach` of the axis is visited.
  const auto across = static_cast<long>(std::ceil(reach / spacing)) + 1;
  const auto centre = [spacing](long index) {
    return (static_cast<double>(index) + 0.5) * spacing;
  };
  for (std::size_t k = 0; k < layers.count; ++k) {
    const double z_rel = centre(static_cast<long>(k)) + layers.offset;
    const double z = body.z + z_rel;
    if constexpr (std::same_as<D, Axisymmetric>) {
      for (long l = 0; l < across; ++l) {
        const double r = centre(l);
        if (body.shape.contains(z_rel, r)) {
          visit(Axisymmetric::Vector(z, r),
                Axisymmetric::ring_mass(body.density, r, spacing * spacing));
        }
      }
    } else if constexpr (std::same_as<D, Plane>) {
      const double cell_mass = body.density * spacing * spacing;
      for (long j = -across; j < across; ++j) {
        const double y = centre(j);
        if (body.shape.contains(z_rel, std::abs(y))) visit(Plane::Vector(z, y), cell_mass);
      }
    } else {
      const double cell_mass = body.density * spacing * spacing * spacing;
      for (long i = -across; i < across; ++i) {
        const double x = centre(i);
        for (long j = -across; j < across; ++j) {
          const double y = centre(j);
          if (body.shape.contains(z_rel, std::sqrt(x * x + y * y))) {
            visit(Space::Vector(z, x, y), cell_mass);
          }
        }
      }
    }
  }
}

}  // namespace detail

//! Number of particles add_body would add for `body` at spacing Δ (counted on the lattice, not
//! estimated), without building them. Throws as Body::validate.
template <BodyDimension D, BodyShape S>
std::size_t particle_count(const Body<S>& body, double spacing) {
  body.validate(spacing);
  std::size_t count = 0;
  detail::for_each_cell<D>(body, spacing, [&count](const typename D::Vector&, double) { ++count; });
  return count;
}

namespace detail {

//! "Sphere, material 0, z in [-9.7, -0.1]": a body as messages name it.
template <BodyShape S>
std::string body_text(const Body<S>& body) {
  return std::string(body.shape.name()) + ", material " + to_text(body.material) + ", z in [" +
         to_text(body.z) + ", " + to_text(body.front()) + "]";
}

//! Distance of a position from the impact axis z (coordinate 0): |r| in RZ, |y| in 2D,
//! √(x² + y²) in 3D.
template <BodyDimension D>
double axis_distance(const typename D::Vector& x) {
  if constexpr (D::dims == 2)
    return std::abs(x[1]);
  else
    return std::sqrt(x[1] * x[1] + x[2] * x[2]);
}

//! "(z, r) = (0.1, 0.3)" in RZ, "(z, y) = (0.1, -0.3)" in 2D, "(z, x, y) = (0.1, 0.3, -0.1)" in
//! 3D.
template <BodyDimension D>
std::string position_text(const typename D::Vector& x) {
  std::string out = std::same_as<D, Axisymmetric> ? "(z, r) = ("
                    : D::dims == 2                ? "(z, y) = ("
                                                  : "(z, x, y) = (";
  for (int d = 0; d < D::dims; ++d) out += (d == 0 ? "" : ", ") + to_text(x[d]);
  return out + ")";
}

}  // namespace detail

//! Appends the particles of `body` to `particles` on the lattice of spacing Δ described at
//! detail::for_each_cell: one particle per cell whose centre is inside the shape, of the cell's
//! mass (RZ: ring mass 2π r ρ0 Δ²; 2D: ρ0 Δ² per unit depth; 3D: ρ0 Δ³), density ρ0, energy e,
//! velocity (v_z, 0[, 0]) and the body's material. Throws as Body::validate, if no cell centre
//! falls inside the shape (a body of about one spacing in 3D), and, before adding anything, if a
//! particle already in `particles` (an earlier body) lies inside this body's shape: overlapping
//! bodies
//! ("add_body (Sphere, material 0, z in [0.5, 1.5]): particles.x[3] (material 1) must lie
//! outside the body (bodies must not overlap), got (z, r) = (0.55, 0.1)").
template <BodyDimension D, BodyShape S>
void add_body(Particles<D>& particles, const Body<S>& body, double spacing) {
  body.validate(spacing);
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const typename D::Vector& x = particles.x[i];
    if (body.shape.contains(x[0] - body.z, detail::axis_distance<D>(x))) {
      detail::require(false, "add_body (" + detail::body_text(body) + ")",
                      "particles.x[" + std::to_string(i) + "] (material " +
                          detail::to_text(particles.material[i]) + ")",
                      "outside the body (bodies must not overlap)", detail::position_text<D>(x));
    }
  }
  typename D::Vector velocity = D::Vector::Zero();
  velocity[0] = body.velocity;
  const std::size_t before = particles.size();
  detail::for_each_cell<D>(body, spacing, [&](const typename D::Vector& x, double mass) {
    particles.add(x, velocity, mass, body.density, body.energy, body.material);
  });
  detail::require(particles.size() > before, std::string("add_body (") + body.shape.name() + ")",
                  "spacing", "small enough that a lattice cell centre lies inside the body",
                  spacing);
}

//! Appends several bodies, in order, as add_body does, after checking all of them first: each
//! as Body::validate, then every pair for overlap, so that nothing is added when any is bad.
//! Every shape is symmetric about z (a solid of revolution; in 2D its section) and contains the
//! axis over the whole open interval (z, front()) from its base to its top, so two bodies share
//! volume exactly when those intervals intersect; bodies that only touch (one's top at the other's
//! base) do not overlap. "add_bodies: body 1 (Plate, material 1, z in [0, 0.8]) must be disjoint
//! from body 0 (Sphere, material 0, z in [-0.5, 0.5]), got the overlap z in [0, 0.5]" (bodies
//! counted from 0 in argument order). Then throws as add_body.
template <BodyDimension D, BodyShape... S>
void add_bodies(Particles<D>& particles, double spacing, const Body<S>&... bodies) {
  (bodies.validate(spacing), ...);
  struct Extent {
    std::string text;
    double z, front;
  };
  const std::vector<Extent> extents{{detail::body_text(bodies), bodies.z, bodies.front()}...};
  for (std::size_t j = 1; j < extents.size(); ++j) {
    for (std::size_t i = 0; i < j; ++i) {
      const Extent &a = extents[i], &b = extents[j];
      const double lo = std::max(a.z, b.z), hi = std::min(a.front, b.front);
      detail::require(
          !(lo < hi), "add_bodies", "body " + std::to_string(j) + " (" + b.text + ")",
          "disjoint from body " + std::to_string(i) + " (" + a.text + ")",
          "the overlap z in [" + detail::to_text(lo) + ", " + detail::to_text(hi) + "]");
    }
  }
  (add_body(particles, bodies, spacing), ...);
}

//! The two bodies of an impact, as impact_bodies places them.
struct ImpactBodies {
  Body<ProjectileShape> projectile;  //!< material 0, front face at z = -gap, moving at +velocity
  Body<Plate> plate;                 //!< material 1, spanning [0, thickness], at rest
};

//! Places a projectile (material 0, density `projectile_material.rho0`, axial velocity
//! +velocity, e = 0) behind a plate (material 1, density `plate_material.rho0`, at rest, e = 0)
//! whose front face is at z = 0 (the plate spans [0, thickness]); the projectile's front is
//! `gap` before it (it spans [-gap - length, -gap]). The default gap is half a spacing: the
//! outer lattice layers lie at least Δ/4 inside each face (detail::AxialLayers), so no
//! projectile particle is closer than Δ to a plate particle, whatever the sizes (for sizes that
//! are multiples of Δ the facing layers are 1.5Δ apart and contact begins at t = gap/velocity).
//! Both bodies start at zero specific energy, so at ρ0 their Mie-Grüneisen pressure is 0.
//! Throws std::invalid_argument ("impact: gap must be >= 0 ..., got -0.1") unless spacing > 0,
//! gap is finite and >= 0 (a negative gap would overlap the bodies), velocity is finite and > 0,
//! and both shapes and densities are valid at this spacing.
inline ImpactBodies impact_bodies(const ProjectileShape& projectile, const Plate& plate,
                                  double velocity, const Material& projectile_material,
                                  const Material& plate_material, double spacing,
                                  std::optional<double> gap = std::nullopt) {
  const char* where = "impact";
  detail::require_positive(where, "spacing", spacing);
  const double g = gap.value_or(0.5 * spacing);
  detail::require(std::isfinite(g) && g >= 0.0, where, "gap",
                  ">= 0 (a negative gap overlaps the projectile with the plate)", g);
  detail::require_positive(where, "velocity", velocity);
  projectile.validate(spacing);
  plate.validate(spacing);
  ImpactBodies bodies{Body<ProjectileShape>{projectile, -g - projectile.axial_extent(),
                                            projectile_material.rho0, velocity, 0.0, 0},
                      Body<Plate>{plate, 0.0, plate_material.rho0, 0.0, 0.0, 1}};
  bodies.projectile.validate(spacing);
  bodies.plate.validate(spacing);
  return bodies;
}

//! Number of particles impact_scene would build for `bodies` at spacing Δ.
template <BodyDimension D>
std::size_t particle_count(const ImpactBodies& bodies, double spacing) {
  return particle_count<D>(bodies.projectile, spacing) + particle_count<D>(bodies.plate, spacing);
}

//! The particles of an impact: the projectile (material 0, placed as impact_bodies says,
//! particles first) and the plate (material 1), each on its own lattice of spacing Δ. Throws as
//! impact_bodies and add_body.
template <BodyDimension D>
Particles<D> impact_scene(const ProjectileShape& projectile, const Plate& plate, double velocity,
                          const Material& projectile_material, const Material& plate_material,
                          double spacing, std::optional<double> gap = std::nullopt) {
  const ImpactBodies bodies =
      impact_bodies(projectile, plate, velocity, projectile_material, plate_material, spacing, gap);
  Particles<D> particles;
  add_body(particles, bodies.projectile, spacing);
  add_body(particles, bodies.plate, spacing);
  return particles;
}

}  // namespace hvsph

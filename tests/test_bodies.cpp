// Tests of the body builders (scene/bodies.hpp) in RZ, 2D planar and 3D: lattice masses against
// ρ·volume (2D: ρ·section area) for spheres, cylinders and plates; every RZ radius > 0 and no 3D
// particle on the axis; no two particles of a body (nor of projectile and plate) closer than the
// spacing; a sphere's lattice symmetric about its centre (centre of mass on the axis, at the
// centre); particle_count equal to what is built; the impact scene's placement (projectile at z <
// 0, plate within [0, t]), materials, densities, energies and velocities; and bad input rejected
// with messages that name the parameter and its value.
#include <doctest/doctest.h>

#include "support.hpp"

#include <hvsph/dimension/axisymmetric.hpp>
#include <hvsph/dimension/cartesian.hpp>
#include <hvsph/material/library.hpp>
#include <hvsph/particles.hpp>
#include <hvsph/scene/bodies.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "unity_namespace.hpp"

namespace HVSPH_UNITY_ID {

using hvsph::Axisymmetric;
using hvsph::Body;
using hvsph::Cylinder;
using hvsph::Particles;
using hvsph::Plane;
using hvsph::Plate;
using hvsph::Space;
using hvsph::Sphere;

namespace {

constexpr double spacing = 0.2;  // the seed's particle spacing, mm
constexpr double rho = 2.785;    // 2024-T4, g/cm³

template <class D>
double total_mass(const Particles<D>& p) {
  double sum = 0.0;
  for (const double m : p.m) sum += m;
  return sum;
}

//! Smallest distance between two particles, by brute force (small bodies only).
template <class D>
double min_pair_distance(const Particles<D>& p) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t j = i + 1; j < p.size(); ++j) best = std::min(best, (p.x[i] - p.x[j]).norm());
  }
  return best;
}

//! Smallest distance between a particle of material 0 and one of material 1.
template <class D>
double min_cross_distance(const Particles<D>& p) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t j = 0; j < p.size(); ++j) {
      if (p.material[i] == 0 && p.material[j] == 1) best = std::min(best, (p.x[i] - p.x[j]).norm());
    }
  }
  return best;
}

//! Distance of a particle from the z axis: |r| in RZ, |y| in 2D (the same vector type), sqrt(x² +
//! y²) in 3D.
double axis_distance(const Axisymmetric::Vector& x) { return std::abs(x[1]); }  // RZ and 2D
double axis_distance(const Space::Vector& x) { return std::hypot(x[1], x[2]); }

template <class D, class S>
Particles<D> built(const Body<S>& body, double dx = spacing) {
  Particles<D> p;
  hvsph::add_body(p, body, dx);
  return p;
}

template <class D, class S>
double mass_error(const Body<S>& body, double dx = spacing) {
  const double exact = D::dims == 2 && !D::has_axis ? body.mass_per_depth() : body.mass();
  return std::abs(total_mass(built<D>(body, dx)) - exact) / exact;
}

}  // namespace

TEST_CASE("shapes: volumes, extents and containment") {
  const Sphere sphere{10.0};
  CHECK(sphere.volume() == doctest::Approx(std::numbers::pi * 1000.0 / 6.0));
  CHECK(sphere.axial_extent() == 10.0);
  CHECK(sphere.radial_extent() == 5.0);
  CHECK(sphere.contains(5.0, 4.99));
  CHECK(sphere.contains(0.01, 0.0));
  CHECK_FALSE(sphere.contains(1.0, 4.0));
  CHECK_FALSE(sphere.contains(-0.01, 0.0));

  const Cylinder rod{2.0, 8.0};
  CHECK(rod.volume() == doctest::Approx(std::numbers::pi * 8.0));
  CHECK(rod.contains(7.9, 0.99));
  CHECK_FALSE(rod.contains(8.1, 0.5));
  CHECK_FALSE(rod.contains(4.0, 1.01));

  const Plate plate{2.0, 40.0};
  CHECK(plate.volume() == doctest::Approx(std::numbers::pi * 1600.0 * 2.0));
  CHECK(plate.axial_extent() == 2.0);
  CHECK(plate.radial_extent() == 40.0);
  CHECK_FALSE(plate.contains(-0.001, 1.0));

  const hvsph::ProjectileShape chosen = Cylinder{9.6, 1.6};  // a disk
  CHECK(std::string(chosen.name()) == "Cylinder");
  CHECK(chosen.volume() == doctest::Approx(Cylinder{9.6, 1.6}.volume()));
  CHECK(chosen.axial_extent() == 1.6);
  CHECK(chosen.radial_extent() == 4.8);
}

TEST_CASE("RZ masses: exact ring volumes for cylinders and plates, < 1 % for a sphere at D/48") {
  // Cylinders and plates whose radius and length are multiples of Δ: each ring 2π r ρ Δ² is the
  // exact mass of its annular cell, so the sum is ρ V to round-off (~1e3 terms of 1e-16).
  const Body<Cylinder> rod{Cylinder{4.8, 9.6}, -12.0, rho, 6.7};
  const Body<Cylinder> disk{Cylinder{9.6, 1.6}, 1.0, rho, 6.7};
  const Body<Plate> plate{Plate{2.0, 20.0}, 0.0, rho};
  CHECK(mass_error<Axisymmetric>(rod) < 1e-12);
  CHECK(mass_error<Axisymmetric>(disk) < 1e-12);
  CHECK(mass_error<Axisymmetric>(plate) < 1e-12);
  // Sphere: the midpoint rule on a curved boundary misses or adds part of each boundary cell,
  // an error that fluctuates with D/Δ (number-theoretic, like Gauss's circle problem) rather
  // than decreasing smoothly: measured -0.55 % at D = 48Δ and -1.56 % at D = 24Δ; required
  // < 1 % and < 2 %.
  const Body<Sphere> sphere{Sphere{48 * spacing}, -10.0, rho, 6.7};
  const double error_48 = mass_error<Axisymmetric>(sphere);
  const double error_24 = mass_error<Axisymmetric>(Body<Sphere>{Sphere{24 * spacing}, 0.0, rho});
  MESSAGE("RZ sphere mass error: D/48 " << error_48 << ", D/24 " << error_24);
  CHECK(error_48 < 0.01);
  CHECK(error_24 < 0.02);
  // A size off the lattice: the mass error is bounded by the half cell at each end,
  // |L - nΔ|/L ≤ Δ/(2L) (n = round(L/Δ)); here L = 3.3Δ → 3 layers, 9 % short.
  const Body<Cylinder> odd{Cylinder{4.8, 3.3 * spacing}, 0.0, rho};
  CHECK(mass_error<Axisymmetric>(odd) == doctest::Approx(0.3 / 3.3).epsilon(1e-9));
}

TEST_CASE("3D masses: within 1 % at D/48 for sphere, cylinder and plate") {
  // Square cells in a circle (or a ball): the midpoint rule's boundary error, of the order of a
  // boundary cell's share; measured 0.09 % (sphere) and 0.31 % (cylinder, plate: the same
  // 48Δ-diameter circle), required < 1 % at D = 48Δ. Lengths along z are multiples of Δ, so the
  // z layers are exact.
  const double error_sphere =
      mass_error<Space>(Body<Sphere>{Sphere{48 * spacing}, -10.0, rho, 6.7});
  const double error_rod =
      mass_error<Space>(Body<Cylinder>{Cylinder{48 * spacing, 20 * spacing}, 0.0, rho});
  const double error_plate =
      mass_error<Space>(Body<Plate>{Plate{4 * spacing, 24 * spacing}, 0.0, rho});
  MESSAGE("3D mass errors: sphere " << error_sphere << ", cylinder " << error_rod << ", plate "
                                    << error_plate);
  CHECK(error_sphere < 0.01);
  CHECK(error_rod < 0.01);
  CHECK(error_plate < 0.01);
}

TEST_CASE("2D planar masses: exact for rectangles, < 1 % for a disk at D/48") {
  // The sections of a cylinder and a plate whose sizes are multiples of Δ are unions of whole
  // square cells of mass ρΔ² (per unit depth), so the sum is ρ A to round-off; a disk's section
  // has the midpoint rule's boundary error of a circle, < 1 % at D = 48Δ.
  CHECK(Sphere{10.0}.section_area() == doctest::Approx(25.0 * std::numbers::pi));
  CHECK(Cylinder{2.0, 8.0}.section_area() == doctest::Approx(16.0));
  CHECK(Plate{2.0, 40.0}.section_area() == doctest::Approx(160.0));
  CHECK(mass_error<Plane>(Body<Cylinder>{Cylinder{4.8, 9.6}, -12.0, rho, 6.7}) < 1e-12);
  CHECK(mass_error<Plane>(Body<Plate>{Plate{2.0, 20.0}, 0.0, rho}) < 1e-12);
  const double error_disk = mass_error<Plane>(Body<Sphere>{Sphere{48 * spacing}, -10.0, rho});
  MESSAGE("2D disk mass error at D/48: " << error_disk);
  CHECK(error_disk < 0.01);
  // symmetric under y → -y: as many particles on each side, none on the axis
  const Particles<Plane> p = built<Plane>(Body<Sphere>{Sphere{10.3 * spacing}, 0.0, rho});
  const auto above = std::count_if(p.x.begin(), p.x.end(), [](const auto& x) { return x[1] > 0; });
  CHECK(2 * static_cast<std::size_t>(above) == p.size());
}

TEST_CASE_TEMPLATE("no particle on the axis, none closer than the spacing, counts match", D,
                   Axisymmetric, Plane, Space) {
  // Small bodies (brute-force distances), on and off lattice multiples.
  const std::vector<Body<hvsph::ProjectileShape>> bodies{
      {Sphere{10 * spacing}, 0.3, rho, 1.0, 0.0, 3},
      {Sphere{10.3 * spacing}, -1.7, rho},
      {Cylinder{8 * spacing, 5.5 * spacing}, 0.0, rho},
      {Cylinder{3 * spacing, 12 * spacing}, 2.0, rho}};
  for (const auto& body : bodies) {
    CAPTURE(body.shape.name());
    CAPTURE(body.shape.axial_extent());
    const Particles<D> p = built<D>(body);
    REQUIRE(p.size() > 0);
    CHECK(p.size() == hvsph::particle_count<D>(body, spacing));
    double nearest_axis = std::numeric_limits<double>::infinity();
    bool inside = true, fields = true;
    for (std::size_t i = 0; i < p.size(); ++i) {
      nearest_axis = std::min(nearest_axis, axis_distance(p.x[i]));
      inside = inside && body.shape.contains(p.x[i][0] - body.z, axis_distance(p.x[i]));
      fields = fields && p.rho[i] == rho && p.e[i] == 0.0 && p.material[i] == body.material &&
               p.v[i][0] == body.velocity && p.v[i].tail(D::dims - 1).isZero() && p.held[i] == 0;
    }
    CHECK(inside);
    CHECK(fields);
    // RZ and 2D: |r| ≥ Δ/2 > 0; 3D: the nearest cell centres are at (±Δ/2, ±Δ/2), √2 Δ/2 from the
    // axis.
    CHECK(nearest_axis >= 0.5 * spacing * (1 - 1e-12));
    CHECK(nearest_axis > 0.0);
    CHECK(min_pair_distance(p) >= 0.99 * spacing);
  }
  const Body<Plate> plate{Plate{3.3 * spacing, 6 * spacing}, 0.0, rho};
  const Particles<D> p = built<D>(plate);
  CHECK(p.size() == hvsph::particle_count<D>(plate, spacing));
  CHECK(min_pair_distance(p) >= 0.99 * spacing);
}

TEST_CASE_TEMPLATE("a sphere's lattice is symmetric about its centre", D, Axisymmetric, Plane,
                   Space) {
  for (const double diameter : {10 * spacing, 10.3 * spacing, 17.77 * spacing}) {
    CAPTURE(diameter);
    const Body<Sphere> body{Sphere{diameter}, -3.21, rho, 6.7};
    const Particles<D> p = built<D>(body);
    const double centre = body.z + 0.5 * diameter;
    double mass = 0.0, z_moment = 0.0, z_min = 1e300, z_max = -1e300;
    typename D::Vector moment = D::Vector::Zero();
    for (std::size_t i = 0; i < p.size(); ++i) {
      mass += p.m[i];
      moment += p.m[i] * p.x[i];
      z_moment += p.m[i] * p.x[i][0];
      z_min = std::min(z_min, p.x[i][0]);
      z_max = std::max(z_max, p.x[i][0]);
    }
    // Layers mirror about the centre (round-off of the layer positions only).
    CHECK(z_min - body.z == doctest::Approx(body.front() - z_max).epsilon(1e-12));
    CHECK(z_moment / mass == doctest::Approx(centre).epsilon(1e-12));
    // The outer layers are between Δ/4 and 3Δ/4 inside the poles.
    CHECK(z_min - body.z >= 0.25 * spacing * (1 - 1e-12));
    CHECK(z_min - body.z <= 0.75 * spacing * (1 + 1e-12));
    if constexpr (!D::has_axis) {
      // 2D and 3D: the lattice is symmetric under each y → -y: centre of mass on the axis.
      for (int d = 1; d < D::dims; ++d) CHECK(std::abs(moment[d]) / mass <= 1e-12 * diameter);
    }
  }
}

TEST_CASE_TEMPLATE("impact_scene: projectile behind the plate, materials and velocities", D,
                   Axisymmetric, Plane, Space) {
  const hvsph::Material& al2024 = hvsph::find_material("al2024-t4");
  const hvsph::Material& al6061 = hvsph::find_material("al6061-t6");
  const double velocity = 6.7;
  const Plate plate{3.3 * spacing, 12 * spacing};
  const std::vector<hvsph::ProjectileShape> shapes{Sphere{10.3 * spacing},
                                                   Cylinder{6 * spacing, 4 * spacing}};
  for (const auto& shape : shapes) {
    for (const double gap : {-1.0, 0.0, 0.37}) {  // -1: the default, half a spacing
      CAPTURE(shape.name());
      CAPTURE(gap);
      const std::optional<double> chosen = gap < 0.0 ? std::nullopt : std::optional<double>(gap);
      const double g = chosen.value_or(0.5 * spacing);
      const Particles<D> p =
          hvsph::impact_scene<D>(shape, plate, velocity, al2024, al6061, spacing, chosen);
      const hvsph::ImpactBodies bodies =
          hvsph::impact_bodies(shape, plate, velocity, al2024, al6061, spacing, chosen);
      CHECK(bodies.projectile.front() == doctest::Approx(-g));
      CHECK(bodies.plate.z == 0.0);
      CHECK(p.size() == hvsph::particle_count<D>(bodies, spacing));
      std::size_t projectile = 0, target = 0;
      bool placed = true, fields = true;
      double front = -1e300;
      for (std::size_t i = 0; i < p.size(); ++i) {
        const double z = p.x[i][0];
        if (p.material[i] == 0) {
          ++projectile;
          front = std::max(front, z);
          placed = placed && z < 0.0 && z >= -g - shape.axial_extent();
          fields = fields && p.v[i][0] == velocity && p.rho[i] == al2024.rho0;
        } else {
          ++target;
          placed = placed && p.material[i] == 1 && z >= 0.0 && z <= plate.thickness;
          fields = fields && p.v[i][0] == 0.0 && p.rho[i] == al6061.rho0;
        }
        fields = fields && p.e[i] == 0.0 && p.v[i].tail(D::dims - 1).isZero();
      }
      CHECK(placed);
      CHECK(fields);
      CHECK(projectile == hvsph::particle_count<D>(bodies.projectile, spacing));
      CHECK(target == hvsph::particle_count<D>(bodies.plate, spacing));
      CHECK(front <= -g - 0.25 * spacing * (1 - 1e-12));
      // The outer layers are ≥ Δ/4 inside each face: projectile and plate particles are at
      // least gap + Δ/2 apart, so the default gap keeps every pair across ≥ Δ.
      CHECK(min_cross_distance(p) >= (g + 0.5 * spacing) * (1 - 1e-12));
    }
  }
}

TEST_CASE("bad input is rejected with messages naming the parameter and value") {
  const hvsph::Material& al = hvsph::find_material("al2024-t4");
  const Plate plate{2.0, 10.0};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK(what_of([] { Sphere{-1.0}.validate(spacing); }) == "Sphere: diameter must be > 0, got -1");
  CHECK(what_of([] { Sphere{0.1}.validate(spacing); }) ==
        "Sphere: diameter must be >= spacing 0.2, got 0.1");
  CHECK(what_of([] {
          Cylinder{0.0, 5.0}.validate(spacing);
        }) == "Cylinder: diameter must be > 0, got 0");
  CHECK(what_of([nan] {
          Cylinder{1.0, nan}.validate(spacing);
        }) == "Cylinder: length must be > 0, got nan");
  CHECK(what_of([] {
          Plate{0.1, 10.0}.validate(spacing);
        }) == "Plate: thickness must be >= spacing 0.2, got 0.1");
  CHECK(what_of([] {
          Plate{1.0, 0.15}.validate(spacing);
        }) == "Plate: radius must be >= spacing 0.2, got 0.15");
  CHECK(what_of([] { Plate{1.0, 5.0}.validate(0.0); }) == "Plate: spacing must be > 0, got 0");
  CHECK(what_of([] {
          built<Axisymmetric>(Body<Cylinder>{Cylinder{1.0, 1.0}, 0.0, 0.0});
        }) == "Body (Cylinder): density must be > 0, got 0");
  CHECK(what_of([nan] {
          built<Space>(Body<Sphere>{Sphere{1.0}, 0.0, rho, nan});
        }) == "Body (Sphere): velocity must be finite, got nan");
  // One spacing across in 3D: no cell centre (at √2 Δ/2 from the axis) is inside.
  CHECK(contains(what_of([] {
                   built<Space>(Body<Sphere>{Sphere{spacing}, 0.0, rho});
                 }),
                 "add_body (Sphere): spacing must be small enough"));
  CHECK(built<Axisymmetric>(Body<Sphere>{Sphere{spacing}, 0.0, rho}).size() == 1);

  CHECK(what_of([&] {
          hvsph::impact_scene<Axisymmetric>(Sphere{2.0}, plate, 6.7, al, al, spacing, -0.1);
        }) ==
        "impact: gap must be >= 0 (a negative gap overlaps the projectile with the plate), "
        "got -0.1");
  CHECK(what_of([&] { hvsph::impact_scene<Space>(Sphere{2.0}, plate, nan, al, al, spacing); }) ==
        "impact: velocity must be > 0, got nan");
  CHECK(what_of([&] {
          hvsph::impact_scene<Axisymmetric>(Sphere{2.0}, plate, -1.0, al, al, spacing);
        }) == "impact: velocity must be > 0, got -1");
  CHECK(what_of([&] { hvsph::impact_scene<Axisymmetric>(Sphere{2.0}, plate, 6.7, al, al, 0.0); }) ==
        "impact: spacing must be > 0, got 0");
  CHECK(what_of([&] {
          hvsph::impact_scene<Axisymmetric>(Sphere{2.0}, Plate{0.1, 10.0}, 6.7, al, al, spacing);
        }) == "Plate: thickness must be >= spacing 0.2, got 0.1");
  CHECK(what_of([&] {
          hvsph::impact_scene<Axisymmetric>(Cylinder{2.0, -3.0}, plate, 6.7, al, al, spacing);
        }) == "Cylinder: length must be > 0, got -3");
}

}  // namespace HVSPH_UNITY_ID

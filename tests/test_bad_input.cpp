// Bad input (issue 4): every public constructor, builder and scene refuses a bad value before
// any work starts, with a message that names the parameter and the value. One table of cases,
// each a description of the input tried, the call, and the fragment its message must hold. The
// same table is docs/stability.md's "Bad input" section:
//   HVSPH_PRINT_BAD_INPUT_TABLE=1 build/release/tests/test_bad_input --minimal
// prints it as markdown (input tried, message got).
#include <doctest/doctest.h>

#include "support.hpp"

#include <hvsph/analysis/l1_error.hpp>
#include <hvsph/hvsph.hpp>
#include <hvsph/scene/noh.hpp>
#include <hvsph/scene/sedov.hpp>
#include <hvsph/scene/shock_tube.hpp>
#include <hvsph/scene/shock_tube_run.hpp>

#include <cmath>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

#include "unity_namespace.hpp"

namespace HVSPH_UNITY_ID {

namespace {

using hvsph::Axisymmetric;
using hvsph::Body;
using hvsph::Cylinder;
using hvsph::Line;
using hvsph::Particles;
using hvsph::Plate;
using hvsph::Space;
using hvsph::Sphere;

constexpr double qnan = std::numeric_limits<double>::quiet_NaN();

//! One bad input: what was tried, the call that tries it, and what its message must contain
//! (the parameter and the value). `runtime` marks the calls that throw std::runtime_error (a
//! file that is read) rather than std::invalid_argument.
struct BadInput {
  std::string input;
  std::function<void()> call;
  std::string fragment;
  bool runtime = false;
};

//! The directory of the checkpoint cases (its path is shown as <dir> in the table).
const TempDir& scratch() {
  static const TempDir dir;
  return dir;
}

//! A uniform 1D gas of `n` particles of spacing 0.01.
Particles<Line> gas(int n = 40) {
  Particles<Line> p;
  for (int i = 0; i < n; ++i) {
    p.add(Line::Vector(0.01 * i), Line::Vector(0.0), 0.01, 1.0, 2.5);
  }
  return p;
}

using GasSolver = hvsph::Solver<Line, hvsph::CubicBSpline, hvsph::Riemann, hvsph::IdealGas>;

//! Writes a checkpoint of a small gas whose particle 0 was given `spoil` after set-up, and
//! reads it back: read_checkpoint must refuse the state.
void read_spoiled_checkpoint(const std::string& name,
                             const std::function<void(Particles<Line>&)>& spoil) {
  GasSolver solver(gas(), {hvsph::IdealGas(1.4)});
  spoil(solver.modify_particles());
  const auto file = scratch().path / (name + ".ckpt");
  hvsph::write_checkpoint(file, solver, true);
  static_cast<void>(hvsph::read_checkpoint<Line>(file));
}

//! A material from the library with one field changed.
hvsph::Material material_with(double hvsph::Material::*field, double value) {
  hvsph::Material m = hvsph::find_material("al6061-t6");
  m.*field = value;
  return m;
}

Body<Plate> plate_at(double z, std::uint16_t material = 1) {
  return Body<Plate>{Plate{1.0, 2.0}, z, 2.7, 0.0, 0.0, material};
}
Body<Sphere> sphere_at(double z, std::uint16_t material = 0) {
  return Body<Sphere>{Sphere{1.0}, z, 2.8, 5.0, 0.0, material};
}

const std::vector<BadInput>& bad_inputs() {
  static const std::vector<BadInput> cases{
      // ---- non-positive density -------------------------------------------------------------
      {"`Particles::add` with density 0",
       [] { gas(0).add(Line::Vector(0.0), Line::Vector(0.0), 1.0, 0.0, 1.0); },
       "Particles::add (particle 0): density must be > 0, got 0"},
      {"`Particles::add` with density NaN",
       [] { gas(3).add(Line::Vector(0.0), Line::Vector(0.0), 1.0, qnan, 1.0); },
       "Particles::add (particle 3): density must be > 0, got nan"},
      {"`Body` (sphere) of density -2.7 in `add_body`",
       [] {
         Particles<Axisymmetric> p;
         hvsph::add_body(p, Body<Sphere>{Sphere{1.0}, 0.0, -2.7}, 0.2);
       },
       "Body (Sphere): density must be > 0, got -2.7"},
      {"`ShockTube` with left density -1",
       [] {
         hvsph::ShockTube t;
         t.left.rho = -1.0;
         t.validate();
       },
       "ShockTube: left.rho must be > 0, got -1"},
      {"`ExactRiemann` with right density 0",
       [] {
         hvsph::ExactRiemann({1.0, 0.0, 1.0}, {0.0, 0.0, 0.1}, 1.4);
       },
       "ExactRiemann: right.rho must be > 0, got 0"},
      {"`NohImplosion` with density 0",
       [] {
         hvsph::NohImplosion n;
         n.density = 0.0;
         n.validate();
       },
       "NohImplosion: density must be > 0, got 0"},
      {"`SedovBlast` with density -1",
       [] {
         hvsph::SedovBlast s;
         s.density = -1.0;
         s.validate();
       },
       "SedovBlast: density must be > 0, got -1"},
      {"checkpoint holding a particle of density 0",
       [] { read_spoiled_checkpoint("rho", [](Particles<Line>& p) { p.rho[0] = 0.0; }); },
       "corrupt: particles.rho[0] must be > 0, got 0", true},
      // ---- non-positive mass ----------------------------------------------------------------
      {"`Particles::add` with mass 0",
       [] { gas(0).add(Line::Vector(0.0), Line::Vector(0.0), 0.0, 1.0, 1.0); },
       "Particles::add (particle 0): mass must be > 0, got 0"},
      {"`Particles::add` with mass -0.01",
       [] { gas(2).add(Line::Vector(0.0), Line::Vector(0.0), -0.01, 1.0, 1.0); },
       "Particles::add (particle 2): mass must be > 0, got -0.01"},
      {"checkpoint holding a particle of mass -1",
       [] { read_spoiled_checkpoint("m", [](Particles<Line>& p) { p.m[0] = -1.0; }); },
       "corrupt: particles.m[0] must be > 0, got -1", true},
      // ---- non-positive smoothing length ----------------------------------------------------
      {"`Solver` with smoothing rule η = 0 (h = η (m/ρ)^(1/d))",
       [] {
         hvsph::SolverSettings s;
         s.eta = 0.0;
         GasSolver(gas(), {hvsph::IdealGas(1.4)}, {}, s);
       },
       "SolverSettings: eta must be > 0, got 0"},
      {"`SolverSettings` with smoothing rule η = -1.2",
       [] {
         hvsph::SolverSettings s;
         s.eta = -1.2;
         s.validate();
       },
       "SolverSettings: eta must be > 0, got -1.2"},
      {"`ShockTube::build` with smoothing rule η = 0",
       [] { static_cast<void>(hvsph::ShockTube{}.build(0.0)); },
       "ShockTube::build: smoothing_eta must be > 0, got 0"},
      {"checkpoint holding a particle of smoothing length 0",
       [] { read_spoiled_checkpoint("h", [](Particles<Line>& p) { p.h[0] = 0.0; }); },
       "corrupt: particles.h[0] must be > 0, got 0", true},
      // ---- non-positive sound speed ---------------------------------------------------------
      {"`MieGruneisen` with c0 = 0", [] { hvsph::MieGruneisen(2.7, 0.0, 1.4, 2.0); },
       "MieGruneisen: c0 must be > 0, got 0"},
      {"`MieGruneisen` with c0 = -5.3", [] { hvsph::MieGruneisen(2.7, -5.3, 1.4, 2.0); },
       "MieGruneisen: c0 must be > 0, got -5.3"},
      {"`PlateImpact` whose flyer material has c0 = -1",
       [] {
         hvsph::PlateImpact setup;
         setup.flyer = material_with(&hvsph::Material::c0, -1.0);
         setup.validate();
       },
       "PlateImpact: flyer.c0 must be > 0, got -1"},
      {"`planar_impact` with a target of c0 = 0",
       [] {
         const hvsph::Material& al = hvsph::find_material("al6061-t6");
         hvsph::planar_impact(al, material_with(&hvsph::Material::c0, 0.0), 1.0);
       },
       "target.c0 must be > 0, got 0"},
      // ---- γ ≤ 1 --------------------------------------------------------------------------------
      {"`IdealGas` with γ = 1", [] { hvsph::IdealGas(1.0); }, "IdealGas: gamma must be > 1, got 1"},
      {"`IdealGas` with γ = 0.5", [] { hvsph::IdealGas(0.5); },
       "IdealGas: gamma must be > 1, got 0.5"},
      {"`ShockTube` with right γ = 1",
       [] {
         hvsph::ShockTube t;
         t.gamma_right = 1.0;
         t.validate();
       },
       "ShockTube: gamma_right must be > 1, got 1"},
      {"`ExactRiemann` with γ = 0.9",
       [] {
         hvsph::ExactRiemann({1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, 0.9);
       },
       "ExactRiemann: gamma_left must be > 1, got 0.9"},
      {"`NohImplosion` with γ = 1",
       [] {
         hvsph::NohImplosion n;
         n.gamma = 1.0;
         n.validate();
       },
       "NohImplosion: gamma must be > 1, got 1"},
      {"`SedovBlast` with γ = 1 (its ξ0 table has 5/3 and 1.4)",
       [] {
         hvsph::SedovBlast s;
         s.gamma = 1.0;
         s.validate();
       },
       "SedovBlast: gamma must be 5/3 or 1.4 (the xi0 table), got 1"},
      // ---- Mie-Grüneisen: s ≤ 0, reference density not positive ------------------------------
      {"`MieGruneisen` with s = 0", [] { hvsph::MieGruneisen(2.7, 5.3, 0.0, 2.0); },
       "MieGruneisen: s must be > 0, got 0"},
      {"`MieGruneisen` with s = -1.4", [] { hvsph::MieGruneisen(2.7, 5.3, -1.4, 2.0); },
       "MieGruneisen: s must be > 0, got -1.4"},
      {"`MieGruneisen` with reference density ρ0 = 0",
       [] { hvsph::MieGruneisen(0.0, 5.3, 1.4, 2.0); }, "MieGruneisen: rho0 must be > 0, got 0"},
      {"`MieGruneisen` with reference density ρ0 = -2.7",
       [] { hvsph::MieGruneisen(-2.7, 5.3, 1.4, 2.0); },
       "MieGruneisen: rho0 must be > 0, got -2.7"},
      {"`MieGruneisen` with reference density ρ0 = NaN",
       [] { hvsph::MieGruneisen(qnan, 5.3, 1.4, 2.0); }, "MieGruneisen: rho0 must be > 0, got nan"},
      {"`MieGruneisen` with Γ0 = -2", [] { hvsph::MieGruneisen(2.7, 5.3, 1.4, -2.0); },
       "MieGruneisen: gamma0 must be >= 0, got -2"},
      {"`MieGruneisen` with a tensile cut-off p_min = 1 (> 0)",
       [] { hvsph::MieGruneisen(2.7, 5.3, 1.4, 2.0, 1.0); },
       "MieGruneisen: p_min must be <= 0, got 1"},
      {"`Material::eos()` of a material with s = 0",
       [] { static_cast<void>(material_with(&hvsph::Material::s, 0.0).eos()); },
       "MieGruneisen: s must be > 0, got 0"},
      {"`PlateImpact` whose target has reference density 0",
       [] {
         hvsph::PlateImpact setup;
         setup.target = material_with(&hvsph::Material::rho0, 0.0);
         setup.validate();
       },
       "PlateImpact: target.rho0 must be > 0, got 0"},
      {"`PlateImpact` whose flyer has s = -1",
       [] {
         hvsph::PlateImpact setup;
         setup.flyer = material_with(&hvsph::Material::s, -1.0);
         setup.validate();
       },
       "PlateImpact: flyer.s must be > 0, got -1"},
      {"`find_material` of an unknown name", [] { hvsph::find_material("unobtainium"); },
       "unknown material 'unobtainium' (known: al2024-t4, al6061-t6, steel, copper)"},
      // ---- NaN coordinates ------------------------------------------------------------------
      {"`Particles::add` at x = NaN",
       [] { gas(0).add(Line::Vector(qnan), Line::Vector(0.0), 1.0, 1.0, 1.0); },
       "Particles::add (particle 0): position[0] must be finite, got nan"},
      {"`Particles::add` in RZ at r = NaN",
       [] {
         Particles<Axisymmetric> p;
         p.add(Axisymmetric::Vector(0.0, qnan), Axisymmetric::Vector::Zero(), 1.0, 1.0, 1.0);
       },
       "Particles::add (particle 0): position[1] must be finite, got nan"},
      {"`Particles::add` with velocity v_y = +inf",
       [] {
         Particles<Space> p;
         p.add(Space::Vector::Zero(),
               Space::Vector(0.0, std::numeric_limits<double>::infinity(), 0.0), 1.0, 1.0, 1.0);
       },
       "Particles::add (particle 0): velocity[1] must be finite, got inf"},
      {"`Particles::add` with energy NaN",
       [] { gas(0).add(Line::Vector(0.0), Line::Vector(0.0), 1.0, 1.0, qnan); },
       "Particles::add (particle 0): energy must be finite, got nan"},
      {"`Body` placed at z = NaN",
       [] {
         Particles<Space> p;
         hvsph::add_body(p, Body<Sphere>{Sphere{1.0}, qnan, 2.7}, 0.2);
       },
       "Body (Sphere): z must be finite, got nan"},
      {"checkpoint holding a particle at x = NaN",
       [] { read_spoiled_checkpoint("x", [](Particles<Line>& p) { p.x[0][0] = qnan; }); },
       "corrupt: particles.x[0] must be finite, got nan", true},
      {"`l1_error` with a particle at x = NaN",
       [] {
         const std::vector<double> x{0.0, qnan, 1.0}, q{1.0, 1.0, 1.0};
         hvsph::l1_error(x, q, 0.0, 1.0, [](double) { return 1.0; });
       },
       "l1_integral: x[1] must be finite, got nan"},
      {"`l1_error` with 3 positions and 2 values",
       [] {
         const std::vector<double> x{0.0, 0.5, 1.0}, q{1.0, 1.0};
         hvsph::l1_error(x, q, 0.0, 1.0, [](double) { return 1.0; });
       },
       "l1_integral: q.size() must be == x.size() = 3, got 2"},
      {"`cloud_points` with plate_rear = NaN",
       [] {
         Particles<Axisymmetric> p;
         hvsph::add_body(p, sphere_at(1.0), 0.2);
         hvsph::cloud_points(p, 0.0, qnan, 0);
       },
       "cloud_points: plate_rear must be finite, got nan"},
      {"`cloud_points` with a front quantile of 1.5",
       [] {
         Particles<Axisymmetric> p;
         hvsph::add_body(p, sphere_at(1.0), 0.2);
         hvsph::CloudPointDefinition def;
         def.front_quantile = 1.5;
         hvsph::cloud_points(p, 0.0, 0.0, 0, def);
       },
       "cloud_points: def.front_quantile must be in [0, 1], got 1.5"},
      // ---- overlapping bodies ---------------------------------------------------------------
      {"`add_bodies`: a 1 mm sphere at z = -0.5 and a 1 mm plate at z = 0",
       [] {
         Particles<Axisymmetric> p;
         hvsph::add_bodies(p, 0.2, sphere_at(-0.5), plate_at(0.0));
       },
       "add_bodies: body 1 (Plate, material 1, z in [0, 1]) must be disjoint from body 0 "
       "(Sphere, material 0, z in [-0.5, 0.5]), got the overlap z in [0, 0.5]"},
      {"`add_bodies`: two plates, the second at z = 0.9, in 3D",
       [] {
         Particles<Space> p;
         hvsph::add_bodies(p, 0.2, plate_at(0.0, 0), sphere_at(-2.0), plate_at(0.9, 1));
       },
       "add_bodies: body 2 (Plate, material 1, z in [0.9, 1.9]) must be disjoint from body 0 "
       "(Plate, material 0, z in [0, 1]), got the overlap z in [0.9, 1]"},
      {"`add_body` of a sphere at z = 0.5 into particles that hold a plate at z = 0",
       [] {
         Particles<Axisymmetric> p;
         hvsph::add_body(p, plate_at(0.0), 0.2);
         hvsph::add_body(p, sphere_at(0.5), 0.2);
       },
       "add_body (Sphere, material 0, z in [0.5, 1.5]): particles.x[30] (material 1) must be "
       "outside the body (bodies must not overlap), got (z, r) = (0.7, 0.1)"},
      {"`add_body` of a sphere at z = 0.5 into particles that hold a plate at z = 0, in 2D planar",
       [] {
         Particles<hvsph::Plane> p;
         hvsph::add_body(p, plate_at(0.0), 0.2);
         hvsph::add_body(p, sphere_at(0.5), 0.2);
       },
       "add_body (Sphere, material 0, z in [0.5, 1.5]): particles.x[68] (material 1) must be "
       "outside the body (bodies must not overlap), got (z, y) = (0.7, -0.3)"},
      {"`impact_scene` with gap -0.1 (projectile inside the plate)",
       [] {
         const hvsph::Material& al = hvsph::find_material("al6061-t6");
         hvsph::impact_scene<Axisymmetric>(Sphere{2.0}, Plate{1.0, 3.0}, 5.0, al, al, 0.2, -0.1);
       },
       "impact: gap must be >= 0 (a negative gap overlaps the projectile with the plate), got "
       "-0.1"},
      // ---- an end time before the start -----------------------------------------------------
      {"`Solver::run_until(0)` after running to t = 0.001",
       [] {
         GasSolver solver(gas(), {hvsph::IdealGas(1.4)});
         solver.run_until(1e-3);
         solver.run_until(0.0);
       },
       "Solver::run_until: t_end must be >= the current time 0.001, got 0"},
      {"`Solver::run_until(NaN)`",
       [] {
         GasSolver solver(gas(), {hvsph::IdealGas(1.4)});
         solver.run_until(qnan);
       },
       "Solver::run_until: t_end must be >= the current time 0, got nan"},
      {"`ShockTube` with t_end = -0.2 (before t = 0)",
       [] {
         hvsph::ShockTube t;
         t.t_end = -0.2;
         hvsph::simulate_shock_tube<hvsph::Riemann>(t);
       },
       "ShockTube: t_end must be > 0, got -0.2"},
      {"`PlateImpact` with t_end = 0",
       [] {
         hvsph::PlateImpact setup;
         setup.t_end = 0.0;
         hvsph::simulate_plate_impact<hvsph::Riemann>(setup);
       },
       "PlateImpact: t_end must be > 0, got 0"},
      {"`DebrisCloud` with t_end = -1 (before first contact)",
       [] {
         hvsph::DebrisCloud scene;
         scene.t_end = -1.0;
         hvsph::simulate_debris_cloud<Axisymmetric, hvsph::RiemannNoCohesion>(
             scene, 1, [](const auto&, double, int) {});
       },
       "DebrisCloud: t_end must be > 0, got -1"},
      {"`NohImplosion` with end_time = 0",
       [] {
         hvsph::NohImplosion n;
         n.end_time = 0.0;
         static_cast<void>(n.build<Line>());
       },
       "NohImplosion: end_time must be > 0, got 0"},
      {"`SedovBlast` with end_time = -0.1",
       [] {
         hvsph::SedovBlast s;
         s.end_time = -0.1;
         static_cast<void>(s.build<Axisymmetric>());
       },
       "SedovBlast: end_time must be > 0, got -0.1"},
      {"`l1_error` over [1, 0]",
       [] {
         const std::vector<double> x{0.0, 1.0}, q{1.0, 1.0};
         hvsph::l1_error(x, q, 1.0, 0.0, [](double) { return 1.0; });
       },
       "l1_error: b must be finite and > a = 1, got 0"},
      // ---- a spacing larger than a body -----------------------------------------------------
      {"`Sphere` of diameter 1 at spacing 2", [] { Sphere{1.0}.validate(2.0); },
       "Sphere: diameter must be >= spacing 2, got 1"},
      {"`Cylinder` of length 0.1 at spacing 0.2",
       [] {
         Cylinder{5.0, 0.1}.validate(0.2);
       },
       "Cylinder: length must be >= spacing 0.2, got 0.1"},
      {"`Plate` of thickness 0.1 at spacing 0.2 in `impact_scene`",
       [] {
         const hvsph::Material& al = hvsph::find_material("al6061-t6");
         hvsph::impact_scene<Space>(Sphere{2.0}, Plate{0.1, 3.0}, 5.0, al, al, 0.2);
       },
       "Plate: thickness must be >= spacing 0.2, got 0.1"},
      {"`DebrisCloud` at spacing 12 (the sphere is 9.6 mm)",
       [] {
         hvsph::DebrisCloud scene;
         scene.spacing = 12.0;
         scene.validate();
       },
       "Sphere: diameter must be >= spacing 12, got 9.6"},
      {"`PlateImpact` with a flyer of 0.05 mm (1/2 particle spacing)",
       [] {
         hvsph::PlateImpact setup;
         setup.flyer_thickness = 0.05;
         setup.validate();
       },
       "PlateImpact: flyer_thickness must be at least 10 particle spacings "
       "(target_thickness/particles = 0.01), got 0.05"},
      {"`NohImplosion` of extent 0.02 at spacing 0.01",
       [] {
         hvsph::NohImplosion n;
         n.extent = 0.02;
         n.validate();
       },
       "NohImplosion: extent must be >= 4 spacings (0.04), got 0.02"},
      {"`SedovBlast` with deposit radius 0.01 at spacing 0.02",
       [] {
         hvsph::SedovBlast s;
         s.deposit_radius = 0.01;
         s.validate();
       },
       "SedovBlast: deposit_radius must be >= spacing 0.02, got 0.01"},
      {"`add_body` of a 0.2 mm sphere in 3D at spacing 0.2 (no cell centre inside)",
       [] {
         Particles<Space> p;
         hvsph::add_body(p, Body<Sphere>{Sphere{0.2}, 0.0, 2.7}, 0.2);
       },
       "add_body (Sphere): spacing must be small enough that a lattice cell centre lies inside "
       "the body, got 0.2"},
      // ---- Solver: particle fields set directly (Particles' fields are public) ---------------
      {"`Solver` given a particle whose x was set to NaN after `Particles::add`",
       [] {
         Particles<Line> p = gas();
         p.x[3][0] = std::nan("");
         GasSolver(std::move(p), {hvsph::IdealGas(1.4)});
       },
       "Solver: particles.x[3] must be finite, got nan"},
      {"`Solver` given a particle of mass 0 set directly",
       [] {
         Particles<Line> p = gas();
         p.m[3] = 0.0;
         GasSolver(std::move(p), {hvsph::IdealGas(1.4)});
       },
       "Solver: particles.m[3] must be > 0, got 0"},
      {"`Solver` given a particle of density -1 set directly",
       [] {
         Particles<Line> p = gas();
         p.rho[3] = -1.0;
         GasSolver(std::move(p), {hvsph::IdealGas(1.4)});
       },
       "Solver: particles.rho[3] must be > 0, got -1"},
      {"`Solver` given particle fields of unequal length",
       [] {
         Particles<Line> p = gas();
         p.v.pop_back();
         GasSolver(std::move(p), {hvsph::IdealGas(1.4)});
       },
       "Solver: particles.v.size() must be == particles.x.size() = 40, got 39"},
      {"`Solver` in RZ given a ring on the axis (r = 0)",
       [] {
         Particles<hvsph::Axisymmetric> p;
         p.add({0.0, 0.5}, {0.0, 0.0}, 1.0, 1.0, 1.0);
         p.add({0.0, 0.0}, {0.0, 0.0}, 1.0, 1.0, 1.0);
         hvsph::Solver<hvsph::Axisymmetric, hvsph::CubicBSpline, hvsph::Riemann, hvsph::IdealGas>(
             std::move(p), {hvsph::IdealGas(1.4)});
       },
       "Solver: particles.x[1] radius r must be > 0 (rings lie off the axis; put the innermost row "
       "at r = spacing/2), got 0"},
      // ---- other settings -------------------------------------------------------------------
      {"`SolverSettings` with Courant number 0",
       [] {
         hvsph::SolverSettings s;
         s.courant = 0.0;
         s.validate();
       },
       "SolverSettings: courant must be > 0, got 0"},
      {"`SolverSettings` with min_dt_fraction 1",
       [] {
         hvsph::SolverSettings s;
         s.min_dt_fraction = 1.0;
         s.validate();
       },
       "SolverSettings: min_dt_fraction must be > 0 and < 1, got 1"},
      {"`SolverSettings` with integrator 7 (not an Integrator)",
       [] {
         hvsph::SolverSettings s;
         s.integrator = static_cast<hvsph::Integrator>(7);
         s.validate();
       },
       "SolverSettings: integrator must be ssp_rk2 (0), leapfrog (1) or ssp_rk3 (2), got 7"},
      {"`integrator_named` with \"rk4\"", [] { hvsph::integrator_named("rk4"); },
       "integrator must be ssp_rk2, leapfrog or ssp_rk3, got 'rk4'"},
      {"`simulate_shock_tube` with Courant number -1",
       [] {
         hvsph::SolverSettings s;
         s.courant = -1.0;
         hvsph::simulate_shock_tube<hvsph::Riemann>(hvsph::ShockTube{}, {}, s);
       },
       "SolverSettings: courant must be > 0, got -1"},
      {"`simulate_debris_cloud` with acceleration limit 0",
       [] {
         hvsph::SolverSettings s;
         s.acceleration = 0.0;
         hvsph::simulate_debris_cloud<Space, hvsph::RiemannNoCohesion>(
             hvsph::DebrisCloud{}, 1, [](const auto&, double, int) {}, s);
       },
       "SolverSettings: acceleration must be > 0, got 0"},
      {"`Solver` with a particle of material 3 and one material",
       [] {
         Particles<Line> p = gas();
         p.material[5] = 3;
         GasSolver(std::move(p), {hvsph::IdealGas(1.4)});
       },
       "Solver: particles.material[5] must be < 1, got 3"},
      {"`Solver` with no particles", [] { GasSolver(Particles<Line>{}, {hvsph::IdealGas(1.4)}); },
       "Solver: particles must not be empty"},
      {"`MonaghanViscosity` with α = -1", [] { hvsph::MonaghanViscosity(-1.0, 2.0); },
       "MonaghanViscosity: alpha must be >= 0, got -1"},
      {"`ArtificialConductivity` with α_u = NaN",
       [] { static_cast<void>(hvsph::ArtificialConductivity(qnan)); },
       "ArtificialConductivity: alpha_u must be >= 0, got nan"},
      {"`ShockTube::build` with 0 held layers",
       [] { static_cast<void>(hvsph::ShockTube{}.build(1.5, 0)); },
       "ShockTube::build: held_layers must be >= 1, got 0"},
      {"`ShockTube` with x0 = 2 outside the domain [0, 1]",
       [] {
         hvsph::ShockTube t;
         t.x0 = 2.0;
         t.validate();
       },
       "ShockTube: x0 must be inside the domain, got 2"},
      {"`DebrisCloud` with projectile shape \"cube\"",
       [] {
         hvsph::DebrisCloud scene;
         scene.projectile_shape = "cube";
         scene.validate();
       },
       "DebrisCloud: projectile must be sphere, cylinder, rod or disk, got cube"},
      {"`DebrisCloud` with a plate radius of 2 mm under a 9.6 mm sphere",
       [] {
         hvsph::DebrisCloud scene;
         scene.plate_radius = 2.0;
         scene.validate();
       },
       "DebrisCloud: plate_radius must be >= the projectile radius 4.8, got 2"},
      {"`simulate_debris_cloud` with 0 snapshots",
       [] {
         hvsph::simulate_debris_cloud<Axisymmetric, hvsph::RiemannNoCohesion>(
             hvsph::DebrisCloud{}, 0, [](const auto&, double, int) {});
       },
       "simulate_debris_cloud: snapshots must be >= 1, got 0"},
      {"`PvdSeries::add` at time NaN",
       [] {
         hvsph::PvdSeries series(scratch().path / "series.pvd");
         series.add(qnan, scratch().path / "a.vtu");
       },
       "PvdSeries::add: time must be finite, got nan"},
  };
  return cases;
}

//! The message of a case, or "<no exception>".
std::string message_of(const BadInput& c) {
  return c.runtime ? runtime_what_of(c.call) : what_of(c.call);
}

//! `text` for a markdown table cell in backticks: the scratch directory as <dir>, '|' escaped.
std::string table_cell(std::string text) {
  const std::string dir = scratch().path.string();
  for (std::size_t at = text.find(dir); at != std::string::npos; at = text.find(dir, at)) {
    text.replace(at, dir.size(), "<dir>");
  }
  std::string out;
  for (const char ch : text) out += ch == '|' ? std::string("\\|") : std::string(1, ch);
  return out;
}

}  // namespace

TEST_CASE("every bad input gets a message naming the parameter and the value") {
  for (const BadInput& c : bad_inputs()) {
    INFO(c.input);
    const std::string message = message_of(c);
    CHECK_MESSAGE(contains(message, c.fragment), "message: ", message);
  }
}

TEST_CASE("the bad-input table for docs/stability.md (HVSPH_PRINT_BAD_INPUT_TABLE=1)") {
  const char* print = std::getenv("HVSPH_PRINT_BAD_INPUT_TABLE");
  if (print == nullptr || std::string(print) != "1") return;
  std::cout << "| Input tried | Message |\n|---|---|\n";
  for (const BadInput& c : bad_inputs()) {
    std::cout << "| " << table_cell(c.input) << " | `" << table_cell(message_of(c)) << "` |\n";
  }
}

TEST_CASE("bad bodies are refused before any particle is added") {
  Particles<Axisymmetric> p;
  hvsph::add_body(p, plate_at(0.0), 0.2);
  const std::size_t plate = p.size();
  REQUIRE(plate > 0);
  // Overlapping the plate: refused, the plate's particles untouched.
  CHECK(contains(what_of([&] { hvsph::add_body(p, sphere_at(0.5), 0.2); }),
                 "must be outside the body (bodies must not overlap)"));
  CHECK(p.size() == plate);
  // add_bodies checks every pair before it adds the first body.
  CHECK(contains(what_of([&] { hvsph::add_bodies(p, 0.2, sphere_at(-3.0), sphere_at(-2.5)); }),
                 "add_bodies: body 1"));
  CHECK(p.size() == plate);
  // A bad body later in the list stops the earlier ones too.
  CHECK(contains(what_of([&] {
                   hvsph::add_bodies(p, 0.2, sphere_at(-3.0), Body<Sphere>{Sphere{1.0}, -5.0, 0.0});
                 }),
                 "Body (Sphere): density must be > 0, got 0"));
  CHECK(p.size() == plate);
  // A bad particle is not added either.
  CHECK(contains(what_of([&] {
                   p.add(Axisymmetric::Vector(qnan, 1.0), Axisymmetric::Vector::Zero(), 1.0, 1.0,
                         0.0);
                 }),
                 "position[0] must be finite, got nan"));
  CHECK(p.size() == plate);
}

TEST_CASE("bodies that touch, or are apart, are accepted") {
  // The sphere's front (z = 0) on the plate's face: touching is not overlapping.
  Particles<Axisymmetric> rz;
  hvsph::add_bodies(rz, 0.2, sphere_at(-1.0), plate_at(0.0), plate_at(1.0, 2));
  std::size_t alone = 0;
  for (const auto& body : {plate_at(0.0), plate_at(1.0, 2)}) {
    alone += hvsph::particle_count<Axisymmetric>(body, 0.2);
  }
  alone += hvsph::particle_count<Axisymmetric>(sphere_at(-1.0), 0.2);
  CHECK(rz.size() == alone);
  Particles<Space> xyz;
  hvsph::add_body(xyz, plate_at(0.0), 0.2);
  CHECK_NOTHROW(hvsph::add_body(xyz, sphere_at(-1.0), 0.2));
  CHECK_NOTHROW(hvsph::add_body(xyz, sphere_at(1.5), 0.2));
}

}  // namespace HVSPH_UNITY_ID

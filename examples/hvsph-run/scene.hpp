#pragma once
// The scene of hvsph-run as plain data (docs/scene-files.md), as parse.hpp reads and checks it
// from a scene file, and the located problems (Issue, SceneError) a scene can have.

#include <hvsph/solver.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace runner {

//! One problem of a scene file: where (a JSON path such as "bodies[0].radius") and what.
struct Issue {
  std::string where;
  std::string what;
  std::string text() const { return where.empty() ? what : where + ": " + what; }
};

//! Thrown with every problem of a scene file; what() is all of them, one a line.
class SceneError : public std::runtime_error {
 public:
  explicit SceneError(std::vector<Issue> issues)
      : std::runtime_error(joined(issues)), issues_(std::move(issues)) {}
  const std::vector<Issue>& issues() const { return issues_; }

 private:
  static std::string joined(const std::vector<Issue>& issues) {
    std::string out;
    for (const Issue& i : issues) {
      if (!out.empty()) out += '\n';
      out += i.text();
    }
    return out;
  }
  std::vector<Issue> issues_;
};

//! A material of the scene: a Mie-Grüneisen solid or an ideal gas.
struct MaterialSpec {
  std::string name;
  std::string eos;  //!< "mie-gruneisen" or "ideal-gas"
  double rho0 = 0.0, c0 = 0.0, s = 0.0, gamma0 = 0.0, p_min = 0.0;  //!< mie-gruneisen
  bool fragments = true;                                            //!< mie-gruneisen
  double gamma = 0.0;                                               //!< ideal-gas
  //! mie-gruneisen: "none", "von-mises" (elastic-perfectly plastic, docs/physics.md §8), with
  //! its shear modulus and yield stress, GPa, or "steinberg-guinan" (the library's parameters)
  std::string strength = "none";
  double shear_modulus = 0.0, yield_stress = 0.0;
  std::string library;  //!< the library entry it is, "" for a material of the scene's own
};

//! A body: a shape on the axis filled with a lattice (hvsph/scene/bodies.hpp), or in 1D a slab.
struct BodySpec {
  std::string name;
  std::string shape;  //!< sphere, cylinder, plate (rz, 3d); slab (1d)
  double diameter = 0.0, length = 0.0, thickness = 0.0, radius = 0.0;
  std::optional<double> z;  //!< z of the base (smallest z); absent: placed by "impact"
  double velocity = 0.0;    //!< along the axis z
  std::size_t material = 0;
  double spacing = 0.0;
  double density = 0.0;  //!< initial ρ (default: the material's rho0)
  double energy = 0.0;   //!< initial specific internal energy
  bool held = false;     //!< a body held at its initial state (a boundary)
};

//! The Riemann problem of hvsph::ShockTube: one side of the tube.
struct TubeSide {
  std::size_t material = 0;
  double density = 0.0, velocity = 0.0, pressure = 0.0;
};

//! A special set-up: "shock-tube", "sedov" or "noh".
struct SetupSpec {
  std::string type;
  // shock-tube
  TubeSide left, right;
  double x0 = 0.0, domain_lo = 0.0, domain_hi = 0.0, pressure_ramp = 0.75;
  int particles = 0;
  int held_layers = 8;
  // sedov and noh
  std::size_t material = 0;
  double density = 1.0, energy = 0.0, spacing = 0.0, extent = 0.0;
  double blast_energy = 1.0, deposit_radius = 0.0;  // sedov
  double speed = 1.0, axial_length = 1.6;           // noh
  int held_end_layers = 0;                          // noh (rz)
};

//! The pair interaction and its parameters. `scheme` is the base scheme; a name of the library
//! with a variant in it (`riemann-nc`, `standard-no-heat-flux`) is read as its base with
//! `contact_pressure` or `heat_flux` set (parse.hpp).
struct InteractionSpec {
  std::string scheme = "riemann";  //!< standard, riemann, riemann2, riemann-kc, riemann2-kc
  double alpha = 1.0, beta = 2.0;  //!< standard: Monaghan viscosity
  bool heat_flux = true;           //!< standard: artificial conductivity on or off
  double heat_flux_alpha = 1.0;    //!< standard: α_u
  //! riemann*: acoustic (seed eq. 8) or bounded; left out (empty until parse() sets it):
  //! bounded for solids where the scheme has a -nc variant, else acoustic
  std::string contact_pressure;
};

//! Where time 0 lies and what an impact summary measures: `projectile` strikes `target`.
struct ImpactSpec {
  std::size_t projectile = 0, target = 1;
  std::optional<double> gap;  //!< of the projectile's front before the target (default Δ/2)
};

//! A whole scene, as read and checked.
struct Scene {
  std::filesystem::path file;
  std::string dimension;  //!< 1d, rz, 3d
  std::string kernel = "cubic-bspline";
  InteractionSpec interaction;
  double courant = 0.3, acceleration = 0.25, eta = 1.2, min_dt_fraction = 1e-6;
  int reorder_every = 16;
  hvsph::Integrator integrator = hvsph::Integrator::ssp_rk2;
  double coarsen = 1.0;  //!< the factor --coarsen multiplied the spacings by
  std::vector<MaterialSpec> materials;
  std::vector<BodySpec> bodies;
  std::optional<SetupSpec> setup;
  std::optional<ImpactSpec> impact;
  double end_time = 0.0;
  std::vector<double> output_times;  //!< sorted, in (0, end_time]
  std::optional<int> output_count;   //!< output times given as {"count": N}
  std::vector<std::string> fields{"x",        "velocity", "density", "pressure", "internal_energy",
                                  "material", "id"};
  bool vtu = true, csv = false;
  bool vtu_binary = true;  //!< output.vtu_format: binary (appended raw data) or ascii
  std::vector<double> checkpoint_times;
  std::optional<int> checkpoint_count;  //!< checkpoint times given as {"count": N}
  //! latest.ckp, replaced every so many steps or minutes of wall time (0: not)
  int checkpoint_every_steps = 0;
  double checkpoint_every_minutes = 0.0;
  //! What makes the scene the scene a checkpoint belongs to: the file's "dimension",
  //! "materials", "bodies", "setup" and "impact" as compact JSON ("" where absent), by key.
  std::vector<std::pair<std::string, std::string>> identity;

  //! The EOS kind all materials share.
  const std::string& eos() const { return materials.front().eos; }
  //! The material model all materials share, as hvsph-run's schemes name it: the EOS kind, and
  //! "+strength" with strength (one compiled solid for every strength model, schemes.hpp).
  std::string material_model() const {
    const MaterialSpec& m = materials.front();
    return m.strength == "none" ? m.eos : m.eos + "+strength";
  }
  //! The library's name (hvsph/interaction/named.hpp) of the interaction this scene asks for:
  //! the scheme, `-nc` for the bounded contact pressure, `standard-no-heat-flux` for
  //! `"heat_flux": false`.
  std::string scheme_name() const {
    if (interaction.scheme == "standard") {
      return interaction.heat_flux ? "standard" : "standard-no-heat-flux";
    }
    return interaction.scheme + (interaction.contact_pressure == "bounded" ? "-nc" : "");
  }
};

namespace detail {
//! "a, b, c".
inline std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) {
    if (!out.empty()) out += ", ";
    out += n;
  }
  return out;
}

//! n times end·k/n, k = 1 … n (the snapshot times of hvsph::simulate_debris_cloud).
inline std::vector<double> evenly_spaced(double end, int n) {
  std::vector<double> out;
  for (int k = 1; k <= n; ++k) out.push_back(end * k / n);
  return out;
}

}  // namespace detail

//! The CSV/field names a scene may ask for.
inline const std::vector<std::string>& known_fields() {
  static const std::vector<std::string> names{
      "x",        "velocity", "density", "pressure",        "internal_energy",
      "material", "id",       "mass",    "smoothing_length"};
  return names;
}

}  // namespace runner

// Two elastic rings colliding in 2D planar (plane strain), the tensile-instability test of Gray,
// Monaghan & Swift 2001 (Comput Methods Appl Mech Eng 190, 6641, §5.3; after Monaghan 2000,
// J Comput Phys 159, 290, §6): rubber rings of inner radius 3 cm and outer radius 4 cm, their
// centres 8.2 cm apart, each moving at 0.059 c0 toward the other. Hooke's solid with E = 1e7,
// ν = 0.3975, ρ0 = 1 (Gray et al.'s units). After the contact the rings rebound; standard SPH's
// tensile instability clumps their particles where the stress is tensile, unless the artificial
// stress of hvsph::MonaghanArtificialStress (ε = 0.3, n = 4) holds them apart (docs/physics.md
// §8, eq. S18; docs/validation.md, "Strength").
//   colliding_rings                      with the artificial stress
//   colliding_rings --epsilon 0          without it: the asserted negative result
//   colliding_rings --spacing 0.0005 --json
// The material: hvsph::VonMises with a yield stress no state reaches (an elastic solid) on a
// Mie-Grüneisen EOS with s = 1 and Γ0 = 0, p = ρ0 c0² μ (1 + μ) for μ = ρ/ρ0 - 1: Gray et al.'s
// p = c0² (ρ - ρ0) to within μ (|μ| < 0.06 here), c0² = K/ρ0 with K the bulk modulus of E, ν.
// Exit status: 0 on success, 2 on a bad option (nothing is run), 1 when the run itself fails.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <exception>
#include <filesystem>
#include <iostream>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "cli_text.hpp"
#include "hvsph/analysis/fragments.hpp"
#include "hvsph/dimension/cartesian.hpp"
#include "hvsph/eos/mie_gruneisen.hpp"
#include "hvsph/interaction/standard.hpp"
#include "hvsph/io/png.hpp"
#include "hvsph/kernel/cubic_bspline.hpp"
#include "hvsph/material/artificial_stress.hpp"
#include "hvsph/material/solid.hpp"
#include "hvsph/solver.hpp"
#include "hvsph/version.hpp"

namespace {

using example::json_number;
using example::number;

// Gray, Monaghan & Swift 2001, §5.3: the rings and the rubber.
constexpr double inner_radius = 0.03, outer_radius = 0.04, centre_distance = 0.082;
constexpr double young_modulus = 1e7, poisson_ratio = 0.3975, rho0 = 1.0;
constexpr double approach_fraction = 0.059;  // each ring's speed, in c0

//! K = E/(3(1 - 2ν)) and G = E/(2(1 + ν)) of an isotropic solid.
double bulk_modulus() { return young_modulus / (3.0 * (1.0 - 2.0 * poisson_ratio)); }
double shear_modulus() { return young_modulus / (2.0 * (1.0 + poisson_ratio)); }
double sound_speed() { return std::sqrt(bulk_modulus() / rho0); }

struct Options {
  double spacing = 0.001;  //!< the lattice spacing Δ; the rings are 10 spacings thick
  double epsilon = 0.3;    //!< the artificial stress's ε; 0: none (a solid without it)
  double t_end = 4e-4;     //!< past the rebound
  double eta = 1.3;
  std::string output_dir;  //!< pictures at 4 times, in one frame, when given
  bool json = false;
};

//! The two rings on a square lattice of spacing Δ: the cell centres within [r_i, r_o) of each
//! centre, of mass ρ0 Δ² (per unit depth), the left ring (ids first) moving at +v, the right at -v.
hvsph::Particles<hvsph::Plane> rings(double spacing, double speed) {
  hvsph::Particles<hvsph::Plane> p;
  const auto across = static_cast<long>(std::ceil(outer_radius / spacing));
  for (const double side : {-1.0, 1.0}) {
    const double centre = 0.5 * side * centre_distance;
    for (long i = -across; i < across; ++i) {
      for (long j = -across; j < across; ++j) {
        const double dx = (static_cast<double>(i) + 0.5) * spacing;
        const double dy = (static_cast<double>(j) + 0.5) * spacing;
        const double r2 = dx * dx + dy * dy;
        if (r2 < inner_radius * inner_radius || r2 >= outer_radius * outer_radius) continue;
        p.add(hvsph::Plane::Vector(centre + dx, dy), hvsph::Plane::Vector(-side * speed, 0.0),
              rho0 * spacing * spacing, rho0, 0.0, 0);
      }
    }
  }
  return p;
}

struct RingsResult {
  std::size_t particles = 0, steps = 0;
  double left_velocity = 0.0, right_velocity = 0.0;  //!< mass-weighted mean v_x at t_end
  std::size_t fragments = 0, single_particles = 0;   //!< friends of friends at 1.5 Δ
  double clumped_share = 0.0;  //!< share of particles whose nearest neighbour is within Δ/2
  double min_gap = 0.0;        //!< the closest pair, in spacings
  double energy_drift = 0.0;   //!< |E(t_end) - E(0)|/E(0)
  double wall_seconds = 0.0;
};

//! The distance from each particle to its nearest neighbour, in spacings, by brute force (the
//! rings have a few thousand particles).
std::vector<double> nearest_gaps(const hvsph::Particles<hvsph::Plane>& p, double spacing) {
  std::vector<double> nearest(p.size(), std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const double r = (p.x[i] - p.x[j]).norm() / spacing;
      nearest[i] = std::min(nearest[i], r);
      nearest[j] = std::min(nearest[j], r);
    }
  }
  return nearest;
}

template <class Material>
RingsResult run(const Material& material, const Options& o) {
  using Solver = hvsph::Solver<hvsph::Plane, hvsph::CubicBSpline, hvsph::Standard<>, Material>;
  hvsph::SolverSettings settings;
  settings.eta = o.eta;
  const double speed = approach_fraction * sound_speed();
  Solver solver(rings(o.spacing, speed), {material}, {}, settings);
  const auto start = std::chrono::steady_clock::now();
  const hvsph::Budget<hvsph::Plane> before = solver.budget();
  const std::size_t half = solver.particles().size() / 2;  // ids below: the left ring
  hvsph::SideViewStyle style;
  style.width = 600;
  style.height = 300;
  style.x_name = "x";
  style.y_name = "y";
  style.length_unit = "m";
  style.time_unit = "s";
  style.window = std::array<double, 4>{-0.12, 0.12, -0.06, 0.06};
  for (int k = 1; k <= 4; ++k) {
    solver.run_until(o.t_end * k / 4);
    if (!o.output_dir.empty()) {
      style.time = solver.time();
      hvsph::write_side_view_png(
          std::filesystem::path(o.output_dir) / ("rings_" + std::to_string(k) + ".png"),
          solver.particles(), style);
    }
  }
  RingsResult out;
  const auto& p = solver.particles();
  out.particles = p.size();
  out.steps = solver.steps();
  double left_mass = 0.0, right_mass = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const bool left = p.id[i] < half;
    (left ? out.left_velocity : out.right_velocity) += p.m[i] * p.v[i][0];
    (left ? left_mass : right_mass) += p.m[i];
  }
  out.left_velocity /= left_mass;
  out.right_velocity /= right_mass;
  const auto table = hvsph::fragment_table(p, 1.5 * o.spacing);
  out.fragments = table.fragments.size();
  out.single_particles = table.single_particles;
  const std::vector<double> gaps = nearest_gaps(p, o.spacing);
  out.min_gap = *std::min_element(gaps.begin(), gaps.end());
  out.clumped_share = static_cast<double>(std::count_if(gaps.begin(), gaps.end(),
                                                        [](double g) { return g < 0.5; })) /
                      static_cast<double>(gaps.size());
  const hvsph::Budget<hvsph::Plane> after = solver.budget();
  out.energy_drift = std::abs(after.total_energy() - before.total_energy()) / before.total_energy();
  out.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Two elastic rings colliding in 2D planar (Gray, Monaghan & Swift 2001, sec. 5.3): the "
      "tensile instability, and Monaghan's artificial stress against it."};
  app.set_version_flag("--version",
                       std::string("colliding_rings (hvsph ") + hvsph::version_string + ")");
  Options o;
  app.add_option("--spacing", o.spacing, "Lattice spacing, m (the rings are 0.01 m thick)")
      ->type_name("M")
      ->capture_default_str();
  app.add_option("--epsilon", o.epsilon, "Artificial stress epsilon; 0: none")
      ->type_name("E")
      ->capture_default_str();
  app.add_option("--t-end", o.t_end, "End time, s")->type_name("S")->capture_default_str();
  app.add_option("--eta", o.eta, "h = eta (m/rho)^(1/2)")->type_name("ETA")->capture_default_str();
  app.add_option("--output-dir", o.output_dir, "Write rings_1..4.png there, in one frame")
      ->type_name("DIR");
  app.add_flag("--json", o.json, "Print the results as one JSON object");
  try {
    app.parse(argc, argv);
    if (!(o.spacing > 0.0 && o.spacing <= 0.0025)) {
      throw CLI::ValidationError(
          "--spacing: must be in (0, 0.0025] (4 spacings across a ring), got " + number(o.spacing));
    }
    if (!(o.epsilon >= 0.0) || !std::isfinite(o.epsilon)) {
      throw CLI::ValidationError("--epsilon: must be >= 0, got " + number(o.epsilon));
    }
    if (!(o.t_end > 0.0) || !std::isfinite(o.t_end)) {
      throw CLI::ValidationError("--t-end: must be > 0, got " + number(o.t_end));
    }
    if (!(o.eta > 0.0) || !std::isfinite(o.eta)) {
      throw CLI::ValidationError("--eta: must be > 0, got " + number(o.eta));
    }
    if (!o.output_dir.empty()) std::filesystem::create_directories(o.output_dir);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  } catch (const std::exception& e) {
    std::cerr << "colliding_rings: " << e.what() << "\n";
    return 2;
  }
  try {
    const hvsph::MieGruneisen eos(rho0, sound_speed(), 1.0, 0.0);
    const hvsph::VonMises elastic(shear_modulus(), 1e30);  // a yield stress no state reaches
    RingsResult r;
    if (o.epsilon > 0.0) {
      using Cured = hvsph::Solid<hvsph::MieGruneisen, hvsph::VonMises, hvsph::NoFailure,
                                 hvsph::MonaghanArtificialStress>;
      r = run(Cured{eos, elastic, {}, hvsph::MonaghanArtificialStress(o.epsilon)}, o);
    } else {
      r = run(hvsph::Solid<hvsph::MieGruneisen, hvsph::VonMises>{eos, elastic}, o);
    }
    const double v0 = approach_fraction * sound_speed();
    if (o.json) {
      std::cout << "{\"spacing\": " << json_number(o.spacing)
                << ", \"epsilon\": " << json_number(o.epsilon)
                << ", \"t_end\": " << json_number(o.t_end) << ", \"particles\": " << r.particles
                << ", \"steps\": " << r.steps << ", \"approach_speed\": " << json_number(v0)
                << ", \"left_velocity\": " << json_number(r.left_velocity)
                << ", \"right_velocity\": " << json_number(r.right_velocity)
                << ", \"separation_speed_ratio\": "
                << json_number((r.right_velocity - r.left_velocity) / (2.0 * v0))
                << ", \"fragments\": " << r.fragments
                << ", \"single_particles\": " << r.single_particles
                << ", \"clumped_share\": " << json_number(r.clumped_share)
                << ", \"min_gap\": " << json_number(r.min_gap)
                << ", \"energy_drift\": " << json_number(r.energy_drift)
                << ", \"wall_time_s\": " << json_number(r.wall_seconds) << "}\n";
    } else {
      std::cout << "colliding rings, epsilon " << o.epsilon << ": " << r.particles << " particles, "
                << r.steps << " steps, " << r.wall_seconds << " s\n"
                << "  ring velocities at t_end: left " << r.left_velocity << ", right "
                << r.right_velocity << " (each approached at " << v0
                << "; separation over approach speed "
                << (r.right_velocity - r.left_velocity) / (2.0 * v0) << ")\n"
                << "  " << r.fragments << " fragments, " << r.single_particles
                << " single particles; closest pair " << r.min_gap << " spacings, "
                << 100.0 * r.clumped_share << " % of particles within half a spacing of another\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "colliding_rings: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

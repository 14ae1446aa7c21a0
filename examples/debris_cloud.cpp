// The debris cloud of a projectile striking a thin plate (seed §5), in RZ or 3D, with any of the
// interactions: writes summary.json, a ParaView series (snapshots.pvd + .vtu) and cloud.png.
// Default: --case 4-1289 --geometry rz --interaction riemann-hybrid-nc (the README's demo; of the
// Riemann schemes the smallest largest error of the six Piekutowski velocities at every
// resolution, docs/accuracy-cost-impact.md; the seed's scheme is riemann-nc).
// Exit status: 0 on success, 2 on a bad option, 1 when the run fails; a run that fails with a
// hvsph::SimulationFault writes its last good state to <output-dir>/last_good.vtu first.
// Built with HVSPH_MPI, `mpirun -n R debris_cloud ...` runs it on R ranks (program_ranks.hpp):
// the same options and outputs, the snapshots then .pvtu files of one piece a rank, and each
// rank's last good state last_good_<rank>.vtu.
#include "cli_text.hpp"
#include "fault_output.hpp"
#include "program_ranks.hpp"

#include <CLI/CLI.hpp>

#include <hvsph/hvsph.hpp>
#include <hvsph/analysis/debris_cloud.hpp>
#include <hvsph/analysis/fragments.hpp>
#include <hvsph/dimension/axisymmetric.hpp>
#include <hvsph/io/png.hpp>
#include <hvsph/io/vtk.hpp>
#include <hvsph/scene/debris_cloud.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

struct Options {
  std::string case_name = "4-1289";
  std::string geometry = "rz";
  std::string interaction = "riemann-hybrid-nc";
  std::string output_dir = "debris-cloud";
  int snapshots = 0;  // 0: the case's
  bool overwrite = false;
  bool quiet = false;
  bool pictures = false;         // cloud_<k>.png at every snapshot, not only cloud.png at the end
  int picture_width = 1200;      // pixels; the height two thirds of it
  bool strength = false;         // solids with strength (--strength-model picks the model)
  std::string failure = "none";  // with strength: none or spall (PersistentSpall)
  hvsph::SolverSettings settings = hvsph::debris_cloud_settings();
};

using hvsph_examples::last_good_name;

//! The name of snapshot k: a .vtu, or on several ranks the .pvtu that joins their pieces.
std::string snapshot_name(int k, int ranks) {
  return hvsph_examples::snapshot_name("snapshot", k, ranks);
}

//! Names that the run writes into the output directory, to refuse replacing a user's files.
std::vector<fs::path> outputs_in(const fs::path& dir, int snapshots, int ranks) {
  std::vector<fs::path> files{dir / "summary.json", dir / "cloud.png", dir / "snapshots.pvd"};
  for (int r = 0; r < ranks; ++r) files.push_back(dir / last_good_name(r, ranks));
  for (int k = 0; k <= snapshots; ++k) {
    for (const fs::path& f : hvsph_examples::snapshot_files(dir / snapshot_name(k, ranks), ranks)) {
      files.push_back(f);
    }
    char name[32];
    std::snprintf(name, sizeof name, "cloud_%04d.png", k);
    files.push_back(dir / name);
  }
  return files;
}

//! Creates --output-dir, or refuses when it holds a file this run would replace (rank 0 looks,
//! and every rank throws what it found).
void prepare_output_dir(const fs::path& dir, int snapshots, bool overwrite,
                        const hvsph_examples::ProgramRanks& ranks) {
  std::string error;
  if (ranks.writes()) {
    if (fs::exists(dir) && !fs::is_directory(dir)) {
      error = "--output-dir: '" + dir.string() + "' is not a directory";
    }
    for (const fs::path& f : outputs_in(dir, snapshots, ranks.ranks())) {
      if (error.empty() && !overwrite && fs::exists(f)) {
        error =
            "--output-dir: '" + f.string() + "' already exists (pass --overwrite to replace it)";
      }
    }
    if (error.empty()) fs::create_directories(dir);
  }
  error = hvsph_examples::ProgramRanks::from_first(error);
  if (!error.empty()) throw std::invalid_argument(error);
}

using example::json_number;

template <class D>
std::string vector_json(const typename D::Vector& v) {
  std::string out = "[";
  for (int d = 0; d < D::dims; ++d) out += (d ? ", " : "") + json_number(v[d]);
  return out + "]";
}

template <class D>
void write_summary(const fs::path& file, const Options& o, const hvsph::DebrisCloudCase& c,
                   const hvsph::DebrisCloud& scene, const hvsph::DebrisCloudResult<D>& r,
                   const hvsph::CloudPointDefinition& def,
                   const std::optional<hvsph::FragmentTable<D>>& fragments) {
  std::ofstream out = hvsph::detail::open_output(file, "debris_cloud");
  const auto& v = r.velocities;
  const auto reference = [&](const char* key, const std::optional<hvsph::CloudReference>& ref) {
    out << "  \"" << key << "\": ";
    if (!ref) {
      out << "null,\n";
      return;
    }
    out << "{\"front_velocity\": " << ref->front << ", \"centroid_velocity\": " << ref->centre
        << ", \"rear_velocity\": " << ref->rear
        << ", \"relative_error\": {\"front\": " << json_number(v.front / ref->front - 1.0)
        << ", \"centroid\": " << json_number(v.centre / ref->centre - 1.0)
        << ", \"rear\": " << json_number(v.rear / ref->rear - 1.0) << "}},\n";
  };
  const double axial_momentum_error =
      std::abs(r.final.momentum[0] - r.initial.momentum[0]) / std::abs(r.initial.momentum[0]);
  out << "{\n";
  out << "  \"case\": \"" << c.name << "\",\n  \"geometry\": \"" << o.geometry
      << "\",\n  \"interaction\": \"" << o.interaction << "\",\n  \"integrator\": \""
      << hvsph::to_string(o.settings.integrator) << "\",\n  \"strength\": \""
      << (o.strength ? scene.strength_model : "none") << "\",\n  \"failure\": \"" << o.failure
      << "\",\n";
  out << "  \"projectile\": {\"shape\": \"" << scene.projectile_shape
      << "\", \"diameter_mm\": " << scene.diameter << ", \"length_mm\": " << scene.length
      << ", \"material\": \"" << scene.projectile_material << "\"},\n";
  out << "  \"plate\": {\"thickness_mm\": " << scene.plate_thickness
      << ", \"radius_mm\": " << scene.resolved_plate_radius() << ", \"material\": \""
      << scene.plate_material << "\"},\n";
  out << "  \"impact_velocity\": " << scene.velocity << ",\n  \"t_end_us\": " << scene.t_end
      << ",\n  \"spacing_mm\": " << scene.spacing << ",\n";
  out << "  \"front_velocity\": " << json_number(v.front) << ",\n";
  out << "  \"centroid_velocity\": " << json_number(v.centre) << ",\n";
  out << "  \"rear_velocity\": " << json_number(v.rear) << ",\n";
  out << "  \"projectile_centre_of_mass_velocity\": " << json_number(v.projectile_centre) << ",\n";
  out << "  \"debris_centre_of_mass_velocity\": " << json_number(v.debris_centre) << ",\n";
  out << "  \"definitions\": {\n"
      << "    \"shot_line_tube_radius_mm\": " << def.tube_radius << ",\n"
      << "    \"front_velocity\": \"u_c1, leading edge of the cloud on the shot line: velocity of "
         "the axial position below which "
      << def.front_quantile * 100
      << " % of the debris mass in the shot-line tube lies (debris: material beyond the plate's "
         "rear face; tube: within shot_line_tube_radius_mm of the axis)\",\n"
      << "    \"centroid_velocity\": \"u_c2, centre of the internal structure of projectile "
         "material: velocity of the axial position that halves the projectile mass in the "
         "shot-line tube ("
      << def.centre_quantile * 100 << " % quantile)\",\n"
      << "    \"rear_velocity\": \"u_c4, rear of the projectile material on the shot line: "
         "velocity of the "
      << def.rear_quantile * 100 << " % axial quantile of the projectile mass in the tube\",\n"
      << "    \"velocity_of_a_point\": \"least-squares slope of the point's position over "
      << r.samples.size() << " samples in [" << r.fit_from << ", " << scene.t_end
      << "] us after contact\",\n"
      << "    \"projectile_centre_of_mass_velocity\": \"slope of the projectile material's "
         "mass-weighted mean axial position\",\n"
      << "    \"debris_centre_of_mass_velocity\": \"mass-weighted mean axial velocity of all "
         "debris at the end\"\n  },\n";
  reference("experiment", c.experiment);
  reference("seed_sph", c.seed_sph);
  if (fragments) {  // friends-of-friends at t_end (hvsph/analysis/fragments.hpp)
    const std::size_t listed = std::min<std::size_t>(fragments->fragments.size(), 10);
    out << "  \"fragments\": {\"link_length_mm\": " << json_number(fragments->link_length)
        << ", \"count\": " << fragments->fragments.size()
        << ", \"single_particles\": " << fragments->single_particles
        << ", \"single_mass\": " << json_number(fragments->single_mass) << ", \"largest\": [";
    for (std::size_t k = 0; k < listed; ++k) {
      const auto& f = fragments->fragments[k];
      out << (k ? ", " : "") << "{\"mass\": " << json_number(f.mass)
          << ", \"particles\": " << f.particles << ", \"velocity\": " << vector_json<D>(f.velocity)
          << "}";
    }
    out << "]},\n";
  }
  out << "  \"particles\": " << r.particles << ",\n  \"steps\": " << r.steps
      << ",\n  \"wall_time_s\": " << json_number(r.wall_seconds) << ",\n";
  out << "  \"budgets\": {\n"
      << "    \"mass\": {\"initial\": " << json_number(r.initial.mass)
      << ", \"final\": " << json_number(r.final.mass) << ", \"relative_error\": "
      << json_number(hvsph::relative_change(r.initial.mass, r.final.mass)) << "},\n"
      << "    \"momentum\": {\"initial\": " << vector_json<D>(r.initial.momentum)
      << ", \"final\": " << vector_json<D>(r.final.momentum)
      << ", \"relative_error_axial\": " << json_number(axial_momentum_error) << "},\n"
      << "    \"total_energy\": {\"initial\": " << json_number(r.initial.total_energy())
      << ", \"final\": " << json_number(r.final.total_energy()) << ", \"relative_error\": "
      << json_number(hvsph::relative_change(r.initial.total_energy(), r.final.total_energy()))
      << ", \"kinetic_final\": " << json_number(r.final.kinetic)
      << ", \"internal_final\": " << json_number(r.final.internal) << "}\n  }\n}\n";
  hvsph::detail::close_output(out, file, "debris_cloud");
}

//! The style of every picture of a run: one window for all, from what the scene knows before
//! the run, so that a series of cloud_<k>.png can be animated. The cloud's front moves at most at
//! the impact speed, so the window reaches 5 % beyond the plate's rear face plus velocity × t_end
//! (and 1 mm), behind the plate 0.4 times as far (the ejecta veil thrown back, the projectile at
//! t = 0), and out to the plate's resolved radius (more where the image's aspect leaves room).
//! The legend names the projectile's and the plate's materials.
template <class D>
hvsph::SideViewStyle cloud_picture_style(const hvsph::DebrisCloud& scene, int width) {
  hvsph::SideViewStyle style;
  style.width = width;
  style.height = 2 * width / 3;
  style.mirror_axis = D::has_axis;
  style.margin_fraction = 0.02;
  style.x_name = "z";
  style.y_name = D::has_axis ? "r" : "x";
  style.material_names = {"projectile " + scene.projectile_material,
                          "plate " + scene.plate_material};
  const double z_hi = 1.05 * (scene.plate_thickness + scene.velocity * scene.t_end) + 1.0;
  const double z_lo = -0.4 * z_hi;
  const double r_hi = 1.05 * std::max(scene.resolved_plate_radius(), 0.5 * scene.diameter);
  style.window = std::array<double, 4>{z_lo, z_hi, -r_hi, r_hi};
  return style;
}

template <class D, class I, class M = hvsph::MieGruneisen>
int run(const Options& o, const hvsph::DebrisCloudCase& c, const hvsph::DebrisCloud& scene,
        int snapshots, const hvsph_examples::ProgramRanks& ranks) {
  const fs::path dir = o.output_dir;
  std::optional<hvsph::PvdSeries> series;
  if (ranks.writes()) series.emplace(dir / "snapshots.pvd");
  std::optional<hvsph::FragmentTable<D>> fragments;
  const hvsph::SideViewStyle picture_style = cloud_picture_style<D>(scene, o.picture_width);
  const auto on_snapshot = [&](const auto& solver, double t, int k) {
    const std::string name = snapshot_name(k, ranks.ranks());
    hvsph_examples::write_snapshot(solver, dir / name, {.time = t});
    // on several ranks every rank's particles, on rank 0; else the solver's own
    const auto gathered = hvsph_examples::gathered_if_split(solver);
    const auto& p = gathered ? *gathered : solver.particles();
    if (!ranks.writes()) return;
    if (k == snapshots && o.strength) fragments = hvsph::fragment_table(p, 1.5 * scene.spacing);
    series->add(t, dir / name);
    if (!o.quiet) {
      std::cerr << "t = " << std::setw(6) << t << " us  step " << solver.steps() << "  dt "
                << solver.last_step().dt << " (" << hvsph::to_string(solver.last_step().limit)
                << ")\n";
    }
    if (k == snapshots || o.pictures) {
      hvsph::SideViewStyle style = picture_style;
      style.time = t;
      if (o.pictures) {
        char picture[32];
        std::snprintf(picture, sizeof picture, "cloud_%04d.png", k);
        hvsph::write_side_view_png(dir / picture, p, style);
      }
      if (k == snapshots) hvsph::write_side_view_png(dir / "cloud.png", p, style);
    }
  };
  const hvsph::CloudPointDefinition def = scene.cloud_point_definition();
  using Domain = hvsph_examples::ProgramDomain;
  const auto result = [&] {
    if constexpr (Domain::distributed) {
      return hvsph::simulate_debris_cloud<D, I, M, Domain>(scene, snapshots, on_snapshot,
                                                           o.settings, I{}, Domain());
    } else {
      return hvsph::simulate_debris_cloud<D, I, M>(scene, snapshots, on_snapshot, o.settings);
    }
  }();
  if (!ranks.writes()) return 0;
  write_summary(dir / "summary.json", o, c, scene, result, def, fragments);
  const auto& v = result.velocities;
  std::cout << c.name << " (" << o.geometry
            << (ranks.ranks() > 1 ? ", " + std::to_string(ranks.ranks()) + " ranks" : std::string())
            << ", " << o.interaction
            << (o.strength ? ", strength " + scene.strength_model : std::string())
            << (o.failure != "none" ? ", failure " + o.failure : std::string()) << ", "
            << hvsph::to_string(o.settings.integrator) << "): " << result.particles
            << " particles, " << result.steps << " steps, " << std::setprecision(3)
            << result.wall_seconds << " s\n";
  std::cout << std::setprecision(4) << "  u_c1 front " << v.front << " km/s, u_c2 centre "
            << v.centre << " km/s, u_c4 rear " << v.rear << " km/s";
  if (c.experiment) {
    std::cout << "  (experiment " << c.experiment->front << ", " << c.experiment->centre << ", "
              << c.experiment->rear << ")";
  }
  if (fragments) {
    std::cout << "\n  fragments (friends-of-friends, link " << 1.5 * scene.spacing
              << " mm): " << fragments->fragments.size() << ", and " << fragments->single_particles
              << " single particles";
  }
  std::cout << "\n  centre of mass: projectile " << v.projectile_centre << " km/s, all debris "
            << v.debris_centre << " km/s\n  wrote " << (dir / "summary.json").string() << ", "
            << (dir / "cloud.png").string() << ", " << (dir / "snapshots.pvd").string() << "\n";
  return 0;
}

//! The run with the interaction called --interaction (hvsph/interaction/named.hpp).
template <class D>
int run_geometry(const Options& o, const hvsph::DebrisCloudCase& c, const hvsph::DebrisCloud& scene,
                 int snapshots, const hvsph_examples::ProgramRanks& ranks) {
  if (o.strength) {
    return hvsph::with_interaction_named<hvsph::DebrisCloudSolidInteractions>(
        o.interaction,
        [&]<class I>(const hvsph::NamedInteraction<I>&) {
          if (o.failure == "spall") {
            return run<D, I, hvsph::DebrisCloudSpallingSolid>(o, c, scene, snapshots, ranks);
          }
          return run<D, I, hvsph::DebrisCloudSolid>(o, c, scene, snapshots, ranks);
        },
        "--interaction");
  }
  return hvsph::with_interaction_named<hvsph::DebrisCloudInteractions>(
      o.interaction,
      [&]<class I>(const hvsph::NamedInteraction<I>&) {
        return run<D, I>(o, c, scene, snapshots, ranks);
      },
      "--interaction");
}

//! The names of the interactions, each with its description, for --help.
std::string interaction_help() {
  std::string out = "Pair interaction (docs/user-guide.md):";
  for (const hvsph::SchemeName& s : hvsph::scheme_names<hvsph::DebrisCloudInteractions>()) {
    out += std::string("\n  ") + s.name + ": " + s.description;
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  const hvsph_examples::ProgramRanks ranks(argc, argv);
  CLI::App app{"hvsph debris cloud: a projectile through a thin plate (seed paper, section 5)"};
  app.set_version_flag("--version",
                       std::string("debris_cloud (hvsph ") + hvsph::version_string + ")");
  Options o;
  hvsph::DebrisCloud scene;
  std::string cases;
  for (const auto& c : hvsph::debris_cloud_cases())
    cases += std::string("\n  ") + c.name + ": " + c.description;
  app.add_option("--case", o.case_name, "Preset of seed section 5:" + cases)->type_name("NAME");
  app.add_option("--geometry", o.geometry, "rz (axisymmetric) or 3d")->type_name("rz|3d");
  app.add_option("--interaction", o.interaction, interaction_help())
      ->type_name("NAME")
      ->capture_default_str();
  app.add_option("--projectile", scene.projectile_shape, "sphere, cylinder, rod or disk")
      ->type_name("SHAPE");
  app.add_option("--diameter", scene.diameter, "Projectile diameter")->type_name("MM");
  app.add_option("--length", scene.length, "Projectile length (cylinder, rod, disk)")
      ->type_name("MM");
  app.add_option("--plate-thickness", scene.plate_thickness, "Plate thickness")->type_name("MM");
  app.add_option("--plate-radius", scene.plate_radius, "Plate radius (default 1.5 diameters)")
      ->type_name("MM");
  app.add_option("--velocity", scene.velocity, "Impact velocity")->type_name("KM_S");
  app.add_option("--t-end", scene.t_end, "End time after first contact")->type_name("US");
  app.add_option("--spacing", scene.spacing, "Particle spacing (the seed uses 0.2)")
      ->type_name("MM");
  app.add_option("--projectile-material", scene.projectile_material, "Library material")
      ->type_name("MAT");
  app.add_option("--plate-material", scene.plate_material, "Library material")->type_name("MAT");
  app.add_option("--output-dir", o.output_dir, "Directory for summary.json, snapshots, cloud.png")
      ->type_name("DIR");
  app.add_option("--snapshots", o.snapshots, "Snapshots after t = 0 (default: the case's)")
      ->type_name("K");
  app.add_option("--cfl", o.settings.courant, "Courant number of the time step")
      ->type_name("C")
      ->capture_default_str();
  std::string integrator = hvsph::to_string(o.settings.integrator);
  app.add_option("--integrator", integrator,
                 "ssp_rk2 (two rate evaluations a step), leapfrog (one a step) or ssp_rk3 (three, "
                 "third order)")
      ->type_name("NAME")
      ->capture_default_str();
  app.add_flag("--overwrite", o.overwrite, "Allow replacing files in --output-dir");
  app.add_flag("--quiet", o.quiet, "No progress lines on stderr");
  app.add_flag("--pictures", o.pictures,
               "Also write cloud_<k>.png at every snapshot (all in the frame of cloud.png)");
  app.add_option("--picture-width", o.picture_width,
                 "Width of cloud.png and cloud_<k>.png (the height two thirds of it)")
      ->type_name("PIXELS")
      ->capture_default_str();
  app.add_flag("--strength", o.strength,
               "Solids with strength (docs/physics.md section 8), with --interaction standard or "
               "riemann-hybrid-nc: elastic-perfectly plastic by default (--strength-model)");
  app.add_option("--strength-model", scene.strength_model,
                 "With --strength (given alone, it implies it): von-mises (the materials' G0 and "
                 "Y0) or steinberg-guinan (G and Y of pressure, temperature and plastic strain, "
                 "zero at melt; Steinberg 1996)")
      ->type_name("MODEL")
      ->capture_default_str();
  app.add_option("--failure", o.failure,
                 "With --strength: none (the EOS's cut-off and fragments alone) or spall (a "
                 "particle past the spall strain fails for good: no tension, no shear)")
      ->type_name("MODEL")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  const auto given = [&](const char* name) { return app.count(name) > 0; };
  try {
    const hvsph::DebrisCloudCase& c = hvsph::debris_cloud_case(o.case_name);
    // Explicit options override the case.
    hvsph::DebrisCloud chosen = c.scene;
    if (given("--projectile")) chosen.projectile_shape = scene.projectile_shape;
    if (given("--diameter")) chosen.diameter = scene.diameter;
    if (given("--length")) chosen.length = scene.length;
    if (given("--plate-thickness")) chosen.plate_thickness = scene.plate_thickness;
    if (given("--plate-radius")) chosen.plate_radius = scene.plate_radius;
    if (given("--velocity")) chosen.velocity = scene.velocity;
    if (given("--t-end")) chosen.t_end = scene.t_end;
    if (given("--spacing")) chosen.spacing = scene.spacing;
    if (given("--projectile-material")) chosen.projectile_material = scene.projectile_material;
    if (given("--plate-material")) chosen.plate_material = scene.plate_material;
    if (given("--strength-model")) {
      chosen.strength_model = scene.strength_model;
      o.strength = true;
    }
    if (chosen.projectile_shape == "sphere") chosen.length = 0.0;
    if (o.geometry != "rz" && o.geometry != "3d") {
      throw std::invalid_argument("--geometry must be rz or 3d, got " + o.geometry);
    }
    hvsph::require_scheme_named<hvsph::DebrisCloudInteractions>(o.interaction, "--interaction");
    if (o.strength) {
      hvsph::require_scheme_named<hvsph::DebrisCloudSolidInteractions>(
          o.interaction, "--interaction with --strength");
    }
    if (o.failure != "none" && o.failure != "spall") {
      throw std::invalid_argument("--failure must be none or spall, got '" + o.failure + "'");
    }
    if (o.failure != "none" && !o.strength) {
      throw std::invalid_argument("--failure " + o.failure + ": needs --strength");
    }
    const int snapshots = given("--snapshots") ? o.snapshots : c.snapshots;
    if (o.picture_width < 150) {
      throw std::invalid_argument("--picture-width must be >= 150, got " +
                                  std::to_string(o.picture_width));
    }
    if (snapshots < 1) {
      throw std::invalid_argument("--snapshots must be >= 1, got " + std::to_string(snapshots));
    }
    chosen.validate();
    o.settings.integrator = hvsph::integrator_named(integrator, "--integrator");
    try {
      o.settings.validate();
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("--cfl: ") + e.what());
    }
    prepare_output_dir(o.output_dir, snapshots, o.overwrite, ranks);
    try {
      if (o.geometry == "rz") {
        return run_geometry<hvsph::Axisymmetric>(o, c, chosen, snapshots, ranks);
      }
      return run_geometry<hvsph::Space>(o, c, chosen, snapshots, ranks);
    } catch (const hvsph::SimulationFault& e) {
      if (ranks.writes()) std::cerr << "debris_cloud: the run stopped: " << e.what() << "\n";
      const std::string file = last_good_name(ranks.rank(), ranks.ranks());
      try {
        if (!hvsph_examples::write_last_good<hvsph::Axisymmetric>(e, o.output_dir, "debris_cloud",
                                                                  file) &&
            !hvsph_examples::write_last_good<hvsph::Space>(e, o.output_dir, "debris_cloud", file)) {
          std::cerr << "debris_cloud: no last good state to write\n";
        }
      } catch (const std::exception& write_error) {
        std::cerr << "debris_cloud: " << write_error.what() << "\n";
      }
      return 1;
    } catch (const std::runtime_error& e) {
      std::cerr << "debris_cloud: the run stopped: " << e.what() << "\n";
      return 1;
    }
  } catch (const std::invalid_argument& e) {
    if (ranks.writes()) std::cerr << "debris_cloud: " << e.what() << "\n";
    return 2;
  }
}

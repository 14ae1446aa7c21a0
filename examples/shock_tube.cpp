// 1D shock tube: runs one Riemann problem of two ideal gases with a chosen pair interaction and
// compares it with the exact solution.
//   shock_tube --case sod --interaction riemann2 --output sod.csv   (and sod.profile.png)
//   shock_tube --case seed --particles 1600 --json
// A case (hvsph::shock_tube_cases()) sets every physical option; options given explicitly
// override it. Exit status: 0 on success, 2 on a bad option (nothing is run or written), 1 when
// the run itself fails; when it fails with a hvsph::SimulationFault (a blown-up state or a
// collapsing time step) and --output is given, the last good state goes to
// <output>.last_good.csv (id,x,rho,u,p,e,m,h,material,held; never replacing a file without
// --overwrite).
#include "cli_text.hpp"
#include "profile_picture.hpp"

#include <CLI/CLI.hpp>

#include <array>
#include <charconv>
#include <cmath>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "hvsph/fault.hpp"
#include "hvsph/interaction/riemann_contact.hpp"
#include "hvsph/interaction/standard.hpp"
#include "hvsph/scene/shock_tube.hpp"
#include "hvsph/scene/shock_tube_run.hpp"
#include "hvsph/solver.hpp"
#include "hvsph/version.hpp"

namespace {

using example::json_number;
using example::number;
using example::UsageError;

// The run-time interaction name picks a compiled type through hvsph::shock_tube_schemes(), the
// shock-tube subset of the library's name table (hvsph/interaction/named.hpp).
std::string known_interactions() {
  return hvsph::detail::joined_names(hvsph::shock_tube_schemes());
}

std::string join(const std::vector<double>& values) {
  std::string out;
  for (const double v : values) out += (out.empty() ? "" : ",") + number(v);
  return out;
}

//! A comma-separated option must give exactly `count` values.
void require_count(const std::string& option, const std::vector<double>& v, std::size_t count,
                   const std::string& form) {
  if (v.size() != count) {
    throw UsageError(option + ": expected " + std::to_string(count) + " comma-separated values " +
                     form + ", got " + std::to_string(v.size()) + " (" + join(v) + ")");
  }
}

//! The option that sets each parameter ShockTube/SolverSettings::validate() may name, and what
//! the option calls it.
struct Parameter {
  std::string_view name, option, label;
};

constexpr std::array<Parameter, 14> parameters{{
    {"left.rho", "--left", "density"},
    {"left.u", "--left", "velocity"},
    {"left.p", "--left", "pressure"},
    {"right.rho", "--right", "density"},
    {"right.u", "--right", "velocity"},
    {"right.p", "--right", "pressure"},
    {"gamma_left", "--gamma-left", ""},
    {"gamma_right", "--gamma-right", ""},
    {"domain", "--domain", ""},
    {"x0", "--x0", ""},
    {"t_end", "--t-end", ""},
    {"particles", "--particles", ""},
    {"eta", "--eta", ""},
    {"courant", "--cfl", ""},
}};

//! Rewrites a library message "Where: left.rho must be > 0, got -1" in terms of the options,
//! "--left: density must be > 0, got -1", saying when the value came from --case.
std::string option_message(const std::string& what, const CLI::App& app,
                           const std::string& case_name) {
  const std::size_t colon = what.find(": ");
  const std::size_t space = colon == std::string::npos ? colon : what.find(' ', colon + 2);
  if (space == std::string::npos) return what;
  const std::string_view name = std::string_view(what).substr(colon + 2, space - colon - 2);
  for (const Parameter& p : parameters) {
    if (p.name != name) continue;
    std::string option(p.option);
    if (option.starts_with("--gamma-") && app.count(option) == 0 && app.count("--gamma") > 0) {
      option = "--gamma";
    }
    std::string message =
        option + ":" + (p.label.empty() ? "" : " " + std::string(p.label)) + what.substr(space);
    if (app.count(option) == 0) message += " (from --case " + case_name + ")";
    return message;
  }
  return what;
}

//! Refuses an --output that cannot be written or would replace a file without --overwrite.
void check_output(const std::string& output, bool overwrite) {
  namespace fs = std::filesystem;
  if (output.empty()) throw UsageError("--output: must not be empty");
  const fs::path path(output);
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (fs::is_directory(status)) throw UsageError("--output: '" + output + "' is a directory");
  if (fs::exists(status) && !overwrite) {
    throw UsageError("--output: file '" + output +
                     "' already exists (pass --overwrite to replace it)");
  }
  const fs::path parent = path.parent_path();
  if (!parent.empty() && !fs::is_directory(parent, ec)) {
    throw UsageError("--output: directory '" + parent.string() + "' of '" + output +
                     "' does not exist");
  }
}

//! The profile picture written beside --output FILE.csv: FILE.profile.png.
std::string picture_of(const std::string& output) {
  return std::filesystem::path(output).replace_extension(".profile.png").string();
}

void write_csv(const std::string& output, bool overwrite, const hvsph::ShockTubeResult& r) {
  check_output(output, overwrite);  // again, in case the file appeared during the run
  std::ofstream out(output, std::ios::trunc);
  if (!out) throw std::runtime_error("--output: cannot open '" + output + "' for writing");
  out << "x,rho,u,p,e,rho_exact,u_exact,p_exact\n";
  for (std::size_t i = 0; i < r.x.size(); ++i) {
    for (const double v :
         {r.x[i], r.rho[i], r.u[i], r.p[i], r.e[i], r.rho_exact[i], r.u_exact[i]}) {
      out << number(v) << ',';
    }
    out << number(r.p_exact[i]) << '\n';
  }
  out.close();
  if (!out) throw std::runtime_error("--output: writing '" + output + "' failed");
}

//! Writes the last good state a fault carries next to --output; returns what it did, for the
//! message.
std::string write_last_good(const hvsph::SimulationFault& fault, const std::string& output,
                            bool overwrite) {
  const hvsph::LastGoodState<hvsph::Line>* good = fault.last_good<hvsph::Line>();
  if (good == nullptr) return "no last good state to write";
  if (output.empty()) return "the last good state is not written (no --output)";
  const std::string file = output + ".last_good.csv";
  if (std::filesystem::exists(file) && !overwrite) {
    return "the last good state is not written: '" + file +
           "' already exists (pass --overwrite to replace it)";
  }
  const hvsph::Particles<hvsph::Line>& p = good->particles;
  std::vector<std::size_t> by_id(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) by_id[p.id[i]] = i;
  std::ofstream out(file, std::ios::trunc);
  out << "id,x,rho,u,p,e,m,h,material,held\n";
  for (const std::size_t i : by_id) {
    out << p.id[i] << ',' << number(p.x[i][0]) << ',' << number(p.rho[i]) << ','
        << number(p.v[i][0]) << ',' << number(good->pressure[i]) << ',' << number(p.e[i]) << ','
        << number(p.m[i]) << ',' << number(p.h[i]) << ',' << p.material[i] << ','
        << static_cast<int>(p.held[i]) << '\n';
  }
  out.close();
  if (!out) return "writing the last good state to '" + file + "' failed";
  return "wrote the last good state (step " + std::to_string(good->steps) +
         ", t = " + number(good->time) + ") to " + file;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "1D shock tube of two ideal gases, compared with the exact Riemann solution.\n"
      "A --case sets every physical option; options given explicitly override it."};
  app.set_version_flag("--version",
                       std::string("shock_tube (hvsph ") + hvsph::version_string + ")");

  // the default scheme: the cheapest at the finest levels of docs/accuracy-cost.md (Sod)
  std::string case_name = "sod", interaction_name = "riemann2-hf-sum", output;
  std::vector<double> left, right, domain;
  double gamma = 0.0, gamma_left = 0.0, gamma_right = 0.0, x0 = 0.0, t_end = 0.0;
  int particles = 0;
  bool overwrite = false, json = false;
  hvsph::SolverSettings settings = hvsph::ShockTube::recommended_settings();

  app.add_option("--case", case_name,
                 "Preset: " + hvsph::detail::joined_names(hvsph::shock_tube_cases()))
      ->capture_default_str();
  const auto list = [&](const char* name, std::vector<double>& v, const char* what,
                        const char* form) {
    app.add_option(name, v, what)->delimiter(',')->allow_extra_args(false)->type_name(form);
  };
  list("--left", left, "Left state RHO,U,P", "RHO,U,P");
  list("--right", right, "Right state RHO,U,P", "RHO,U,P");
  app.add_option("--gamma", gamma, "Ratio of specific heats of both gases")->type_name("G");
  app.add_option("--gamma-left", gamma_left, "Gamma of the left gas (overrides --gamma)")
      ->type_name("G");
  app.add_option("--gamma-right", gamma_right, "Gamma of the right gas (overrides --gamma)")
      ->type_name("G");
  app.add_option("--x0", x0, "Initial discontinuity, inside --domain")->type_name("X");
  list("--domain", domain, "Analysed region A,B", "A,B");
  app.add_option("--t-end", t_end, "End time")->type_name("T");
  app.add_option("--particles", particles, "Equal-mass particles inside --domain at t = 0")
      ->type_name("N");
  app.add_option("--interaction", interaction_name,
                 "Pair interaction: " + known_interactions() +
                     " (riemann2 = reconstructed, -kc = kinematic continuity)")
      ->capture_default_str();
  app.add_option("--output", output,
                 "CSV of the particles in the domain: x,rho,u,p,e,rho_exact,u_exact,p_exact; "
                 "beside it FILE.profile.png, their profiles against the exact solution")
      ->type_name("FILE.csv");
  app.add_flag("--overwrite", overwrite, "Allow replacing an existing --output file");
  app.add_option("--eta", settings.eta, "Smoothing rule h = ETA (m/rho)")
      ->type_name("ETA")
      ->capture_default_str();
  app.add_option("--cfl", settings.courant, "Courant number")
      ->type_name("C")
      ->capture_default_str();
  std::string integrator = hvsph::to_string(settings.integrator);
  app.add_option("--integrator", integrator,
                 "ssp_rk2 (two rate evaluations a step), leapfrog (one a step) or ssp_rk3 (three, "
                 "third order)")
      ->type_name("NAME")
      ->capture_default_str();
  app.add_flag("--json", json, "Print the results as one JSON object");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;  // prints help (code 0) or the error to stderr
  }
  const auto given = [&](const char* option) { return app.count(option) > 0; };

  // Every option is checked before any work starts.
  const hvsph::ShockTubeScheme* interaction = nullptr;
  hvsph::ShockTube tube;
  try {
    try {
      tube = hvsph::shock_tube_case(case_name).tube;
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--case: ") + e.what());
    }
    try {
      interaction = &hvsph::shock_tube_scheme(interaction_name);
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--interaction: ") + e.what());
    }
    if (given("--left")) {
      require_count("--left", left, 3, "RHO,U,P");
      tube.left = {left[0], left[1], left[2]};
    }
    if (given("--right")) {
      require_count("--right", right, 3, "RHO,U,P");
      tube.right = {right[0], right[1], right[2]};
    }
    if (given("--gamma")) tube.gamma_left = tube.gamma_right = gamma;
    if (given("--gamma-left")) tube.gamma_left = gamma_left;
    if (given("--gamma-right")) tube.gamma_right = gamma_right;
    if (given("--domain")) {
      require_count("--domain", domain, 2, "A,B");
      if (!(domain[0] < domain[1])) {
        throw UsageError("--domain: must be A < B, got " + join(domain));
      }
      tube.domain_lo = domain[0];
      tube.domain_hi = domain[1];
    }
    if (given("--x0")) tube.x0 = x0;
    if (given("--t-end")) tube.t_end = t_end;
    if (given("--particles")) tube.particles = particles;
    try {
      settings.integrator = hvsph::integrator_named(integrator, "--integrator");
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
    try {
      tube.validate();
      settings.validate();
    } catch (const std::invalid_argument& e) {
      throw UsageError(option_message(e.what(), app, case_name));
    }
    if (given("--output")) {
      check_output(output, overwrite);
      check_output(picture_of(output), overwrite);
    }
  } catch (const UsageError& e) {
    std::cerr << "shock_tube: " << e.what() << "\n";
    return 2;
  }

  try {
    const hvsph::ExactRiemann exact = tube.exact();
    const hvsph::ShockTubeResult r = interaction->run(tube, settings);
    if (!output.empty()) {
      write_csv(output, overwrite, r);
      example::write_profile_picture(picture_of(output), example::shock_tube_panels(tube, r),
                                     case_name + ", " + interaction->name + ", " +
                                         std::to_string(r.x.size()) + " particles in [" +
                                         example::number(tube.domain_lo) + ", " +
                                         example::number(tube.domain_hi) + "]",
                                     tube.t_end);
    }
    std::ostringstream s;
    if (json) {
      // Names come from the fixed case/interaction tables, so they need no escaping.
      s << "{\"case\": \"" << case_name << "\", \"interaction\": \"" << interaction->name
        << "\", \"integrator\": \"" << hvsph::to_string(settings.integrator)
        << "\", \"particles\": " << tube.particles << ", \"l1_rho\": " << json_number(r.l1_rho)
        << ", \"l1_u\": " << json_number(r.l1_u) << ", \"l1_p\": " << json_number(r.l1_p)
        << ", \"wall_seconds\": " << json_number(r.wall_seconds) << ", \"steps\": " << r.steps
        << ", \"energy_drift\": " << json_number(r.energy_drift)
        << ", \"p_star_exact\": " << json_number(exact.p_star())
        << ", \"u_star_exact\": " << json_number(exact.u_star()) << "}\n";
    } else {
      const hvsph::ShockTube& t = tube;
      s << "case           " << case_name << "  (left " << number(t.left.rho) << ","
        << number(t.left.u) << "," << number(t.left.p) << " | right " << number(t.right.rho) << ","
        << number(t.right.u) << "," << number(t.right.p) << ", gamma " << number(t.gamma_left)
        << " | " << number(t.gamma_right) << ", x0 " << number(t.x0) << ", domain "
        << number(t.domain_lo) << "," << number(t.domain_hi) << ", t_end " << number(t.t_end)
        << ")\n"
        << "interaction    " << interaction->name << "  (eta " << number(settings.eta) << ", cfl "
        << number(settings.courant) << ", " << hvsph::to_string(settings.integrator) << ")\n"
        << "particles      " << r.x.size() << " in domain at t_end (" << t.particles
        << " at t = 0), " << r.particles_total << " total\n"
        << std::scientific << std::setprecision(6) << "L1 rho         " << r.l1_rho << "\n"
        << "L1 u           " << r.l1_u << "\n"
        << "L1 p           " << r.l1_p << "\n"
        << std::fixed << std::setprecision(3) << "wall time      " << r.wall_seconds << " s\n"
        << "steps          " << r.steps << "\n"
        << std::scientific << "energy drift   " << r.energy_drift
        << "  (|dE|/E of the whole tube)\n"
        << std::defaultfloat << std::setprecision(10) << "exact p*       " << exact.p_star()
        << (exact.vacuum() ? "  (vacuum)" : "") << "\n"
        << "exact u*       " << exact.u_star() << "\n";
      if (!output.empty()) s << "output         " << output << ", " << picture_of(output) << "\n";
    }
    std::cout << s.str();
  } catch (const UsageError& e) {
    std::cerr << "shock_tube: " << e.what() << "\n";
    return 2;
  } catch (const hvsph::SimulationFault& e) {
    std::cerr << "shock_tube: run failed: " << e.what() << "\n";
    std::cerr << "shock_tube: " << write_last_good(e, output, overwrite) << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "shock_tube: run failed: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

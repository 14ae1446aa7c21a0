// 1D shock tube: runs one Riemann problem of two ideal gases with a chosen pair interaction and
// compares it with the exact solution.
//
//   shock_tube --case sod --interaction riemann2 --output sod.csv
//   shock_tube --case seed --particles 1600 --json
//
// A case sets every physical option; options given explicitly override it. Exit status: 0 on
// success, 2 on a bad option (nothing is run or written), 1 when the run itself fails.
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
#include <system_error>
#include <vector>

#include "hvsph/interaction/riemann_contact.hpp"
#include "hvsph/interaction/standard.hpp"
#include "hvsph/scene/shock_tube.hpp"
#include "hvsph/scene/shock_tube_run.hpp"
#include "hvsph/solver.hpp"

namespace {

// ---------------------------------------------------------------------------
// Cases
// ---------------------------------------------------------------------------

struct Case {
  std::string_view name;
  std::string_view description;
  hvsph::GasState left, right;
  double gamma_left, gamma_right;
  double x0, domain_lo, domain_hi, t_end;
  int particles;
};

// LeBlanc: specific internal energies 0.1 | 1e-7 given, p = (γ - 1) ρ e.
constexpr double leblanc_gamma = 5.0 / 3.0;

// Seed cases in mm, µs, g/cm³, GPa, km/s, MJ/kg; Toro's cases dimensionless.
constexpr std::array<Case, 6> cases{{
    {"seed", "seed tube 3 | 1 GPa, gamma 3, on +-12 mm so that every wave stays inside",
     {1.5, 0.0, 3.0}, {1.2, 0.0, 1.0}, 3.0, 3.0, 0.0, -12.0, 12.0, 4.0, 3200},
    {"seed-kbar", "seed tube read as 3e9 | 1e9 dyn/cm^2 = 0.3 | 0.1 GPa, on +-6 mm",
     {1.5, 0.0, 0.3}, {1.2, 0.0, 0.1}, 3.0, 3.0, 0.0, -6.0, 6.0, 4.0, 1600},
    {"sod", "Sod (Toro test 1)", {1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, 1.4, 1.4, 0.5, 0.0, 1.0,
     0.2, 1000},
    {"123", "123 problem, two strong rarefactions (Toro test 2)", {1.0, -2.0, 0.4},
     {1.0, 2.0, 0.4}, 1.4, 1.4, 0.5, 0.0, 1.0, 0.15, 1000},
    {"blast-left", "left half of the blast wave (Toro test 3)", {1.0, 0.0, 1000.0},
     {1.0, 0.0, 0.01}, 1.4, 1.4, 0.5, 0.0, 1.0, 0.012, 1000},
    {"leblanc", "LeBlanc tube, e 0.1 | 1e-7, gamma 5/3", {1.0, 0.0, (leblanc_gamma - 1.0) * 1.0 * 0.1},
     {1e-3, 0.0, (leblanc_gamma - 1.0) * 1e-3 * 1e-7}, leblanc_gamma, leblanc_gamma, 3.0, 0.0, 9.0,
     6.0, 1000},
}};

std::string known_cases() {
  std::string out;
  for (const Case& c : cases) {
    if (!out.empty()) out += ", ";
    out += c.name;
  }
  return out;
}

// ---------------------------------------------------------------------------
// Interactions: the run-time name picks a compile-time type here, at the edge.
// ---------------------------------------------------------------------------

using Runner = hvsph::ShockTubeResult (*)(const hvsph::ShockTube&, const hvsph::SolverSettings&);

template <class Interaction>
hvsph::ShockTubeResult run_with(const hvsph::ShockTube& tube,
                                const hvsph::SolverSettings& settings) {
  return hvsph::simulate_shock_tube<Interaction>(tube, Interaction{}, settings);
}

struct InteractionEntry {
  std::string_view name;
  Runner run;
};

constexpr std::array<InteractionEntry, 3> interactions{{
    {"standard",
     &run_with<hvsph::Standard<hvsph::MonaghanViscosity, hvsph::ArtificialConductivity>>},
    {"riemann", &run_with<hvsph::Riemann>},
    {"riemann2", &run_with<hvsph::Riemann2>},
}};

std::string known_interactions() {
  std::string out;
  for (const InteractionEntry& entry : interactions) {
    if (!out.empty()) out += ", ";
    out += entry.name;
  }
  return out;
}

// ---------------------------------------------------------------------------
// Helpers
// ---------------------------------------------------------------------------

//! A bad option: exit status 2, nothing run or written.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

//! Shortest text that reads back as the same double ("nan"/"inf" as such).
std::string number(double v) {
  std::array<char, 64> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), v);
  return std::string(buffer.data(), result.ptr);
}

std::string join(const std::vector<double>& values) {
  std::string out;
  for (const double v : values) {
    if (!out.empty()) out += ",";
    out += number(v);
  }
  return out;
}

//! JSON value of a double: non-finite values have no JSON number, so they become null.
std::string json_number(double v) { return std::isfinite(v) ? number(v) : "null"; }

void require_finite(const std::string& option, std::string_view what, double v) {
  if (!std::isfinite(v)) {
    throw UsageError(option + ": " + std::string(what) + " must be finite, got " + number(v));
  }
}

void require_positive(const std::string& option, std::string_view what, double v) {
  require_finite(option, what, v);
  if (!(v > 0.0)) {
    throw UsageError(option + ": " + std::string(what) + " must be > 0, got " + number(v));
  }
}

//! A --left/--right value: exactly RHO,U,P with ρ > 0, U finite, p > 0.
hvsph::GasState gas_state(const std::string& option, const std::vector<double>& values) {
  if (values.size() != 3) {
    throw UsageError(option + ": expected 3 comma-separated values RHO,U,P, got " +
                     std::to_string(values.size()) + " (" + join(values) + ")");
  }
  const hvsph::GasState s{values[0], values[1], values[2]};
  require_positive(option, "density", s.rho);
  require_finite(option, "velocity", s.u);
  require_positive(option, "pressure", s.p);
  return s;
}

void require_gamma(const std::string& option, double gamma) {
  require_finite(option, "gamma", gamma);
  if (!(gamma > 1.0)) throw UsageError(option + ": must be > 1, got " + number(gamma));
}

struct Options {
  const Case* preset = nullptr;
  const InteractionEntry* interaction = nullptr;
  hvsph::ShockTube tube;
  hvsph::SolverSettings settings;
  std::string output;
  bool overwrite = false;
  bool json = false;
};

//! Refuses an --output that cannot be written or would replace a file without --overwrite.
void check_output(const std::string& output, bool overwrite) {
  namespace fs = std::filesystem;
  if (output.empty()) throw UsageError("--output: must not be empty");
  const fs::path path(output);
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (fs::exists(status)) {
    if (fs::is_directory(status)) {
      throw UsageError("--output: '" + output + "' is a directory");
    }
    if (!overwrite) {
      throw UsageError("--output: file '" + output +
                       "' already exists (pass --overwrite to replace it)");
    }
  }
  const fs::path parent = path.parent_path();
  if (!parent.empty() && !fs::is_directory(parent, ec)) {
    throw UsageError("--output: directory '" + parent.string() + "' of '" + output +
                     "' does not exist");
  }
}

void write_csv(const std::string& output, bool overwrite, const hvsph::ShockTubeResult& r) {
  // Checked again now that the run is over, in case the file appeared meanwhile.
  check_output(output, overwrite);
  std::ofstream out(output, std::ios::trunc);
  if (!out) throw std::runtime_error("--output: cannot open '" + output + "' for writing");
  out << "x,rho,u,p,e,rho_exact,u_exact,p_exact\n";
  for (std::size_t i = 0; i < r.x.size(); ++i) {
    out << number(r.x[i]) << ',' << number(r.rho[i]) << ',' << number(r.u[i]) << ','
        << number(r.p[i]) << ',' << number(r.e[i]) << ',' << number(r.rho_exact[i]) << ','
        << number(r.u_exact[i]) << ',' << number(r.p_exact[i]) << '\n';
  }
  out.close();
  if (!out) throw std::runtime_error("--output: writing '" + output + "' failed");
}

void print_text(const Options& o, const hvsph::ExactRiemann& exact,
                const hvsph::ShockTubeResult& r) {
  const hvsph::ShockTube& t = o.tube;
  std::ostringstream s;
  s << std::setprecision(6);
  s << "case           " << o.preset->name << "  (left " << number(t.left.rho) << ","
    << number(t.left.u) << "," << number(t.left.p) << " | right " << number(t.right.rho) << ","
    << number(t.right.u) << "," << number(t.right.p) << ", gamma " << number(t.gamma_left)
    << " | " << number(t.gamma_right) << ", x0 " << number(t.x0) << ", domain "
    << number(t.domain_lo) << "," << number(t.domain_hi) << ", t_end " << number(t.t_end)
    << ")\n";
  s << "interaction    " << o.interaction->name << "  (eta " << number(o.settings.eta)
    << ", cfl " << number(o.settings.courant) << ")\n";
  s << "particles      " << r.x.size() << " in domain at t_end (" << t.particles
    << " at t = 0), " << r.particles_total << " total\n";
  s << std::scientific;
  s << "L1 rho         " << r.l1_rho << "\n";
  s << "L1 u           " << r.l1_u << "\n";
  s << "L1 p           " << r.l1_p << "\n";
  s << std::defaultfloat;
  s << "wall time      " << std::fixed << std::setprecision(3) << r.wall_seconds << " s\n";
  s << std::defaultfloat << std::setprecision(6);
  s << "steps          " << r.steps << "\n";
  s << "energy drift   " << std::scientific << std::setprecision(3) << r.energy_drift
    << "  (|dE|/E of the whole tube)\n";
  s << std::defaultfloat << std::setprecision(10);
  s << "exact p*       " << exact.p_star() << (exact.vacuum() ? "  (vacuum)" : "") << "\n";
  s << "exact u*       " << exact.u_star() << "\n";
  if (!o.output.empty()) s << "output         " << o.output << "\n";
  std::cout << s.str();
}

void print_json(const Options& o, const hvsph::ExactRiemann& exact,
                const hvsph::ShockTubeResult& r) {
  // Names come from the fixed case/interaction tables, so they need no escaping.
  std::cout << "{\"case\": \"" << o.preset->name << "\", \"interaction\": \""
            << o.interaction->name << "\", \"particles\": " << o.tube.particles
            << ", \"l1_rho\": " << json_number(r.l1_rho) << ", \"l1_u\": " << json_number(r.l1_u)
            << ", \"l1_p\": " << json_number(r.l1_p)
            << ", \"wall_seconds\": " << json_number(r.wall_seconds) << ", \"steps\": " << r.steps
            << ", \"energy_drift\": " << json_number(r.energy_drift)
            << ", \"p_star_exact\": " << json_number(exact.p_star())
            << ", \"u_star_exact\": " << json_number(exact.u_star()) << "}\n";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "1D shock tube of two ideal gases, compared with the exact Riemann solution.\n"
      "A --case sets every physical option; options given explicitly override it."};

  std::string case_name = "sod";
  std::string interaction_name = "riemann";
  std::vector<double> left_values, right_values, domain_values;
  double gamma = 0.0, gamma_left = 0.0, gamma_right = 0.0, x0 = 0.0, t_end = 0.0;
  int particles = 0;
  Options o;
  o.settings = hvsph::ShockTube::recommended_settings();
  double eta = o.settings.eta;
  double cfl = hvsph::SolverSettings{}.courant;

  app.add_option("--case", case_name, "Preset: " + known_cases())->capture_default_str();
  CLI::Option* left_opt = app.add_option("--left", left_values, "Left state RHO,U,P")
                              ->delimiter(',')
                              ->expected(1)->allow_extra_args(false)
                              ->type_name("RHO,U,P");
  CLI::Option* right_opt = app.add_option("--right", right_values, "Right state RHO,U,P")
                               ->delimiter(',')
                               ->expected(1)->allow_extra_args(false)
                               ->type_name("RHO,U,P");
  CLI::Option* gamma_opt =
      app.add_option("--gamma", gamma, "Ratio of specific heats of both gases")->type_name("G");
  CLI::Option* gamma_left_opt =
      app.add_option("--gamma-left", gamma_left, "Gamma of the left gas (overrides --gamma)")
          ->type_name("G");
  CLI::Option* gamma_right_opt =
      app.add_option("--gamma-right", gamma_right, "Gamma of the right gas (overrides --gamma)")
          ->type_name("G");
  CLI::Option* x0_opt =
      app.add_option("--x0", x0, "Initial discontinuity, inside --domain")->type_name("X");
  CLI::Option* domain_opt = app.add_option("--domain", domain_values, "Analysed region A,B")
                                ->delimiter(',')
                                ->expected(1)->allow_extra_args(false)
                                ->type_name("A,B");
  CLI::Option* t_end_opt = app.add_option("--t-end", t_end, "End time")->type_name("T");
  CLI::Option* particles_opt =
      app.add_option("--particles", particles, "Equal-mass particles inside --domain at t = 0")
          ->type_name("N");
  app.add_option("--interaction", interaction_name,
                 "Pair interaction: " + known_interactions() + " (riemann2 = reconstructed)")
      ->capture_default_str();
  app.add_option("--output", o.output,
                 "CSV of the particles in the domain: x,rho,u,p,e,rho_exact,u_exact,p_exact")
      ->type_name("FILE.csv");
  app.add_flag("--overwrite", o.overwrite, "Allow replacing an existing --output file");
  app.add_option("--eta", eta, "Smoothing rule h = ETA (m/rho)")
      ->type_name("ETA")
      ->capture_default_str();
  app.add_option("--cfl", cfl, "Courant number")->type_name("C")->capture_default_str();
  app.add_flag("--json", o.json, "Print the results as one JSON object");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints help (code 0) or the error to stderr
    return code == 0 ? 0 : 2;
  }

  try {
    // ---- every option is validated before any work starts ----
    for (const Case& c : cases) {
      if (c.name == case_name) o.preset = &c;
    }
    if (o.preset == nullptr) {
      throw UsageError("--case: unknown case '" + case_name + "' (known: " + known_cases() + ")");
    }
    for (const InteractionEntry& entry : interactions) {
      if (entry.name == interaction_name) o.interaction = &entry;
    }
    if (o.interaction == nullptr) {
      throw UsageError("--interaction: unknown interaction '" + interaction_name +
                       "' (known: " + known_interactions() + ")");
    }

    const Case& c = *o.preset;
    hvsph::ShockTube& t = o.tube;
    t.left = *left_opt ? gas_state("--left", left_values) : c.left;
    t.right = *right_opt ? gas_state("--right", right_values) : c.right;
    t.gamma_left = c.gamma_left;
    t.gamma_right = c.gamma_right;
    if (*gamma_opt) {
      require_gamma("--gamma", gamma);
      t.gamma_left = t.gamma_right = gamma;
    }
    if (*gamma_left_opt) {
      require_gamma("--gamma-left", gamma_left);
      t.gamma_left = gamma_left;
    }
    if (*gamma_right_opt) {
      require_gamma("--gamma-right", gamma_right);
      t.gamma_right = gamma_right;
    }
    t.domain_lo = c.domain_lo;
    t.domain_hi = c.domain_hi;
    if (*domain_opt) {
      if (domain_values.size() != 2) {
        throw UsageError("--domain: expected 2 comma-separated values A,B, got " +
                         std::to_string(domain_values.size()) + " (" + join(domain_values) + ")");
      }
      require_finite("--domain", "A", domain_values[0]);
      require_finite("--domain", "B", domain_values[1]);
      if (!(domain_values[0] < domain_values[1])) {
        throw UsageError("--domain: must be A < B, got " + join(domain_values));
      }
      t.domain_lo = domain_values[0];
      t.domain_hi = domain_values[1];
    }
    t.x0 = *x0_opt ? x0 : c.x0;
    if (!(t.x0 > t.domain_lo && t.x0 < t.domain_hi)) {
      const std::string from = *x0_opt ? "" : " (from --case " + std::string(c.name) + ")";
      throw UsageError("--x0: must lie inside the domain (" + number(t.domain_lo) + ", " +
                       number(t.domain_hi) + "), got " + number(t.x0) + from);
    }
    t.t_end = c.t_end;
    if (*t_end_opt) {
      require_positive("--t-end", "end time", t_end);
      t.t_end = t_end;
    }
    t.particles = c.particles;
    if (*particles_opt) {
      if (particles < 20) {
        throw UsageError("--particles: must be >= 20, got " + std::to_string(particles));
      }
      t.particles = particles;
    }
    require_positive("--eta", "eta", eta);
    require_positive("--cfl", "Courant number", cfl);
    o.settings.eta = eta;
    o.settings.courant = cfl;
    if (app.count("--output") > 0) check_output(o.output, o.overwrite);

    // The library's own checks, as a net under the ones above.
    try {
      t.validate();
      o.settings.validate();
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
  } catch (const UsageError& e) {
    std::cerr << "shock_tube: " << e.what() << "\n";
    return 2;
  }

  try {
    const hvsph::ExactRiemann exact = o.tube.exact();
    const hvsph::ShockTubeResult result = o.interaction->run(o.tube, o.settings);
    if (!o.output.empty()) write_csv(o.output, o.overwrite, result);
    if (o.json) {
      print_json(o, exact, result);
    } else {
      print_text(o, exact, result);
    }
  } catch (const UsageError& e) {
    std::cerr << "shock_tube: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "shock_tube: run failed: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

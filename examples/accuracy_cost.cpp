// Accuracy versus cost of the interactions and integrators on the shock tubes: runs each case
// for N = 100, 200, ... up to --max-particles with every interaction, each with SSP-RK2 (named
// by the interaction alone) and with the leapfrog ("<interaction>+leapfrog"), and writes
// docs/accuracy-cost.md (table, convergence orders, cheapest scheme per error level) and
// docs/accuracy-cost.dat with docs/accuracy-cost.gp, the gnuplot script that draws the plot.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <hvsph/hvsph.hpp>
#include <hvsph/scene/shock_tube_run.hpp>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct Row {
  std::string tube, scheme;
  int n;
  hvsph::ShockTubeResult r;
};

constexpr const char* leapfrog_suffix = "+leapfrog";

// One run of "<interaction>" (SSP-RK2) or "<interaction>+leapfrog"; runs shorter than a second
// are repeated (up to 5 times) and the fastest is kept.
Row run_scheme(const std::string& case_name, const std::string& scheme, int n) {
  hvsph::ShockTube tube = hvsph::shock_tube_case(case_name).tube;
  tube.particles = n;
  hvsph::SolverSettings settings = hvsph::ShockTube::recommended_settings();
  std::string interaction = scheme;
  if (scheme.ends_with(leapfrog_suffix)) {
    interaction.resize(scheme.size() - std::string(leapfrog_suffix).size());
    settings.integrator = hvsph::Integrator::leapfrog;
  }
  const auto once = [&] { return hvsph::shock_tube_scheme(interaction).run(tube, settings); };
  Row row{case_name, scheme, n, once()};
  for (int repeat = 1; repeat < 5 && row.r.wall_seconds < 1.0; ++repeat) {
    row.r.wall_seconds = std::min(row.r.wall_seconds, once().wall_seconds);
  }
  return row;
}

// Least-squares slope of log L1 against log N over 400 ≤ N ≤ 3200 (the acceptance range), of
// the total L1(ρ) or of one part of it.
double order(const std::vector<Row>& rows,
             double hvsph::ShockTubeResult::*part = &hvsph::ShockTubeResult::l1_rho) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int k = 0;
  for (const Row& row : rows) {
    if (row.n < 400 || row.n > 3200) continue;
    const double x = std::log(row.n), y = std::log(row.r.*part);
    sx += x, sy += y, sxx += x * x, sxy += x * y, ++k;
  }
  return k < 2 ? NAN : -(k * sxy - sx * sy) / (k * sxx - sx * sx);
}

// Wall time at which a scheme reaches L1(ρ) = target, interpolated log-log; NaN if never.
double time_for_error(const std::vector<Row>& rows, double target) {
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const double e0 = rows[i - 1].r.l1_rho, e1 = rows[i].r.l1_rho;
    if (e0 >= target && e1 <= target) {
      const double f = std::log(target / e0) / std::log(e1 / e0);
      return std::exp(std::log(rows[i - 1].r.wall_seconds) +
                      f * std::log(rows[i].r.wall_seconds / rows[i - 1].r.wall_seconds));
    }
  }
  return NAN;
}

// Mean density over the middle half of the shocked plateau (between the exact contact and the
// right shock) from the continuity equation, and the density the particle spacing implies there.
struct Plateau {
  double from_continuity, from_spacing, exact;
};
Plateau right_plateau(const Row& row) {
  const hvsph::ShockTube tube = [&] {
    hvsph::ShockTube t = hvsph::shock_tube_case(row.tube).tube;
    t.particles = row.n;
    return t;
  }();
  const hvsph::ExactRiemann exact = tube.exact();
  const double contact = tube.x0 + exact.waves().contact * tube.t_end;
  const double shock = tube.x0 + exact.waves().right_head * tube.t_end;
  const double lo = contact + 0.25 * (shock - contact), hi = contact + 0.75 * (shock - contact);
  double sum = 0.0, first = 0.0, last = 0.0;
  int count = 0;
  for (std::size_t k = 0; k < row.r.x.size(); ++k) {
    if (row.r.x[k] < lo || row.r.x[k] > hi) continue;
    if (count == 0) first = row.r.x[k];
    last = row.r.x[k];
    sum += row.r.rho[k];
    ++count;
  }
  return {sum / count, tube.particle_mass() * (count - 1) / (last - first), exact.rho_star_right()};
}

// "Below the coarsest error level, X is the cheapest at k of n levels (by a-b× over the next)".
std::string summarise(const std::vector<std::pair<std::string, double>>& levels) {
  std::map<std::string, std::vector<double>> wins;
  for (const auto& [scheme, factor] : levels) wins[scheme].push_back(factor);
  std::string out = "In short, below the coarsest level (where all schemes cost the same):";
  char line[200];
  for (const auto& [scheme, factors] : wins) {
    std::snprintf(line, sizeof line, " %s is the cheapest at %zu of %zu levels (by %.1f-%.1f×);",
                  scheme.c_str(), factors.size(), levels.size(),
                  *std::min_element(factors.begin(), factors.end()),
                  *std::max_element(factors.begin(), factors.end()));
    out += line;
  }
  out.back() = '.';
  return out + "\n\n";
}

using RowTable = std::map<std::string, std::map<std::string, std::vector<Row>>>;

const Row& row_at(const std::vector<Row>& rows, int n) {
  for (const Row& row : rows) {
    if (row.n == n) return row;
  }
  return rows.back();
}

// The paragraphs on the shocked plateau's offset, with the figures of this run.
std::string explain_plateaus(const RowTable& rows) {
  using R = hvsph::ShockTubeResult;
  std::string out;
  char line[1600];
  if (rows.count("sod")) {
    const auto& sod = rows.at("sod");
    const Plateau p = right_plateau(row_at(sod.at("riemann"), 1600));
    std::snprintf(
        line, sizeof line,
        "- **`riemann` on Sod: the right wave converges slowest** (order %.2f of its part, "
        "%.3f in all). The seed's continuity equation (11) uses U*, which carries the term "
        "−(p_j − p_i)/(Z_i + Z_j): a diffusion of density that does not move particles. Behind "
        "the strong start-up of Sod it leaves the continuity density below the density the "
        "particle spacing implies (N = 1600, middle of the shocked plateau: %.4f against "
        "%.4f; exact %.4f), and the whole plateau keeps that offset. `riemann-kc` (continuity "
        "by the seed's own eq. 4, momentum and energy unchanged) removes most of it: order "
        "%.2f on that wave and %.2f in all.\n",
        order(sod.at("riemann"), &R::l1_rho_right_wave), order(sod.at("riemann")),
        p.from_continuity, p.from_spacing, p.exact,
        order(sod.at("riemann-kc"), &R::l1_rho_right_wave), order(sod.at("riemann-kc")));
    out += line;
  }
  if (rows.count("seed-kbar")) {
    const auto& seed = rows.at("seed-kbar");
    const Plateau p = right_plateau(row_at(seed.at("riemann2"), 1600));
    std::snprintf(
        line, sizeof line,
        "- **`riemann2` on the seed tube: order %.2f of L1(ρ), %.2f of the right wave's part.** "
        "The reconstructed scheme also uses continuity by U*, and the shocked plateau sits off "
        "the exact density (N = 1600: %.5f against %.5f, from the spacing %.5f), a constant "
        "offset that resolution does not remove. With kinematic continuity (`riemann2-kc`, "
        "plateau %.5f) this tube converges at order %.2f, but Sod then converges at %.2f "
        "instead of %.2f (its right wave, order %.2f, stalls instead), so `riemann2` keeps the "
        "seed's continuity. Neither form is consistent with the particle spacing across a "
        "shock; summation density is (the `-sum` schemes above, issue 18).\n",
        order(seed.at("riemann2")), order(seed.at("riemann2"), &R::l1_rho_right_wave),
        p.from_continuity, p.exact, p.from_spacing,
        right_plateau(row_at(seed.at("riemann2-kc"), 1600)).from_continuity,
        order(seed.at("riemann2-kc")),
        rows.count("sod") ? order(rows.at("sod").at("riemann2-kc")) : NAN,
        rows.count("sod") ? order(rows.at("sod").at("riemann2")) : NAN,
        rows.count("sod") ? order(rows.at("sod").at("riemann2-kc"), &R::l1_rho_right_wave) : NAN);
    out += line;
  }
  return out;
}

//! docs/accuracy-cost.gp: the plot of the data file, one panel per (case, integrator), one line
//! per interaction (the data's index blocks: per case, the interactions with SSP-RK2, then with
//! the leapfrog).
void write_plot_script(std::ostream& gp, const std::filesystem::path& dat,
                       const std::filesystem::path& png, const std::vector<std::string>& cases,
                       const std::vector<std::string>& interactions) {
  gp << "# Written by examples/accuracy_cost with " << dat.filename().string()
     << "; from the repository root:\n#   gnuplot "
     << (dat.parent_path() / "accuracy-cost.gp").string() << "\nset terminal pngcairo size 1400,"
     << 460 * 2 << " font \",10\"\n"
     << "set output \"" << png.string() << "\"\n"
     << "set multiplot layout 2," << cases.size() << "\n"
     << "set logscale xy\nset format y \"10^{%L}\"\nset grid\nset key outside right\n"
     << "set xlabel \"wall time per run (s, one thread)\"\nset ylabel \"L1(rho)\"\n"
     << "names = \"";
  for (const std::string& i : interactions) gp << i << (&i == &interactions.back() ? "" : " ");
  gp << "\"\n";
  const std::size_t n = interactions.size();
  const char* const integrators[] = {"SSP-RK2", "leapfrog"};  // the two halves of each case
  for (std::size_t half = 0; half < 2; ++half) {
    for (std::size_t c = 0; c < cases.size(); ++c) {
      const std::size_t first = (2 * c + half) * n;
      gp << "set title \"" << cases[c] << ", " << integrators[half]
         << ", N = 100 ... (doubling)\"\n"
         << "plot for [k=0:" << n - 1 << "] \"" << dat.string() << "\" index " << first
         << "+k using 4:6 with linespoints lw 2 pt 7 lc k+1 dt 1+k/8 title word(names, k+1)\n";
    }
  }
  gp << "unset multiplot\n";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"hvsph accuracy versus cost on the shock tubes"};
  int max_particles = 3200;  // the convergence orders are fitted over 400 ≤ N ≤ 3200
  std::string out_dir = "docs";
  std::vector<std::string> cases{"sod", "seed-kbar"};
  bool overwrite = false;
  app.add_option("--max-particles", max_particles, "largest N (doubling from 100)")
      ->check(CLI::Range(100, 1 << 20));
  app.add_option("--output-dir", out_dir, "where accuracy-cost.md and .dat go");
  app.add_option("--cases", cases, "shock-tube cases")->delimiter(',');
  app.add_flag("--overwrite", overwrite, "replace existing output files");
  try {
    app.parse(argc, argv);
    for (const std::string& c : cases) hvsph::shock_tube_case(c);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "--cases: " << e.what() << "\n";
    return 2;
  }
  const std::filesystem::path md = std::filesystem::path(out_dir) / "accuracy-cost.md";
  const std::filesystem::path dat = std::filesystem::path(out_dir) / "accuracy-cost.dat";
  const std::filesystem::path gp = std::filesystem::path(out_dir) / "accuracy-cost.gp";
  for (const auto& f : {md, dat, gp}) {
    if (std::filesystem::exists(f) && !overwrite) {
      std::cerr << "--output-dir: " << f.string() << " exists; pass --overwrite to replace it\n";
      return 2;
    }
  }
  std::error_code made;
  std::filesystem::create_directories(out_dir, made);
  if (made) {
    std::cerr << "--output-dir: cannot create " << out_dir << ": " << made.message() << "\n";
    return 2;
  }
  std::vector<std::string> interactions;  // each with SSP-RK2, then each with the leapfrog
  for (const hvsph::ShockTubeScheme& s : hvsph::shock_tube_schemes()) {
    interactions.push_back(s.name);
  }
  std::vector<std::string> schemes = interactions;
  for (const std::string& i : interactions) schemes.push_back(i + leapfrog_suffix);
  std::string cheapest;  // one line per (case, error level) with two or more schemes reaching it
  std::vector<std::pair<std::string, double>> cheapest_levels;  // below the coarsest level
  RowTable rows;
  for (const std::string& c : cases) {
    for (const std::string& s : schemes) {
      for (int n = 100; n <= max_particles; n *= 2) {
        Row row = run_scheme(c, s, n);
        std::fprintf(stderr, "%-10s %-9s N %5d  L1 rho %.3e u %.3e p %.3e  %6zu steps %8.2f s\n",
                     c.c_str(), s.c_str(), n, row.r.l1_rho, row.r.l1_u, row.r.l1_p, row.r.steps,
                     row.r.wall_seconds);
        rows[c][s].push_back(row);
      }
    }
  }

  std::ofstream data(dat);
  std::ofstream doc(md);
  std::ofstream plot(gp);
  if (!data || !doc || !plot) {
    std::cerr << "--output-dir: cannot write into " << out_dir << "\n";
    return 1;
  }
  data << "# case scheme N wall_s steps l1_rho l1_u l1_p energy_drift\n";
  for (const std::string& c : cases) {
    for (const std::string& s : schemes) {
      for (const Row& row : rows[c][s]) {
        data << c << ' ' << s << ' ' << row.n << ' ' << row.r.wall_seconds << ' ' << row.r.steps
             << ' ' << row.r.l1_rho << ' ' << row.r.l1_u << ' ' << row.r.l1_p << ' '
             << row.r.energy_drift << '\n';
      }
      data << "\n\n";  // gnuplot index blocks: one per (case, scheme)
    }
  }

  write_plot_script(plot, dat, std::filesystem::path(out_dir) / "accuracy-cost.png", cases,
                    interactions);
  doc << "# Accuracy versus cost: the shock tubes\n\n"
      << "Generated by `build/release/examples/accuracy_cost --output-dir docs --overwrite` "
         "(then `gnuplot docs/accuracy-cost.gp` for the plot). Every run: equal-mass particles "
         "in the domain, h = 1.45 (m/ρ), Courant 0.3, SSP-RK2 (two rate evaluations a step; "
         "the scheme named by its interaction) or the leapfrog (one a step; "
         "`<interaction>+leapfrog`; `Integrator` in solver.hpp), the pressure ramp of "
         "`ShockTube::pressure_ramp` (0.75 coarse spacings), L1 = ∫|q − q_exact| dx / (B − A). "
         "Wall time: the fastest of up to five runs (runs under a second are repeated), "
         "with the OpenMP threads given by OMP_NUM_THREADS (the figures below: 1).\n\n"
      << "The impact half (the plate impact and Piekutowski's debris clouds, in RZ and 3D): "
         "[accuracy-cost-impact.md](accuracy-cost-impact.md).\n\n"
      << "![L1(rho) against wall time](accuracy-cost.png)\n\n";
  for (const std::string& c : cases) {
    doc << "## " << c << ": " << hvsph::shock_tube_case(c).description << "\n\n"
        << "L1 ρ is split into the parts that lie at the left wave, the contact and the right "
           "wave (boundaries halfway between the exact contact and the inner edge of each "
           "wave).\n\n"
        << "| scheme | N | wall s | steps | L1 ρ | left wave | contact | right wave | L1 u | "
           "L1 p | energy drift |\n"
        << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    char line[256];
    for (const std::string& s : schemes) {
      for (const Row& row : rows[c][s]) {
        std::snprintf(line, sizeof line,
                      "| %s | %d | %.3f | %zu | %.3e | %.2e | %.2e | %.2e | %.3e | %.3e | %.1e |\n",
                      s.c_str(), row.n, row.r.wall_seconds, row.r.steps, row.r.l1_rho,
                      row.r.l1_rho_left_wave, row.r.l1_rho_contact, row.r.l1_rho_right_wave,
                      row.r.l1_u, row.r.l1_p, row.r.energy_drift);
        doc << line;
      }
    }
    doc << "\nMeasured convergence order of L1(ρ) (least squares over 400 ≤ N ≤ 3200), "
           "against the goal N^-0.5 (riemann2: N^-0.7), and of each part:\n\n"
        << "| scheme | order | goal | left wave | contact | right wave |\n"
        << "|---|---:|---|---:|---:|---:|\n";
    using R = hvsph::ShockTubeResult;
    for (const std::string& s : schemes) {
      const double goal = s.starts_with("riemann2") ? 0.7 : 0.5;
      const double total = order(rows[c][s]);
      std::snprintf(line, sizeof line, "| %s | %.3f | %s | %.2f | %.2f | %.2f |\n", s.c_str(),
                    total, total >= goal ? "met" : "missed",
                    order(rows[c][s], &R::l1_rho_left_wave), order(rows[c][s], &R::l1_rho_contact),
                    order(rows[c][s], &R::l1_rho_right_wave));
      doc << line;
    }
    doc << "\n\nWall time to reach a given L1(ρ) (log-log interpolation; — where the scheme "
           "does not reach it within the sizes run):\n\n| L1 ρ |";
    for (const std::string& s : schemes) doc << ' ' << s << " s |";
    doc << " cheapest | factor over the next |\n|---:|";
    for (std::size_t k = 0; k < schemes.size() + 2; ++k) doc << "---:|";
    doc << '\n';
    const double worst = rows[c]["riemann"].front().r.l1_rho;
    for (double target = worst; target > rows[c]["riemann2"].back().r.l1_rho * 0.999; target /= 2) {
      std::snprintf(line, sizeof line, "| %.2e |", target);
      doc << line;
      std::vector<std::pair<double, std::string>> times;
      for (const std::string& s : schemes) {
        const double t = time_for_error(rows[c][s], target);
        if (std::isnan(t)) {
          doc << " — |";
        } else {
          std::snprintf(line, sizeof line, " %.3f |", t);
          doc << line;
          times.emplace_back(t, s);
        }
      }
      std::sort(times.begin(), times.end());
      if (times.size() >= 2 && target < worst) {
        cheapest_levels.push_back({times[0].second, times[1].first / times[0].first});
      }
      if (times.size() >= 2) {
        std::snprintf(line, sizeof line,
                      "- %s, L1(ρ) = %.1e: **%s** is cheapest, %.1f× faster than %s.\n", c.c_str(),
                      target, times[0].second.c_str(), times[1].first / times[0].first,
                      times[1].second.c_str());
        cheapest += line;
      }
      if (times.empty()) {
        doc << " — | — |\n";
      } else if (times.size() == 1) {
        doc << ' ' << times[0].second << " | only one |\n";
      } else {
        std::snprintf(line, sizeof line, " %s | %.1f× |\n", times[0].second.c_str(),
                      times[1].first / times[0].first);
        doc << line;
      }
    }
    doc << '\n';
  }
  doc << "## The answer in words\n\n"
         "For a given error, the cheapest scheme (from the tables above; wall time on one "
         "thread):\n\n"
      << cheapest << "\n"
      << summarise(cheapest_levels)
      << "One step of `riemann2` costs about 1.5× a step of the others (the gradient pass), "
         "so where it is cheapest it wins on accuracy alone. A leapfrog step costs about half "
         "an SSP-RK2 step (one evaluation instead of two); at the same Courant number its time "
         "error is larger, which the shocks' own error hides where the two give the same L1.\n\n"
         "## Where the error sits, and why a scheme falls short\n\n"
         "- **The contact holds the largest part of L1(ρ) for every scheme.** In a Lagrangian "
         "scheme the contact does not diffuse; its error is the start-up error of the initial "
         "jump (the particles that were within a few h of x0 at t = 0 keep a wrong entropy), "
         "which shrinks with h, so the contact part converges at order 0.5-0.9.\n"
      << explain_plateaus(rows);
  doc << "- **The rarefaction** (left wave) converges at order 0.7-1 for every scheme; the "
         "first-order schemes round its tail over about 60 particles.\n";
  std::cerr << "wrote " << md.string() << ", " << dat.string() << " and " << gp.string() << "\n";
  return 0;
}

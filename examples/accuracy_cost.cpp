// Accuracy versus cost of the three interactions on the shock tubes: runs each case for
// N = 100, 200, ... up to --max-particles with every interaction and writes
// docs/accuracy-cost.md (table, convergence orders, cheapest scheme per error level) and
// docs/accuracy-cost.dat (the data behind docs/accuracy-cost.gp, which draws the plot).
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

// One run; runs shorter than a second are repeated (up to 5 times) and the fastest is kept.
template <class Interaction>
Row run(const std::string& case_name, const std::string& scheme, int n) {
  hvsph::ShockTube tube = hvsph::shock_tube_case(case_name).tube;
  tube.particles = n;
  const auto once = [&] {
    return hvsph::simulate_shock_tube<Interaction>(tube, Interaction{},
                                                   hvsph::ShockTube::recommended_settings());
  };
  Row row{case_name, scheme, n, once()};
  for (int repeat = 1; repeat < 5 && row.r.wall_seconds < 1.0; ++repeat) {
    row.r.wall_seconds = std::min(row.r.wall_seconds, once().wall_seconds);
  }
  return row;
}

Row run_scheme(const std::string& case_name, const std::string& scheme, int n) {
  if (scheme == "standard") return run<hvsph::Standard<>>(case_name, scheme, n);
  if (scheme == "riemann") return run<hvsph::Riemann>(case_name, scheme, n);
  return run<hvsph::Riemann2>(case_name, scheme, n);
}

// Least-squares slope of log L1 against log N over 400 ≤ N ≤ 3200 (the acceptance range).
double order(const std::vector<Row>& rows) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int k = 0;
  for (const Row& row : rows) {
    if (row.n < 400 || row.n > 3200) continue;
    const double x = std::log(row.n), y = std::log(row.r.l1_rho);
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

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"hvsph accuracy versus cost on the shock tubes"};
  int max_particles = 6400;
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
  for (const auto& f : {md, dat}) {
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
  const std::vector<std::string> schemes{"standard", "riemann", "riemann2"};
  std::map<std::string, std::map<std::string, std::vector<Row>>> rows;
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
  if (!data || !doc) {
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

  doc << "# Accuracy versus cost: the shock tubes\n\n"
      << "Generated by `build/release/examples/accuracy_cost --output-dir docs --overwrite` "
         "(then `gnuplot docs/accuracy-cost.gp` for the plot). Every run: equal-mass particles "
         "in the domain, h = 1.45 (m/ρ), Courant 0.3, SSP-RK2, the pressure ramp of "
         "`ShockTube::pressure_ramp` (0.75 coarse spacings), L1 = ∫|q − q_exact| dx / (B − A). "
         "Wall time: the fastest of up to five runs (runs under a second are repeated), "
         "with the OpenMP threads given by OMP_NUM_THREADS (the figures below: 1).\n\n"
      << "![L1(rho) against wall time](accuracy-cost.png)\n\n";
  for (const std::string& c : cases) {
    doc << "## " << c << ": " << hvsph::shock_tube_case(c).description << "\n\n"
        << "| scheme | N | wall s | steps | L1 ρ | L1 u | L1 p | energy drift |\n"
        << "|---|---:|---:|---:|---:|---:|---:|---:|\n";
    char line[256];
    for (const std::string& s : schemes) {
      for (const Row& row : rows[c][s]) {
        std::snprintf(line, sizeof line, "| %s | %d | %.3f | %zu | %.3e | %.3e | %.3e | %.1e |\n",
                      s.c_str(), row.n, row.r.wall_seconds, row.r.steps, row.r.l1_rho,
                      row.r.l1_u, row.r.l1_p, row.r.energy_drift);
        doc << line;
      }
    }
    doc << "\nMeasured convergence order of L1(ρ), least squares over 400 ≤ N ≤ 3200:";
    for (const std::string& s : schemes) {
      std::snprintf(line, sizeof line, " %s %.2f;", s.c_str(), order(rows[c][s]));
      doc << line;
    }
    doc << "\n\nWall time to reach a given L1(ρ) (log-log interpolation; — where the scheme "
           "does not reach it within the sizes run):\n\n| L1 ρ |";
    for (const std::string& s : schemes) doc << ' ' << s << " s |";
    doc << " cheapest | factor over the next |\n|---:|";
    for (std::size_t k = 0; k < schemes.size() + 2; ++k) doc << "---:|";
    doc << '\n';
    const double worst = rows[c]["riemann"].front().r.l1_rho;
    for (double target = worst; target > rows[c]["riemann2"].back().r.l1_rho * 0.999;
         target /= 2) {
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
  std::cerr << "wrote " << md.string() << " and " << dat.string() << "\n";
  return 0;
}

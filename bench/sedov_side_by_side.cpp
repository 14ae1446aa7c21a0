// The hvsph half of bench/sphexa-side-by-side.sh (issue 21, item 5): SPH-EXA's 3D Sedov test on
// its own lattice (its `--init sedov -n 50`: 50³ particles cell-centred on [-0.5, 0.5]³, ρ0 = 1,
// γ = 5/3, e = 1e-8 + E exp(-|x|²/w²)/Σ with E = 1 and w = 0.1), the set-up of the skipped
// measurement case "noh sedov 3D on SPH-EXA's lattice" (tests/test_stability_noh_sedov.cpp,
// η = 1.42: about 95 neighbours within 2h on the lattice, as SPH-EXA's 100-neighbour target).
//
//   sedov_side_by_side run [--interaction NAME] [--integrator NAME] [--end-time T]
//     runs hvsph to T (default 0.07) on the threads OpenMP gives it and prints one line of
//     key=value pairs: the time of the stepping loop alone (the set-up and the measurement
//     outside it), the steps, particle·steps/s, neighbours per particle and the measurement.
//   sedov_side_by_side measure FILE --time T
//     reads SPH-EXA's ASCII dump of the fields x,y,z,vx,vy,vz,rho,u,m (columns in that order, as
//     its `--ascii -f x,y,z,vx,vy,vz,rho,u,m` writes them) at time T and prints the same
//     measurement, so both codes are measured by one definition.
//
// The measurement is hvsph::measure_sedov (hvsph/analysis/blast_profile.hpp) with bins of Δ/4:
// the median density in radial bins, its peak and the bin's centre, and the shock radius where
// the profile falls half-way from its peak to ρ0 beyond it; against the exact Sedov (1959)
// radius R = ξ0 (E t²/ρ0)^(1/5), ξ0 = 1.15167 for γ = 5/3, and the strong-shock density
// ρ0 (γ + 1)/(γ - 1) = 4 (hvsph/scene/sedov.hpp).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <hvsph/analysis/blast_profile.hpp>
#include <hvsph/dimension/cartesian.hpp>
#include <hvsph/eos/ideal_gas.hpp>
#include <hvsph/integrator/integrator.hpp>
#include <hvsph/interaction/named.hpp>
#include <hvsph/kernel/cubic_bspline.hpp>
#include <hvsph/scene/sedov.hpp>
#include <hvsph/solver.hpp>

namespace {

using hvsph::Space;

//! The interactions this program compiles (the two of docs/validation.md's SPH-EXA row that
//! bracket its cost: standard SPH and the Riemann scheme with summation density).
using SideBySideInteractions = hvsph::InteractionList<hvsph::Standard<>, hvsph::RiemannSum>;

//! The measurement's key=value pairs (see the file comment).
std::string measured(const hvsph::SedovBlast& sedov, const hvsph::Particles<Space>& p) {
  const hvsph::SedovMeasurement m = hvsph::measure_sedov(sedov, p, 4.0);
  const double exact = sedov.shock_radius();
  std::ostringstream out;
  out.precision(6);
  out << "time=" << sedov.end_time << " exact_radius=" << exact << " peak_radius=" << m.peak_radius
      << " peak_radius_error=" << m.peak_radius / exact - 1.0
      << " halfway_radius=" << m.shock_radius
      << " halfway_radius_error=" << m.shock_radius / exact - 1.0
      << " peak_density_ratio=" << m.peak_density / sedov.post_shock_density()
      << " kinetic_share=" << m.kinetic_share << " inner_share=" << m.inner_share;
  return out.str();
}

double option(const std::vector<std::string>& args, const std::string& name, double fallback) {
  for (std::size_t k = 0; k + 1 < args.size(); ++k) {
    if (args[k] == name) return std::stod(args[k + 1]);
  }
  return fallback;
}
std::string option(const std::vector<std::string>& args, const std::string& name,
                   const std::string& fallback) {
  for (std::size_t k = 0; k + 1 < args.size(); ++k) {
    if (args[k] == name) return args[k + 1];
  }
  return fallback;
}

int run(const std::vector<std::string>& args) {
  const hvsph::SedovBlast sedov =
      hvsph::SedovBlast::sphexa_lattice(option(args, "--end-time", 0.07));
  const std::string integrator = option(args, "--integrator", std::string("ssp_rk2"));
  const std::string interaction = option(args, "--interaction", std::string("standard"));
  hvsph::SolverSettings settings;
  settings.eta = 1.42;
  settings.integrator = hvsph::integrator_named(integrator, "--integrator");
  return hvsph::with_interaction_named<SideBySideInteractions>(
      interaction,
      [&]<class I>(const hvsph::NamedInteraction<I>&) {
        hvsph::Solver<Space, hvsph::CubicBSpline, I, hvsph::IdealGas> solver(
            sedov.build<Space>(), {sedov.eos()}, I{}, settings);
        double first_pairs = 0.0;
        const auto start = std::chrono::steady_clock::now();
        solver.run_until(sedov.end_time, [&](const auto& s, const hvsph::TimeStepInfo&) {
          if (first_pairs == 0.0) first_pairs = static_cast<double>(s.pair_count());
        });
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const double n = static_cast<double>(solver.particles().size());
        const double steps = static_cast<double>(solver.steps());
        std::cout << "code=hvsph interaction=" << interaction << " integrator=" << integrator
                  << " particles=" << solver.particles().size() << " steps=" << solver.steps()
                  << " seconds=" << seconds << " particle_steps_per_s=" << n * steps / seconds
                  << " neighbours_start=" << first_pairs / n
                  << " neighbours_end=" << static_cast<double>(solver.pair_count()) / n << " "
                  << measured(sedov, solver.particles()) << "\n";
        return 0;
      },
      "--interaction");
}

int measure(const std::vector<std::string>& args) {
  if (args.size() < 2) throw std::invalid_argument("measure: the dump file is missing");
  const double time = option(args, "--time", -1.0);
  if (!(time > 0.0)) throw std::invalid_argument("measure: --time T (> 0) is missing");
  std::ifstream in(args[1]);
  if (!in) throw std::invalid_argument("measure: cannot read '" + args[1] + "'");
  hvsph::Particles<Space> p;
  double x = 0, y = 0, z = 0, vx = 0, vy = 0, vz = 0, rho = 0, u = 0, m = 0;
  while (in >> x >> y >> z >> vx >> vy >> vz >> rho >> u >> m) {
    p.add(Space::Vector{x, y, z}, Space::Vector{vx, vy, vz}, m, rho, u);
  }
  if (p.size() == 0) throw std::invalid_argument("measure: no particle in '" + args[1] + "'");
  std::cout << "particles=" << p.size() << " "
            << measured(hvsph::SedovBlast::sphexa_lattice(time), p) << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  try {
    if (!args.empty() && args[0] == "run") return run(args);
    if (!args.empty() && args[0] == "measure") return measure(args);
    std::cerr << "usage: sedov_side_by_side run [--interaction standard|riemann-sum] "
                 "[--integrator ssp_rk2|leapfrog] [--end-time T]\n"
                 "       sedov_side_by_side measure SPHEXA_ASCII_DUMP --time T\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "sedov_side_by_side: " << e.what() << "\n";
    return 1;
  }
}

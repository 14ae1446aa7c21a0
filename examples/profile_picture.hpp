// The profile picture of a 1D run (profile.png; shock_tube and hvsph-run draw it): density,
// velocity, pressure and specific internal energy against x, the particles as dots and, for a
// shock tube, the exact solution (Toro 2009, §4.5 sampling, hvsph/analysis/exact_riemann.hpp)
// as a line through 2001 equally spaced points of the analysed region [A, B]; for planar Noh,
// its exact solution.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <numeric>
#include <optional>
#include <string>
#include <vector>

#include <hvsph/dimension/cartesian.hpp>
#include <hvsph/io/profile_png.hpp>
#include <hvsph/particles.hpp>
#include <hvsph/scene/noh.hpp>
#include <hvsph/scene/shock_tube.hpp>
#include <hvsph/scene/shock_tube_run.hpp>

namespace example {

//! The four panels ρ, u, p, e of particles at `x` with those values (dots only).
inline std::vector<hvsph::ProfilePanel> profile_panels(const std::vector<double>& x,
                                                       const std::vector<double>& rho,
                                                       const std::vector<double>& u,
                                                       const std::vector<double>& p,
                                                       const std::vector<double>& e) {
  std::vector<hvsph::ProfilePanel> panels;
  for (const auto& [name, values] :
       {std::pair{"\u03C1", &rho}, std::pair{"u", &u}, std::pair{"p", &p}, std::pair{"e", &e}}) {
    panels.push_back({name, x, *values, {}, {}});
  }
  return panels;
}

//! The panels of a shock tube's end state: the particles of `r` (those in [A, B]) and the exact
//! solution of `tube` at t_end.
inline std::vector<hvsph::ProfilePanel> shock_tube_panels(const hvsph::ShockTube& tube,
                                                          const hvsph::ShockTubeResult& r) {
  std::vector<hvsph::ProfilePanel> panels = profile_panels(r.x, r.rho, r.u, r.p, r.e);
  const hvsph::ExactRiemann exact = tube.exact();
  constexpr int points = 2001;
  for (int k = 0; k < points; ++k) {
    const double x = tube.domain_lo + (tube.domain_hi - tube.domain_lo) * k / (points - 1);
    const double xi = (x - tube.x0) / tube.t_end;
    const hvsph::GasState s = exact.sample(xi);
    const double values[] = {s.rho, s.u, s.p, exact.internal_energy(xi)};
    for (std::size_t n = 0; n < panels.size(); ++n) {
      panels[n].x_exact.push_back(x);
      panels[n].exact.push_back(values[n]);
    }
  }
  return panels;
}

//! The panels of every particle of a 1D run, ordered by x; `pressure` one value a particle.
inline std::vector<hvsph::ProfilePanel> particle_panels(const hvsph::Particles<hvsph::Line>& p,
                                                        const std::vector<double>& pressure) {
  std::vector<std::size_t> order(p.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return p.x[a][0] < p.x[b][0]; });
  std::vector<double> x, rho, u, pr, e;
  for (const std::size_t i : order) {
    x.push_back(p.x[i][0]);
    rho.push_back(p.rho[i]);
    u.push_back(p.v[i][0]);
    pr.push_back(pressure[i]);
    e.push_back(p.e[i]);
  }
  return profile_panels(x, rho, u, pr, e);
}

//! Adds to `panels` (ρ, u, p, e) the exact planar Noh implosion of `noh` at its end time t
//! (Noh 1987, J Comput Phys 72, 78, with d = 1; docs/physics.md §4): behind the shock, |x| < r_s
//! = (γ - 1) v0 t/2, the gas at rest with ρ0 (γ + 1)/(γ - 1) and e0 + v0²/2; ahead of it the cold
//! streams, ρ0, e0 and u = ∓v0 toward x = 0, out to the streams' ends |x| = extent - v0 t; p =
//! (γ - 1) ρ e throughout.
inline void add_exact_noh(std::vector<hvsph::ProfilePanel>& panels,
                          const hvsph::NohImplosion& noh) {
  const double t = noh.end_time, rs = noh.shock_radius(), reach = noh.extent - noh.speed * t;
  constexpr int points = 2001;
  for (int k = 0; k < points; ++k) {
    const double x = -reach + 2.0 * reach * k / (points - 1);
    const bool shocked = std::abs(x) < rs;
    const double rho = shocked ? noh.post_shock_density(1) : noh.density;
    const double u = shocked ? 0.0 : (x < 0.0 ? noh.speed : -noh.speed);
    const double e = shocked ? noh.post_shock_energy() : noh.energy;
    const double values[] = {rho, u, (noh.gamma - 1.0) * rho * e, e};
    for (std::size_t n = 0; n < panels.size(); ++n) {
      panels[n].x_exact.push_back(x);
      panels[n].exact.push_back(values[n]);
    }
  }
}

//! Writes profile.png-style `panels` to `file`, 1200 × 900 pixels, `title` and the time `t`
//! above them.
inline void write_profile_picture(const std::filesystem::path& file,
                                  const std::vector<hvsph::ProfilePanel>& panels,
                                  const std::string& title, double t) {
  hvsph::ProfileStyle style;
  style.title = title;
  style.time = t;
  hvsph::write_profile_png(file, panels, style);
}

}  // namespace example

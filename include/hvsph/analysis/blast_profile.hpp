#pragma once
//! The shock of a Sedov-Taylor blast or of Noh's implosion as the particles show it: the median
//! density in radial bins, its peak and where it falls through a level (docs/stability.md, "Noh
//! and Sedov"), to set beside the exact answers of
//! scene/sedov.hpp and scene/noh.hpp (docs/physics.md §4).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>
#include <vector>

#include "hvsph/particles.hpp"
#include "hvsph/scene/noh.hpp"
#include "hvsph/scene/sedov.hpp"

namespace hvsph {
namespace detail {

//! The middle value of v, the upper of the two for an even count (a sample of the profile, not
//! an average of two); NaN when v is empty.
inline double upper_median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

//! upper_median of the densities in each radial bin [k w, (k + 1) w), k < bins, of the (radius,
//! ρ) samples; NaN for an empty bin.
inline std::vector<double> binned_median(const std::vector<double>& r,
                                         const std::vector<double>& rho, double width, int bins) {
  std::vector<std::vector<double>> in(static_cast<std::size_t>(std::max(bins, 0)));
  for (std::size_t i = 0; i < r.size(); ++i) {
    const int k = static_cast<int>(r[i] / width);
    if (k >= 0 && k < bins) in[static_cast<std::size_t>(k)].push_back(rho[i]);
  }
  std::vector<double> out;
  out.reserve(in.size());
  for (auto& b : in) out.push_back(upper_median(std::move(b)));
  return out;
}

//! The first radius beyond `from` where a binned profile falls through `level` (linear
//! interpolation between the centres of the non-empty bins); NaN if it never does.
inline double crossing_down(const std::vector<double>& profile, double width, double from,
                            double level) {
  std::vector<double> r, q;
  for (std::size_t k = 0; k < profile.size(); ++k) {
    if (std::isnan(profile[k])) continue;
    r.push_back((static_cast<double>(k) + 0.5) * width);
    q.push_back(profile[k]);
  }
  for (std::size_t k = 1; k < r.size(); ++k) {
    if (r[k] < from) continue;
    if (q[k - 1] >= level && q[k] < level) {
      return r[k - 1] + (q[k - 1] - level) / (q[k - 1] - q[k]) * (r[k] - r[k - 1]);
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace detail

//! A Sedov-Taylor blast as measured (measure_sedov).
struct SedovMeasurement {
  double shock_radius = 0.0;   //!< where the profile falls half-way from its peak to ρ0
  double peak_density = 0.0;   //!< the profile's peak
  double peak_radius = 0.0;    //!< the centre of the peak's bin
  double kinetic_share = 0.0;  //!< kinetic / total energy (exact: 0.28 for γ = 5/3 in 3D)
  double inner_share = 0.0;    //!< share of the total energy within R_exact / 2
};

//! The blast of `sedov` in the particles `p` at its end time: the median density in bins of
//! spacing / bins_per_spacing out to the extent, by distance from the origin (RZ: |(z, r)|).
template <class D>
SedovMeasurement measure_sedov(const SedovBlast& sedov, const Particles<D>& p,
                               double bins_per_spacing = 2.0) {
  SedovMeasurement m;
  std::vector<double> r, rho;
  double kinetic = 0.0, total = 0.0, inner = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    r.push_back(p.x[i].norm());
    rho.push_back(p.rho[i]);
    const double ek = 0.5 * p.m[i] * p.v[i].squaredNorm(), energy = ek + p.m[i] * p.e[i];
    kinetic += ek;
    total += energy;
    if (r.back() < 0.5 * sedov.shock_radius()) inner += energy;
  }
  m.kinetic_share = kinetic / total;
  m.inner_share = inner / total;
  const double width = sedov.spacing / bins_per_spacing;
  const std::vector<double> profile =
      detail::binned_median(r, rho, width, static_cast<int>(sedov.extent / width));
  std::size_t peak = 0;
  for (std::size_t k = 0; k < profile.size(); ++k) {
    if (!std::isnan(profile[k]) && (std::isnan(profile[peak]) || profile[k] > profile[peak])) {
      peak = k;
    }
  }
  if (profile.empty()) return m;
  m.peak_density = profile[peak];
  m.peak_radius = (static_cast<double>(peak) + 0.5) * width;
  m.shock_radius =
      detail::crossing_down(profile, width, m.peak_radius, 0.5 * (m.peak_density + sedov.density));
  return m;
}

//! Noh's implosion as measured (measure_noh).
struct NohMeasurement {
  double post_shock_density = 0.0;  //!< median ρ over (r_s/4, 3 r_s/4) of the exact r_s
  //! where the profile falls half-way from post_shock_density to the exact ρ just ahead
  double shock_radius = 0.0;
  double wall_density = 0.0;  //!< mean ρ of the innermost particles (wall heating)
  double wall_energy = 0.0;   //!< their mean e (exact: v0²/2)
};

//! The implosion of `noh` in the particles `p` at its end time, in geometry D (planar in 1D,
//! cylindrical in RZ over |z - axial_middle()| ≤ r_s/2, spherical in 3D), with r_s the exact
//! shock radius: the profile in bins of r_s/20 (3D, coarser: r_s/8) out to 3 r_s, searched for
//! the shock beyond r_s/2; the innermost particles are one lattice row's worth (2 in 1D, 5 rings
//! in RZ, 8 in 3D).
template <class D>
NohMeasurement measure_noh(const NohImplosion& noh, const Particles<D>& p) {
  constexpr int d = D::dims;
  const double rs = noh.shock_radius();
  NohMeasurement m;
  std::vector<double> r, rho, band;
  std::vector<std::size_t> window;
  for (std::size_t i = 0; i < p.size(); ++i) {
    double radius = 0.0;
    if constexpr (d == 2) {
      if (std::abs(p.x[i][0] - noh.axial_middle()) > 0.5 * rs) continue;
      radius = p.x[i][1];
    } else {
      radius = p.x[i].norm();
    }
    r.push_back(radius);
    rho.push_back(p.rho[i]);
    if (radius > 0.25 * rs && radius < 0.75 * rs) band.push_back(p.rho[i]);
    window.push_back(i);
  }
  m.post_shock_density = detail::upper_median(band);
  const double width = d == 3 ? rs / 8.0 : rs / 20.0;
  const std::vector<double> profile =
      detail::binned_median(r, rho, width, static_cast<int>(std::round(3.0 * rs / width)));
  // half-way between the measured inside value and the exact one just ahead of the shock
  const double level = 0.5 * (m.post_shock_density + noh.pre_shock_density(d, rs, noh.end_time));
  m.shock_radius = detail::crossing_down(profile, width, 0.5 * rs, level);
  const std::size_t n_wall = d == 1 ? 2 : (d == 2 ? 5 : 8);
  std::vector<std::size_t> order(r.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return r[a] < r[b]; });
  double sum_rho = 0.0, sum_e = 0.0;
  for (std::size_t k = 0; k < n_wall && k < order.size(); ++k) {
    sum_rho += p.rho[window[order[k]]];
    sum_e += p.e[window[order[k]]];
  }
  m.wall_density = sum_rho / static_cast<double>(n_wall);
  m.wall_energy = sum_e / static_cast<double>(n_wall);
  return m;
}

}  // namespace hvsph

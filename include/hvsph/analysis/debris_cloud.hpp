#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <stdexcept>
#include <utility>
#include <vector>

#include "hvsph/detail/checks.hpp"
#include "hvsph/particles.hpp"

namespace hvsph {

//! Where mass fraction q of a weighted sample lies: the smallest value with at least q of the
//! total weight at or below it (the weighted quantile, inverse of the empirical CDF).
inline double weighted_quantile(std::vector<std::pair<double, double>> value_weight, double q) {
  detail::require(q >= 0.0 && q <= 1.0, "weighted_quantile", "q", "in [0, 1]", q);
  if (value_weight.empty()) throw std::invalid_argument("weighted_quantile: empty sample");
  std::sort(value_weight.begin(), value_weight.end());
  double total = 0.0;
  for (const auto& [value, weight] : value_weight) total += weight;
  double below = 0.0;
  for (const auto& [value, weight] : value_weight) {
    below += weight;
    if (below >= q * total) return value;
  }
  return value_weight.back().first;
}

//! Mass fractions that define the characteristic points of a debris cloud (docs/validation.md,
//! "Characteristic points"): Piekutowski's (1993, Int J Impact Eng 14) points lie on the shot
//! line of the radiographs, so they are measured in a tube about the axis, as mass quantiles of
//! axial position so that no stray particle decides.
struct CloudPointDefinition {
  double tube_radius = 0.0;       //!< radius of the tube about the axis; 0: no restriction
  double front_quantile = 0.99;   //!< u_c1: leading edge of all debris
  double centre_quantile = 0.50;  //!< u_c2: centre of the projectile material's structure
  double rear_quantile = 0.01;    //!< u_c4: rear of the projectile material
};

//! Axial positions of a debris cloud's characteristic points and mass centres at one time.
struct CloudPoints {
  double time = 0.0;
  double front = 0.0;                //!< front_quantile of the debris' axial mass distribution
  double centre = 0.0;               //!< centre_quantile of the projectile material's
  double rear = 0.0;                 //!< rear_quantile of the projectile material's
  double projectile_centre = 0.0;    //!< mass-weighted mean z of the projectile material
  double debris_centre = 0.0;        //!< mass-weighted mean z of all debris
  double projectile_velocity = 0.0;  //!< mass-weighted mean v_z of the projectile material
  double debris_velocity = 0.0;      //!< mass-weighted mean v_z of all debris
  double debris_mass = 0.0;
};

//! The cloud's points at this time: the quantiles from the particles within def.tube_radius of
//! the axis, the mass centres from all. Debris is material beyond the plate's rear face
//! (z > plate_rear, impact in +z); the projectile material is `projectile_material`, wherever
//! it is (a projectile that has not perforated is still measured). Throws std::invalid_argument
//! for a non-finite plate_rear, a negative tube radius or a quantile outside [0, 1], and when no
//! projectile material lies on the shot line.
template <Dimension D>
CloudPoints cloud_points(const Particles<D>& p, double time, double plate_rear,
                         std::uint16_t projectile_material, const CloudPointDefinition& def = {}) {
  const char* where = "cloud_points";
  detail::require(std::isfinite(plate_rear), where, "plate_rear", "finite", plate_rear);
  detail::require(std::isfinite(def.tube_radius) && def.tube_radius >= 0.0, where,
                  "def.tube_radius", ">= 0 (0: no restriction)", def.tube_radius);
  const std::pair<const char*, double> quantiles[] = {{"def.front_quantile", def.front_quantile},
                                                      {"def.centre_quantile", def.centre_quantile},
                                                      {"def.rear_quantile", def.rear_quantile}};
  for (const auto& [name, q] : quantiles) {
    detail::require(q >= 0.0 && q <= 1.0, where, name, "in [0, 1]", q);
  }
  std::vector<std::pair<double, double>> debris, projectile;
  CloudPoints out;
  out.time = time;
  double projectile_mass = 0.0, debris_moment = 0.0, projectile_moment = 0.0;
  double debris_momentum = 0.0, projectile_momentum = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    double r2 = 0.0;
    for (int d = 1; d < D::dims; ++d) r2 += p.x[i][d] * p.x[i][d];
    const bool on_shot_line = def.tube_radius <= 0.0 || r2 <= def.tube_radius * def.tube_radius;
    const double z = p.x[i][0], m = p.m[i];
    if (p.material[i] == projectile_material) {
      if (on_shot_line) projectile.emplace_back(z, m);
      projectile_mass += m;
      projectile_moment += m * z;
      projectile_momentum += m * p.v[i][0];
    }
    if (z > plate_rear) {
      if (on_shot_line) debris.emplace_back(z, m);
      out.debris_mass += m;
      debris_moment += m * z;
      debris_momentum += m * p.v[i][0];
    }
  }
  if (projectile.empty()) {
    throw std::invalid_argument("cloud_points: no projectile material on the shot line");
  }
  out.centre = weighted_quantile(projectile, def.centre_quantile);
  out.rear = weighted_quantile(projectile, def.rear_quantile);
  out.projectile_centre = projectile_moment / projectile_mass;
  out.projectile_velocity = projectile_momentum / projectile_mass;
  if (!debris.empty()) out.front = weighted_quantile(debris, def.front_quantile);
  if (out.debris_mass > 0.0) {
    out.debris_centre = debris_moment / out.debris_mass;
    out.debris_velocity = debris_momentum / out.debris_mass;
  }
  return out;
}

//! Least-squares slope of y(t): the velocity of a point tracked over several times.
inline double fitted_velocity(const std::vector<double>& t, const std::vector<double>& y) {
  detail::require(t.size() == y.size() && t.size() >= 2, "fitted_velocity", "samples",
                  ">= 2 pairs of equal length", t.size());
  const double n = static_cast<double>(t.size());
  const double t_mean = std::accumulate(t.begin(), t.end(), 0.0) / n;
  const double y_mean = std::accumulate(y.begin(), y.end(), 0.0) / n;
  double stt = 0.0, sty = 0.0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    stt += (t[k] - t_mean) * (t[k] - t_mean);
    sty += (t[k] - t_mean) * (y[k] - y_mean);
  }
  detail::require(stt > 0.0, "fitted_velocity", "sample times", "not all equal", t_mean);
  return sty / stt;
}

//! Velocities of the characteristic points from their positions over the last part of a run.
struct CloudVelocities {
  double front = 0.0;              //!< u_c1
  double centre = 0.0;             //!< u_c2
  double rear = 0.0;               //!< u_c4
  double projectile_centre = 0.0;  //!< velocity of the projectile material's centre of mass
  double debris_centre = 0.0;      //!< mean axial velocity of all debris (mass-weighted)
};

//! Fits each point's position against time over `samples` (at least two).
inline CloudVelocities cloud_velocities(const std::vector<CloudPoints>& samples) {
  std::vector<double> t, front, centre, rear, projectile;
  for (const CloudPoints& s : samples) {
    t.push_back(s.time);
    front.push_back(s.front);
    centre.push_back(s.centre);
    rear.push_back(s.rear);
    projectile.push_back(s.projectile_centre);
  }
  CloudVelocities v;
  v.front = fitted_velocity(t, front);
  v.centre = fitted_velocity(t, centre);
  v.rear = fitted_velocity(t, rear);
  v.projectile_centre = fitted_velocity(t, projectile);
  v.debris_centre = samples.empty() ? 0.0 : samples.back().debris_velocity;
  return v;
}

}  // namespace hvsph

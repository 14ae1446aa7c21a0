#pragma once
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "hvsph/detail/checks.hpp"
#include "hvsph/particles.hpp"

namespace hvsph::detail {

//! Throws std::invalid_argument naming the first bad input of a Solver: no particles or
//! materials, fields of unequal length, a non-finite x, v or e, m or ρ not > 0, a bad material
//! index, or (a geometry with an axis) a particle not at r > 0. Particles::add checks the same,
//! but the fields are public. P: Particles<D> or a store with declared fields (each checked for
//! its size too).
template <Dimension D, class P>
void check_solver_inputs(const P& p, std::size_t material_count) {
  if (p.size() == 0) throw std::invalid_argument("Solver: particles must not be empty");
  if (material_count == 0) throw std::invalid_argument("Solver: materials must not be empty");
  const std::size_t n = p.size();
  p.for_each_field([&](const char* name, const auto& field) {
    if (field.size() != n) {
      require(false, "Solver", std::string("particles.") + name + ".size()",
              "== particles.x.size() = " + std::to_string(n), field.size());
    }
  });
  const auto field = [](const char* name, std::size_t i) {
    return std::string("particles.") + name + "[" + std::to_string(i) + "]";
  };
  for (std::size_t i = 0; i < n; ++i) {
    for (int d = 0; d < D::dims; ++d) {
      if (!std::isfinite(p.x[i][d])) require(false, "Solver", field("x", i), "finite", p.x[i][d]);
      if (!std::isfinite(p.v[i][d])) require(false, "Solver", field("v", i), "finite", p.v[i][d]);
    }
    if (!std::isfinite(p.e[i])) require(false, "Solver", field("e", i), "finite", p.e[i]);
    if (!(std::isfinite(p.m[i]) && p.m[i] > 0.0)) require_positive("Solver", field("m", i), p.m[i]);
    if (!(std::isfinite(p.rho[i]) && p.rho[i] > 0.0)) {
      require_positive("Solver", field("rho", i), p.rho[i]);
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    require(p.material[i] < material_count, "Solver",
            "particles.material[" + std::to_string(i) + "]", "< " + std::to_string(material_count),
            p.material[i]);
    if constexpr (D::has_axis) {
      // a ring of mass m on the axis would have the planar mass m/(2π·0) = ∞
      require(p.x[i][D::radial] > 0.0, "Solver", "particles.x[" + std::to_string(i) + "] radius r",
              "> 0 (rings lie off the axis; put the innermost row at r = spacing/2)",
              p.x[i][D::radial]);
    }
  }
}

//! Whether particle i has finite x, v, ρ, e and ρ > 0.
template <Dimension D>
bool valid_particle(const Particles<D>& p, std::size_t i) {
  return p.x[i].allFinite() && p.v[i].allFinite() && std::isfinite(p.e[i]) &&
         std::isfinite(p.rho[i]) && p.rho[i] > 0.0;
}

//! A position as a plain vector of its D::dims coordinates (FaultDetails::position), copied one
//! by one: vector::assign from Eigen's data() makes g++ 12 warn of a null memmove (-Wnonnull).
template <Dimension D>
std::vector<double> position_vector(const typename D::Vector& x) {
  std::vector<double> out(static_cast<std::size_t>(D::dims));
  for (int k = 0; k < D::dims; ++k) out[static_cast<std::size_t>(k)] = x[k];
  return out;
}

//! The first bad field of particle i (valid_particle false) and its value: "x", "v", "rho", "e".
template <Dimension D>
std::pair<const char*, double> first_bad_field(const Particles<D>& p, std::size_t i) {
  const auto first_bad = [](const typename D::Vector& v) {
    for (int k = 0; k < D::dims; ++k) {
      if (!std::isfinite(v[k])) return v[k];
    }
    return v[0];
  };
  if (!p.x[i].allFinite()) return {"x", first_bad(p.x[i])};
  if (!p.v[i].allFinite()) return {"v", first_bad(p.v[i])};
  if (!(std::isfinite(p.rho[i]) && p.rho[i] > 0.0)) return {"rho", p.rho[i]};
  return {"e", p.e[i]};
}

}  // namespace hvsph::detail

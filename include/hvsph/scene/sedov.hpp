#pragma once
// The Sedov-Taylor point blast (Sedov 1959; Taylor 1950; docs/physics.md §4): an energy E
// released at the origin of a cold uniform ideal gas (ρ0, e_ambient ≈ 0) drives a spherical
// shock of radius R = ξ0 (E t²/ρ0)^(1/5), with ξ0 = 1.15167 for γ = 5/3 and 1.03278 for γ = 1.4,
// and post-shock density ρ0 (γ + 1)/(γ - 1) (4 for γ = 5/3). The set-ups here: in RZ a lattice
// of rings z ∈ [-extent, extent], r ∈ [0, extent], in 3D a cube [-extent, extent]³ (cell-centred
// simple cubic lattice), the energy E given as specific energy, uniform in mass, to the particles
// within `deposit_radius` of the origin (at least one). Every surface is free; the cold gas at
// rest there neither pushes nor pulls, and nothing reaches it while R(t) + a few h < extent.
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "hvsph/detail/checks.hpp"
#include "hvsph/dimension/axisymmetric.hpp"
#include "hvsph/dimension/cartesian.hpp"
#include "hvsph/eos/ideal_gas.hpp"
#include "hvsph/kernel/cubic_bspline.hpp"
#include "hvsph/particles.hpp"

namespace hvsph {

//! ξ0 of the spherical Sedov-Taylor blast for γ = 5/3 or 1.4 (docs/physics.md §4); throws
//! std::invalid_argument for another γ.
inline double sedov_xi0_spherical(double gamma) {
  if (std::abs(gamma - 5.0 / 3.0) < 1e-12) return 1.15167;
  if (std::abs(gamma - 1.4) < 1e-12) return 1.03278;
  throw std::invalid_argument("sedov_xi0_spherical: gamma must be 5/3 or 1.4, got " +
                              detail::to_text(gamma));
}

//! The spherical Sedov-Taylor blast on a lattice (see the file comment).
struct SedovBlast {
  double gamma = 5.0 / 3.0;      //!< 5/3 or 1.4 (the ξ0 table)
  double density = 1.0;          //!< ρ0
  double blast_energy = 1.0;     //!< E, the total energy released (of the full sphere)
  double ambient_energy = 1e-6;  //!< e of the cold gas (its p is 1e-5 of the post-shock p here)
  double end_time = 0.1;         //!< t at which the shock radius is compared
  double extent = 0.8;           //!< half-size of the domain (RZ: z ∈ [-L, L], r ∈ [0, L])
  double spacing = 0.02;         //!< lattice spacing Δ
  double deposit_radius = 0.04;  //!< particles within this distance of the origin get E
  //! false: E as one specific energy over the particles within deposit_radius; true: E spread
  //! with the weights of the cubic B-spline W(|x|, deposit_radius/2), which reaches zero at
  //! deposit_radius, so the blast starts smooth on the scale of the kernel (issue 18, item 6).
  bool deposit_through_kernel = false;
  //! > 0: E spread with the weights exp(-|x|²/w²), w = gaussian_width, over the particles within
  //! deposit_radius (set it to ≥ 3w), the start of SPH-EXA's Sedov test (w = 0.1 on 50³ in
  //! [-0.5, 0.5]³); the ambient energy is added, as with the kernel deposit.
  double gaussian_width = 0.0;

  //! SPH-EXA's own Sedov test (its `--init sedov -n 50`, sedovConstants(): 50³ particles on
  //! [-0.5, 0.5]³, ρ0 = E = 1, γ = 5/3, e = 1e-8 + a Gaussian of width 0.1 over the whole cube,
  //! e^-25 at its edge), to t = end_time; for the comparisons with that code (docs/validation.md,
  //! docs/performance.md).
  static SedovBlast sphexa_lattice(double end_time = 0.07) {
    SedovBlast sedov;
    sedov.spacing = 0.02;
    sedov.extent = 0.5;
    sedov.end_time = end_time;
    sedov.ambient_energy = 1e-8;
    sedov.gaussian_width = 0.1;
    sedov.deposit_radius = 0.5;
    return sedov;
  }

  //! Throws std::invalid_argument naming the first bad parameter.
  void validate() const {
    const char* where = "SedovBlast";
    detail::require(std::abs(gamma - 5.0 / 3.0) < 1e-12 || std::abs(gamma - 1.4) < 1e-12, where,
                    "gamma", "5/3 or 1.4 (the xi0 table)", gamma);
    detail::require_positive(where, "density", density);
    detail::require_positive(where, "blast_energy", blast_energy);
    detail::require_positive(where, "ambient_energy", ambient_energy);
    detail::require_positive(where, "end_time", end_time);
    detail::require_positive(where, "spacing", spacing);
    detail::require(std::isfinite(deposit_radius) && deposit_radius >= spacing, where,
                    "deposit_radius", ">= spacing " + detail::to_text(spacing), deposit_radius);
    detail::require(std::isfinite(gaussian_width) && gaussian_width >= 0.0, where, "gaussian_width",
                    ">= 0", gaussian_width);
    detail::require(!(deposit_through_kernel && gaussian_width > 0.0), where, "gaussian_width",
                    "0 with deposit_through_kernel", gaussian_width);
    // The shock must stay inside with room for the lattice's smoothing (4 spacings).
    const double reach = shock_radius() + 4.0 * spacing;
    detail::require(std::isfinite(extent) && extent > reach, where, "extent",
                    "> shock radius at end_time + 4 spacings (" + detail::to_text(reach) + ")",
                    extent);
  }

  //! The equation of state.
  IdealGas eos() const { return IdealGas(gamma); }
  //! ξ0 for this γ.
  double xi0() const { return sedov_xi0_spherical(gamma); }
  //! R = ξ0 (E t²/ρ0)^(1/5) at time t (default: end_time).
  double shock_radius(double t) const {
    return xi0() * std::pow(blast_energy * t * t / density, 0.2);
  }
  double shock_radius() const { return shock_radius(end_time); }
  //! ρ0 (γ + 1)/(γ - 1).
  double post_shock_density() const { return density * (gamma + 1.0) / (gamma - 1.0); }

  //! The gas on the lattice with E deposited: D = Axisymmetric or Space. Validates first.
  template <class D>
  Particles<D> build() const {
    validate();
    Particles<D> p;
    const int n = static_cast<int>(std::lround(extent / spacing));
    if constexpr (std::is_same_v<D, Axisymmetric>) {
      for (int k = -n; k < n; ++k) {
        for (int l = 0; l < n; ++l) {
          const Axisymmetric::Vector x{(k + 0.5) * spacing, (l + 0.5) * spacing};
          p.add(x, Axisymmetric::Vector::Zero(),
                Axisymmetric::ring_mass(density, x[1], spacing * spacing), density, ambient_energy);
        }
      }
    } else {
      static_assert(std::is_same_v<D, Space>, "SedovBlast::build: Axisymmetric or Space");
      const double cell = spacing * spacing * spacing;
      for (int i = -n; i < n; ++i) {
        for (int j = -n; j < n; ++j) {
          for (int k = -n; k < n; ++k) {
            p.add(Space::Vector{(i + 0.5) * spacing, (j + 0.5) * spacing, (k + 0.5) * spacing},
                  Space::Vector::Zero(), density * cell, density, ambient_energy);
          }
        }
      }
    }
    // E over the mass within deposit_radius, with weight 1, W(|x|, deposit_radius/2) or
    // exp(-|x|²/w²): e_i += E w_i / Σ_j m_j w_j, so that Σ m e = E exactly (plus the ambient
    // gas's).
    const bool smooth = deposit_through_kernel || gaussian_width > 0.0;
    const auto weight = [&](const typename D::Vector& x) {
      if (gaussian_width > 0.0)
        return std::exp(-x.squaredNorm() / (gaussian_width * gaussian_width));
      return deposit_through_kernel
                 ? CubicBSpline::value<3>(x.norm() / (0.5 * deposit_radius), 0.5 * deposit_radius)
                 : 1.0;
    };
    double hot_mass = 0.0;
    std::vector<std::size_t> hot;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.x[i].norm() <= deposit_radius && weight(p.x[i]) > 0.0) {
        hot.push_back(i);
        hot_mass += p.m[i] * weight(p.x[i]);
      }
    }
    if (hot.empty()) {
      throw std::invalid_argument("SedovBlast: no particle within deposit_radius " +
                                  detail::to_text(deposit_radius));
    }
    for (const std::size_t i : hot) {
      p.e[i] = smooth ? ambient_energy + blast_energy * weight(p.x[i]) / hot_mass
                      : blast_energy / hot_mass;
    }
    return p;
  }
};

}  // namespace hvsph

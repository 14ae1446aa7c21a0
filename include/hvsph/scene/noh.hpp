#pragma once
// Noh's implosion (Noh 1987, J Comput Phys 72, 78-120; docs/physics.md §4): a cold ideal gas
// (γ = 5/3, ρ0 = 1, e0 ≈ 0) moving at speed v0 toward the origin, the centre line or the centre
// plane. A shock of speed (γ - 1) v0 / 2 runs out from the centre; behind it the gas is at rest
// with ρ = ρ0 ((γ + 1)/(γ - 1))^d and e = v0²/2, ahead of it ρ = ρ0 (1 + v0 t/r)^(d-1) (d = 1, 2,
// 3: planar, cylindrical, spherical). At t = 0.6: shock at r = 0.2, ρ = 4, 16, 64 behind it.
// The set-ups here: planar in 1D (two cold streams colliding at x = 0 on [-extent, extent]: the
// mirror image stands for the reflecting centre), cylindrical in RZ (a slab of rings
// z ∈ [0, axial_length], r ∈ [0, extent] with v_r = -v0 and free ends: measure near the middle
// of the slab, which the rarefaction from the ends has not reached), spherical in 3D (a ball of
// radius `extent` with v = -v0 x/|x|). All outer surfaces are free; the cold gas outside the
// shock has p ≈ 0, so they neither push nor pull.
#include <cmath>
#include <cstddef>
#include <string>
#include <type_traits>

#include "hvsph/detail/checks.hpp"
#include "hvsph/dimension/axisymmetric.hpp"
#include "hvsph/dimension/cartesian.hpp"
#include "hvsph/eos/ideal_gas.hpp"
#include "hvsph/particles.hpp"

namespace hvsph {

//! Noh's implosion problem on a lattice (see the file comment).
struct NohImplosion {
  double gamma = 5.0 / 3.0;   //!< ratio of specific heats
  double density = 1.0;       //!< ρ0 of the inflowing gas
  double speed = 1.0;         //!< v0, toward the centre
  double energy = 1e-8;       //!< e0 of the inflowing gas (Noh's e0 = 0; > 0 keeps c > 0)
  double end_time = 0.6;      //!< t at which the answer is compared
  double extent = 1.0;        //!< half-length (1D) or outer radius (RZ, 3D) of the gas
  double axial_length = 1.6;  //!< RZ: length in z of the slab of rings
  double spacing = 0.01;      //!< lattice spacing Δ
  //! RZ: layers of rings at each z end held at rest (ρ0, e0, v = 0), a cold wall that keeps the
  //! shocked gas near the axis from jetting out of the slab's ends (0: free ends).
  int held_end_layers = 0;

  //! Throws std::invalid_argument naming the first bad parameter.
  void validate() const {
    const char* where = "NohImplosion";
    detail::require(std::isfinite(gamma) && gamma > 1.0, where, "gamma", "> 1", gamma);
    detail::require_positive(where, "density", density);
    detail::require_positive(where, "speed", speed);
    detail::require_positive(where, "energy", energy);
    detail::require_positive(where, "end_time", end_time);
    detail::require_positive(where, "spacing", spacing);
    detail::require(std::isfinite(extent) && extent >= 4.0 * spacing, where, "extent",
                    ">= 4 spacings (" + detail::to_text(4.0 * spacing) + ")", extent);
    detail::require(held_end_layers >= 0 && 4 * held_end_layers * spacing < axial_length, where,
                    "held_end_layers", ">= 0 and < axial_length / (4 spacing)", held_end_layers);
    detail::require(std::isfinite(axial_length) && axial_length >= 4.0 * spacing, where,
                    "axial_length", ">= 4 spacings (" + detail::to_text(4.0 * spacing) + ")",
                    axial_length);
    // The gas must still stream in at the end: the last of it, from `extent`, must not yet have
    // reached the shock (extent - v0 t > shock radius).
    detail::require(extent - speed * end_time > shock_radius(), where, "extent",
                    "> speed·end_time + shock radius (" +
                        detail::to_text(speed * end_time + shock_radius()) + ")",
                    extent);
  }

  //! The equation of state.
  IdealGas eos() const { return IdealGas(gamma); }
  //! Shock radius (γ - 1) v0 t / 2 at time t (default: end_time).
  double shock_radius(double t) const { return 0.5 * (gamma - 1.0) * speed * t; }
  double shock_radius() const { return shock_radius(end_time); }
  //! Density behind the shock, ρ0 ((γ + 1)/(γ - 1))^d, d = 1, 2, 3.
  double post_shock_density(int d) const {
    return density * std::pow((gamma + 1.0) / (gamma - 1.0), d);
  }
  //! Specific internal energy behind the shock, v0²/2 (plus e0).
  double post_shock_energy() const { return 0.5 * speed * speed + energy; }
  //! Density ahead of the shock at radius r and time t, ρ0 (1 + v0 t/r)^(d-1).
  double pre_shock_density(int d, double r, double t) const {
    return density * std::pow(1.0 + speed * t / r, d - 1);
  }

  //! The gas on the lattice: D = Line (planar), Axisymmetric (cylindrical) or Space
  //! (spherical). Validates first.
  template <class D>
  Particles<D> build() const {
    validate();
    Particles<D> p;
    if constexpr (std::is_same_v<D, Line>) {
      const int n = static_cast<int>(std::lround(2.0 * extent / spacing));
      const double dx = 2.0 * extent / n;
      for (int i = 0; i < n; ++i) {
        const double x = -extent + (i + 0.5) * dx;
        p.add(Line::Vector(x), Line::Vector(x < 0.0 ? speed : -speed), density * dx, density,
              energy);
      }
    } else if constexpr (std::is_same_v<D, Axisymmetric>) {
      const int nz = static_cast<int>(std::lround(axial_length / spacing));
      const int nr = static_cast<int>(std::lround(extent / spacing));
      for (int k = 0; k < nz; ++k) {
        for (int l = 0; l < nr; ++l) {
          const Axisymmetric::Vector x{(k + 0.5) * spacing, (l + 0.5) * spacing};
          const bool held = k < held_end_layers || k >= nz - held_end_layers;
          p.add(x, Axisymmetric::Vector(0.0, held ? 0.0 : -speed),
                Axisymmetric::ring_mass(density, x[1], spacing * spacing), density, energy, 0,
                held);
        }
      }
    } else {
      static_assert(std::is_same_v<D, Space>, "NohImplosion::build: Line, Axisymmetric or Space");
      const int n = static_cast<int>(std::ceil(extent / spacing));
      for (int i = -n; i < n; ++i) {
        for (int j = -n; j < n; ++j) {
          for (int k = -n; k < n; ++k) {
            const Space::Vector x{(i + 0.5) * spacing, (j + 0.5) * spacing, (k + 0.5) * spacing};
            const double r = x.norm();
            if (r > extent) continue;
            p.add(x, Space::Vector(-speed * x / r), density * spacing * spacing * spacing, density,
                  energy);
          }
        }
      }
    }
    return p;
  }

  //! Midpoint of the RZ slab in z, where the cylindrical answer is measured.
  double axial_middle() const { return 0.5 * axial_length; }
};

}  // namespace hvsph

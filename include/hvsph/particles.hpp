#pragma once
#include <cmath>
#include <cstdint>
#include <numeric>
#include <span>
#include <string>
#include <vector>

#include "hvsph/concepts.hpp"
#include "hvsph/detail/checks.hpp"

namespace hvsph {

//! Reorders one per-particle field so that new index k holds old entry order[k] (`order` a
//! permutation of 0 .. size - 1). In place, cycle by cycle, so that a reorder needs no second
//! copy of the field (the peak memory of a step); `moved` marks the entries already placed.
template <class T>
void permute_field(std::vector<T>& field, std::span<const std::uint32_t> order) {
  std::vector<bool> moved(order.size(), false);
  for (std::size_t start = 0; start < order.size(); ++start) {
    if (moved[start]) continue;
    T first = field[start];  // the cycle start → order[start] → … → start
    std::size_t k = start;
    for (std::size_t from = order[k]; from != start; k = from, from = order[k]) {
      field[k] = field[from];
      moved[k] = true;
    }
    field[k] = first;
    moved[k] = true;
  }
}

//! Reorders every field of `p`'s field list (`for_each_field`) so that new index k holds old
//! particle order[k]: Particles and the stores with declared fields (fields.hpp) alike.
template <class P>
void permute_fields(P& p, std::span<const std::uint32_t> order) {
  p.for_each_field([&](const char*, auto& field) { permute_field(field, order); });
}

//! Gives back every field's room beyond its size.
template <class P>
void shrink_fields(P& p) {
  p.for_each_field([](const char*, auto& field) { field.shrink_to_fit(); });
}

//! Structure-of-arrays particle storage: one array per field, index i is particle i.
//! `id` remembers each particle's index at creation across the solver's reordering.
template <Dimension D>
struct Particles {
  using Vector = typename D::Vector;

  std::vector<Vector> x;                //!< position
  std::vector<Vector> v;                //!< velocity
  std::vector<double> m;                //!< mass (per unit area in 1D, of the ring in RZ)
  std::vector<double> rho;              //!< density
  std::vector<double> e;                //!< specific internal energy
  std::vector<double> h;                //!< smoothing length
  std::vector<std::uint16_t> material;  //!< index into the solver's material table
  std::vector<std::uint8_t> held;       //!< 1: a boundary particle, held at its initial ρ, e, v
  std::vector<std::uint32_t> id;        //!< creation index

  std::size_t size() const { return x.size(); }

  //! Appends one particle; h is set by the solver from its smoothing rule. A held particle
  //! (a boundary layer standing for the rest of an infinite tube) keeps its ρ, e and v and moves
  //! with that constant velocity. Throws std::invalid_argument, adding nothing, for a
  //! non-finite position or velocity component or energy and a mass or density that is not
  //! finite and > 0: "Particles::add (particle 3): position[0] must be finite, got nan".
  void add(const Vector& position, const Vector& velocity, double mass, double density,
           double energy, std::uint16_t material_index = 0, bool held_state = false) {
    bool ok = std::isfinite(mass) && mass > 0.0 && std::isfinite(density) && density > 0.0 &&
              std::isfinite(energy);
    for (int d = 0; d < D::dims; ++d) {
      ok = ok && std::isfinite(position[d]) && std::isfinite(velocity[d]);
    }
    if (!ok) {  // the messages are built only for a bad particle
      // Appended piece by piece: GCC 12 mistakes `"literal" + std::string&&` for an
      // overlapping memcpy (-Wrestrict).
      std::string where = "Particles::add (particle ";
      where.append(std::to_string(size())).append(")");
      for (int d = 0; d < D::dims; ++d) {
        std::string index = "[";
        index.append(std::to_string(d)).append("]");
        detail::require(std::isfinite(position[d]), where, std::string("position").append(index),
                        "finite", position[d]);
        detail::require(std::isfinite(velocity[d]), where, std::string("velocity").append(index),
                        "finite", velocity[d]);
      }
      detail::require_positive(where, "mass", mass);
      detail::require_positive(where, "density", density);
      detail::require(std::isfinite(energy), where, "energy", "finite", energy);
    }
    x.push_back(position);
    v.push_back(velocity);
    m.push_back(mass);
    rho.push_back(density);
    e.push_back(energy);
    h.push_back(0.0);
    material.push_back(material_index);
    held.push_back(held_state ? 1 : 0);
    id.push_back(static_cast<std::uint32_t>(id.size()));
  }

  //! The one list of the particle fields: f(name, field) for each, in this order. Everything that
  //! handles every field (re-sorting, shrinking, input checks, checkpoints, VTK, memory) iterates
  //! it, so that a field added here reaches all of them.
  template <class F>
  void for_each_field(F&& f) {
    f("x", x), f("v", v), f("m", m), f("rho", rho), f("e", e), f("h", h);
    f("material", material), f("held", held), f("id", id);
  }
  template <class F>
  void for_each_field(F&& f) const {
    f("x", x), f("v", v), f("m", m), f("rho", rho), f("e", e), f("h", h);
    f("material", material), f("held", held), f("id", id);
  }

  //! Gives back every field's room beyond its size (what growing by add() leaves).
  void shrink_to_fit() { shrink_fields(*this); }

  //! Reorders every field so that new index k holds old particle order[k].
  void permute(std::span<const std::uint32_t> order) { permute_fields(*this, order); }
};

}  // namespace hvsph

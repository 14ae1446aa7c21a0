#pragma once
#include <cstddef>

#include "hvsph/detail/openmp.hpp"
#include "hvsph/evaluation/rates.hpp"
#include "hvsph/particles.hpp"

namespace hvsph {

//! Particles marked `held` (Particles::held: a boundary layer standing for the rest of an
//! infinite tube or a piston) keep their ρ, e and v and move with that constant velocity: their
//! rates are zero, and they do not vote on the time step. Every solver has it.
struct HeldLayers {
  static constexpr bool mirrors = false;

  template <class D>
  void constrain_rates(const Particles<D>& p, Rates<D>& r) const {
    const std::size_t n = p.size();
    HVSPH_PARALLEL_FOR
    for (std::size_t i = 0; i < n; ++i) {
      if (p.held[i]) r.clear(i);
    }
  }

  template <class D>
  bool advances(const Particles<D>& p, std::size_t i) const {
    return !p.held[i];
  }
};

}  // namespace hvsph

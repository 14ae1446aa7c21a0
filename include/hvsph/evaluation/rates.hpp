#pragma once
#include <cstddef>
#include <vector>

#include "hvsph/concepts.hpp"

namespace hvsph {

//! Semi-discrete rates of every particle: dρ/dt, dv/dt, de/dt (dx/dt is v itself).
template <Dimension D>
struct Rates {
  std::vector<double> drho;
  std::vector<typename D::Vector> dv;
  std::vector<double> de;
  //! Zero rates for n particles.
  void resize(std::size_t n) {
    drho.assign(n, 0.0);
    dv.assign(n, D::Vector::Zero());
    de.assign(n, 0.0);
  }
  //! Sets particle i's rates to zero.
  void clear(std::size_t i) {
    drho[i] = 0.0;
    dv[i].setZero();
    de[i] = 0.0;
  }
};

}  // namespace hvsph

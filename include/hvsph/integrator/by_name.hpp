#pragma once
#include <variant>

#include "hvsph/integrator/integrator.hpp"
#include "hvsph/integrator/leapfrog.hpp"
#include "hvsph/integrator/ssp_rk2.hpp"
#include "hvsph/integrator/ssp_rk3.hpp"

namespace hvsph {

//! The integrator SolverSettings::integrator names, chosen once at construction; each step
//! dispatches to it once (the stages themselves are the chosen type's own code). A Solver's
//! default; a solver given a TimeIntegrator type of its own uses that instead.
class IntegratorByName {
 public:
  explicit IntegratorByName(Integrator which = Integrator::ssp_rk2) {
    switch (which) {
      case Integrator::ssp_rk2:
        chosen_ = SspRk2{};
        break;
      case Integrator::leapfrog:
        chosen_ = Leapfrog{};
        break;
      case Integrator::ssp_rk3:
        chosen_ = SspRk3{};
        break;
    }
  }

  //! The chosen integrator's name.
  const char* name() const {
    return std::visit([](const auto& t) { return t.name(); }, chosen_);
  }

  template <class C>
  void begin_step(C& c) {
    std::visit([&](auto& t) { t.begin_step(c); }, chosen_);
  }
  template <class C>
  void advance(C& c, double dt) {
    std::visit([&](auto& t) { t.advance(c, dt); }, chosen_);
  }
  void reset() {
    std::visit([](auto& t) { t.reset(); }, chosen_);
  }
  bool holds_evaluation() const {
    return std::visit([](const auto& t) { return t.holds_evaluation(); }, chosen_);
  }
  template <class P>
  void adopt_evaluation(const P& p) {
    std::visit([&](auto& t) { t.adopt_evaluation(p); }, chosen_);
  }

 private:
  std::variant<SspRk2, Leapfrog, SspRk3> chosen_;
};

}  // namespace hvsph

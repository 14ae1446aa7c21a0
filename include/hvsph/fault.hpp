#pragma once
#include <any>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "hvsph/concepts.hpp"
#include "hvsph/particles.hpp"

namespace hvsph {

//! The last state of a run that passed the solver's checks: the particles (in the solver's
//! memory order), their pressures, and the time and step count of that state.
template <Dimension D>
struct LastGoodState {
  Particles<D> particles;
  std::vector<double> pressure;  //!< one per particle, from its material's EOS
  double time = 0.0;
  std::size_t steps = 0;  //!< steps completed when this state was reached
};

//! Where and why a run stopped.
struct FaultDetails {
  std::size_t step = 0;  //!< the failing step, counted from 1 (= steps completed before it + 1)
  double time = 0.0;     //!< time when the fault was found: the end of the failing step for a
                         //!< bad field, its start for a bad time step
  std::uint32_t particle = 0;    //!< creation id of the offending particle
  std::vector<double> position;  //!< its position (D::dims coordinates)
  std::string field;   //!< x, v, rho or e; for a time-step fault dt, p, c, v_sig or |dv/dt|
  double value = 0.0;  //!< the offending value (first bad component of a vector)
  std::string reason;  //!< what limited the last time steps (limit and particle)
};

//! A run that went wrong: a non-finite field, a non-positive density, a time step that is not
//! positive and finite, or one that collapsed below SolverSettings::min_dt_fraction of the first.
//! A std::runtime_error, so existing handlers keep working; what() says it all in one line.
//! It may carry the last good state (Solver attaches it: the scene runners own their solvers,
//! which are gone once the exception leaves them); copies share it.
class SimulationFault : public std::runtime_error {
 public:
  SimulationFault(const std::string& what, FaultDetails details,
                  std::shared_ptr<const std::any> last_good = {})
      : std::runtime_error(what),
        details_(std::make_shared<const FaultDetails>(std::move(details))),
        last_good_(std::move(last_good)) {}

  //! Step, time, particle, field, value and time-step reason of the fault.
  const FaultDetails& details() const { return *details_; }

  //! The last good state if the thrower attached one of geometry D, else nullptr.
  template <Dimension D>
  const LastGoodState<D>* last_good() const {
    return last_good_ ? std::any_cast<LastGoodState<D>>(last_good_.get()) : nullptr;
  }

 private:
  std::shared_ptr<const FaultDetails> details_;  // shared: copying the exception cannot throw
  std::shared_ptr<const std::any> last_good_;
};

}  // namespace hvsph

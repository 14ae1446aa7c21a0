#pragma once
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

namespace hvsph {

//! What limited a time step: one of the solver's own votes, the end of the run, or an effect
//! (TimeStepInfo::effect names it).
enum class TimeStepLimit { courant, acceleration, end_time, effect };

//! Name of a TimeStepLimit for diagnostics.
inline const char* to_string(TimeStepLimit limit) {
  switch (limit) {
    case TimeStepLimit::courant:
      return "courant";
    case TimeStepLimit::acceleration:
      return "acceleration";
    case TimeStepLimit::end_time:
      return "end_time";
    case TimeStepLimit::effect:
      return "effect";
  }
  return "?";
}

//! The time step taken and what bounded it.
struct TimeStepInfo {
  double dt = 0.0;
  TimeStepLimit limit = TimeStepLimit::courant;
  std::uint32_t particle =
      0;  //!< creation id of the particle that set the limit (0 for an effect's)
  double courant_dt = 0.0;
  double acceleration_dt = 0.0;
  //! The name of the effect whose vote limited the step (TimeStepLimit::effect), else nullptr;
  //! not kept in checkpoints.
  const char* effect = nullptr;

  //! What set the step, as a fault message names it: "courant", or the effect's name.
  const char* limited_by() const {
    return limit == TimeStepLimit::effect && effect ? effect : to_string(limit);
  }
};

//! One vote on the time step: the largest stable dt a criterion allows and the particle (memory
//! index) that sets it; dt = ∞ for a criterion without a bound.
struct TimeStepVote {
  double dt = std::numeric_limits<double>::infinity();
  std::size_t particle = 0;
};

}  // namespace hvsph

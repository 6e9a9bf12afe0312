// The flight of a suite case: the share of its 900 Hz physics steps in which neither foot
// touches the floor. A walk has none; a tuned θ that survives by bouncing into short flights
// is running, not walking (docs/walking.md, "Flight in training").
#pragma once

#include "sim/simulation.h"

namespace kw {

class StepFlight {
 public:
  // the contacts of the step just taken
  void record(const Simulation& sim) {
    ++steps_;
    if (!sim.foot_touches(Side::kLeft) && !sim.foot_touches(Side::kRight)) ++airborne_;
  }
  // 0..1; 0 without steps
  double share() const { return steps_ > 0 ? static_cast<double>(airborne_) / steps_ : 0.0; }

 private:
  long steps_ = 0, airborne_ = 0;
};

}  // namespace kw

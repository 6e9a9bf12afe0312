// The optimisation objective (Lee & Kwon 2017 §5, eq. 1; docs/design.md §8), evaluated exactly as
// the optimiser does: 10 s on the reference and 10 s on its mirror (starting on the other foot),
// E = w1·E_balance + w2·E_track + w3·‖θ‖ with w = (2000, 1, 1).
//
// E_balance per half: 0 without a fall, else 1.5 + the fraction of the half left when it fell, so
// any fall makes E > 3000 (the paper's failure threshold) while a full walk with good tracking
// stays well under 2000 (its success threshold). A half stops as soon as it falls.
#pragma once

#include "rollout/rollout.h"

namespace kw {

struct ObjectiveOptions {
  double half_seconds = 10.0;
  double w_balance = 2000.0, w_track = 1.0, w_param = 1.0;
  RolloutOptions rollout;  // its `seconds` is replaced by half_seconds
};

struct ObjectiveResult {
  double E = 0.0, E_balance = 0.0, E_track = 0.0, E_param = 0.0;
  RolloutResult halves[2];  // reference, mirror
  bool fell() const { return halves[0].fell || halves[1].fell; }
};

ObjectiveResult evaluate_objective(const Skeleton& skeleton, const mjModel* model,
                                   const ReferenceMotion& reference, const Theta& theta,
                                   const ObjectiveOptions& options = {});

}  // namespace kw

// The joint-torque figures of a suite case (docs/walking.md, "The robustness suite"): per 900 Hz
// physics step the largest |τ| over the character's internal joint DoFs (hinge torques and ball
// joints' components, N m, as applied after the torque limits), then the peak and the 99th
// percentile of those per-step maxima. The p99 says what the joints carry outside the few
// steps of each impact, which the peak alone hides.
#pragma once

#include <vector>

#include "sim/simulation.h"

namespace kw {

class StepTorques {
 public:
  // the applied torques of the step just taken (qfrc_applied, which the hybrid dynamics writes)
  void record(const Simulation& sim);

  const std::vector<double>& step_maxima() const { return maxima_; }
  double peak() const;  // N m; 0 without steps
  double p99() const;   // N m; 0 without steps

 private:
  std::vector<double> maxima_;
};

// The q-quantile (0..1) of `values`: the nearest-rank value at q (n − 1); 0 for none.
double quantile(std::vector<double> values, double q);

}  // namespace kw

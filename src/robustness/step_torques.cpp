#include "robustness/step_torques.h"

#include <algorithm>
#include <cmath>

namespace kw {

void StepTorques::record(const Simulation& sim) {
  const mjData* d = sim.data();
  double largest = 0.0;
  for (int i : sim.internal_dofs()) largest = std::max(largest, std::abs(d->qfrc_applied[i]));
  maxima_.push_back(largest);
}

double StepTorques::peak() const {
  return maxima_.empty() ? 0.0 : *std::max_element(maxima_.begin(), maxima_.end());
}

double StepTorques::p99() const {
  return quantile(maxima_, 0.99);
}

double quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  const size_t k =
      std::min(values.size() - 1,
               static_cast<size_t>(std::lround(q * static_cast<double>(values.size() - 1))));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

}  // namespace kw

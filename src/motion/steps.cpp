#include "motion/steps.h"

#include <algorithm>

namespace kw {

const char* step_type_name(StepType type) {
  switch (type) {
    case StepType::kLeftSwing:
      return "LSWING";
    case StepType::kRightSwing:
      return "RSWING";
    default:
      return "STOP";
  }
}

StepType mirrored(StepType type) {
  if (type == StepType::kLeftSwing) return StepType::kRightSwing;
  if (type == StepType::kRightSwing) return StepType::kLeftSwing;
  return type;
}

std::vector<Step> segment_steps(const FootContacts& contacts, double fps,
                                const StepOptions& options) {
  const int n = static_cast<int>(contacts.left.size());
  // per-frame state: the swinging foot, or STOP for double support; a flight frame (no foot
  // down, as in noisy captures) keeps the previous state
  std::vector<StepType> state(n, StepType::kStop);
  for (int f = 0; f < n; ++f) {
    const bool l = contacts.left[f], r = contacts.right[f];
    if (l && r)
      state[f] = StepType::kStop;
    else if (l)
      state[f] = StepType::kRightSwing;
    else if (r)
      state[f] = StepType::kLeftSwing;
    else
      state[f] = f > 0 ? state[f - 1] : StepType::kStop;
  }
  // runs of equal state
  std::vector<Step> runs;
  for (int f = 0; f < n; ++f) {
    if (runs.empty() || runs.back().type != state[f])
      runs.push_back({state[f], f, f + 1});
    else
      runs.back().end = f + 1;
  }
  // short double support joins the following single support
  std::vector<Step> steps;
  const int min_ds = static_cast<int>(options.min_double_support * fps + 0.5);
  for (size_t i = 0; i < runs.size(); ++i) {
    Step s = runs[i];
    if (s.type == StepType::kStop && s.length() < min_ds && i + 1 < runs.size()) {
      runs[i + 1].start = s.start;
      continue;
    }
    if (!steps.empty() && steps.back().type == s.type)
      steps.back().end = s.end;
    else
      steps.push_back(s);
  }
  // a first swing shorter than the next of its side began before the clip: its phase counts from
  // where it would have begun (a capture that starts as a foot lands)
  if (steps.size() >= 3 && steps[0].type != StepType::kStop && steps[2].type == steps[0].type)
    steps[0].lead_in = std::max(0, steps[2].length() - steps[0].length());
  return steps;
}

double Step::phase(int k) const {
  const double t = static_cast<double>(k - start + lead_in) / std::max(1, length() + lead_in);
  return std::clamp(t, 0.0, 1.0);
}

}  // namespace kw

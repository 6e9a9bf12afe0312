#include "robustness/training_suite.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "robustness/suite_cases.h"

namespace kw {

std::vector<SuiteCase> training_suite_cases(const TrainingPushes& pushes,
                                            const std::vector<double>& crouches_m) {
  SuiteConfig c;
  // a long plain walk: a θ that walks every perturbed case but not a stable cycle is no gain
  // (a third round without it fell in the 120 s walk at 30.5 s, docs/walking.md)
  c.base_seconds = 40.0;
  c.offset_magnitudes_m = {0.02};
  c.offset_seconds = 8.0;
  c.push_forces_n = pushes.forces_n;
  c.push_phases = pushes.phases;
  c.push_walk_on_s = 3.0;
  c.frictions = {0.7, 1.2};
  c.stiffness_factors = {};
  c.contact_seconds = 8.0;
  std::vector<SuiteCase> cases;
  // the upper-body and other-reference cases are the standard suite's
  for (SuiteCase& s : make_suite_cases(c)) {
    if (s.group == "base") s.name = "base_40s";  // not the standard suite's 120 s walk
    if (s.group == "base" || s.group == "offset" || s.group == "push" || s.group == "contact")
      cases.push_back(std::move(s));
  }
  for (double crouch : crouches_m) {
    SuiteCase s;
    s.name = "crouch_" + std::to_string(std::lround(crouch * 100.0)) + "cm";
    s.group = "offset";
    s.length_s = c.offset_seconds;
    s.p_offset.y = -crouch;
    cases.push_back(std::move(s));
  }
  return cases;
}

double training_suite_score(const SuiteWorld& world, const std::vector<SuiteCase>& cases,
                            const Theta& theta, double base_peak_torque_nm, double flight_score) {
  double score = 0.0;
  for (const SuiteCase& c : cases) {
    const CaseResult r = run_suite_case(world, c, &theta);
    if (r.fell) score += 1000.0 * (1.0 + (1.0 - r.walked_s / std::max(r.length_s, 1e-9)));
    if (base_peak_torque_nm > 0.0 && c.group == "base")
      score += kPeakTorqueScore * std::max(0.0, r.peak_torque_nm - base_peak_torque_nm);
    if (!r.fell) score += flight_score * 100.0 * r.airborne_share;
  }
  return score;
}

}  // namespace kw

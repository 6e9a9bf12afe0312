#include "robustness/training_suite.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "character/character.h"
#include "performer/performance_script.h"
#include "robustness/suite_cases.h"

namespace kw {
namespace {

PerformanceKey key(double t, double lean_left, double lean_forward, double arm_raise_left = 0.0) {
  PerformanceKey k;
  k.t = t;
  k.lean_left = lean_left;
  k.lean_forward = lean_forward;
  k.arm_raise_left = arm_raise_left;
  return k;
}

}  // namespace

std::vector<PerformanceKey> training_lean_keys(double scale, bool mirrored) {
  // after the 1.5 s calibration stand: right 18 degrees, left 10, forward 15, left 18 with the
  // left arm half raised, back 8 and right 10 together, upright; each reached in 1 s and held
  // 1-1.5 s (the suite's routine leans 15 degrees left first, holds 1 s, and repeats)
  std::vector<PerformanceKey> keys{key(0, 0, 0),         key(1.5, 0, 0),     key(2.5, -18, 0),
                                   key(4.0, -18, 0),     key(5.0, 10, 0),    key(6.0, 10, 0),
                                   key(7.0, 0, 15),      key(8.0, 0, 15),    key(9.0, 18, 0, 60),
                                   key(10.5, 18, 0, 60), key(11.5, -10, -8), key(12.5, -10, -8),
                                   key(13.5, 0, 0),      key(15.0, 0, 0)};
  for (PerformanceKey& k : keys) {
    k.lean_left *= mirrored ? -scale : scale;
    k.lean_forward *= scale;
    if (mirrored) std::swap(k.arm_raise_left, k.arm_raise_right);
  }
  return keys;
}

std::vector<PerformanceKey> training_squat_keys(double scale) {
  const auto down = [scale](double t, double drop, double lean_forward) {
    PerformanceKey k = key(t, 0, lean_forward);
    k.pelvis_drop = drop * scale;
    return k;
  };
  return {key(0, 0, 0),         key(1.5, 0, 0),       down(2.5, 0.08, 0), down(4.0, 0.08, 0),
          key(5.0, 0, 0),       down(6.5, 0.15, 0),   down(8.0, 0.15, 0), key(9.5, 0, 0),
          down(10.5, 0.12, 10), down(12.0, 0.12, 10), key(13.5, 0, 0),    key(15.0, 0, 0)};
}

namespace {

// a scripted person as a performance case in memory, trunk and arms copied (and the knees with
// `knee_bend`)
SuiteCase performance_case(const Skeleton& sk, const std::string& name,
                           const std::vector<PerformanceKey>& keys, bool knee_bend) {
  auto perf = std::make_shared<Performance>();
  perf->frames = render_performance_keys(sk, keys);
  perf->format = "routine";
  perf->source = name;
  SuiteCase s;
  s.name = name;
  s.group = "upper_body";
  s.kind = CaseKind::kPerformance;
  s.length_s = perf->frames.size() / kPoseRateHz;
  s.performance = std::move(perf);
  s.knee_bend = knee_bend;
  return s;
}

}  // namespace

std::vector<SuiteCase> training_suite_cases(const TrainingPushes& pushes,
                                            const std::vector<double>& crouches_m, bool lean,
                                            bool squat) {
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
  // three leans: one passes or falls by a hair (a θ 0.1 % from the default walks the plain one
  // the default falls in), three together weigh how far a lean is held
  if (lean) {
    const Skeleton sk = make_character();
    cases.push_back(performance_case(sk, "training_lean", training_lean_keys(1.0, false), false));
    cases.push_back(
        performance_case(sk, "training_lean_mirrored", training_lean_keys(1.15, true), false));
    cases.push_back(
        performance_case(sk, "training_lean_x1.3", training_lean_keys(1.3, false), false));
  }
  if (squat) {
    const Skeleton sk = make_character();
    cases.push_back(performance_case(sk, "training_squat", training_squat_keys(1.0), true));
    cases.push_back(performance_case(sk, "training_squat_x1.15", training_squat_keys(1.15), true));
  }
  return cases;
}

double training_suite_score(const SuiteWorld& world, const std::vector<SuiteCase>& cases,
                            const Theta& theta, double base_peak_torque_nm, double flight_score) {
  double score = 0.0;
  for (const SuiteCase& c : cases) {
    const CaseResult r = run_suite_case(world, c, &theta);
    if (r.fell) score += 1000.0 * (1.0 + (1.0 - r.walked_s / std::max(r.length_s, 1e-9)));
    if (r.stalled) score += 1000.0;  // standing or marching on the spot is not walking
    if (base_peak_torque_nm > 0.0 && c.group == "base")
      score += kPeakTorqueScore * std::max(0.0, r.peak_torque_nm - base_peak_torque_nm);
    if (!r.fell) score += flight_score * 100.0 * r.airborne_share;
  }
  return score;
}

}  // namespace kw

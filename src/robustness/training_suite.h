// A training suite for tuning θ on robustness rather than on one rollout (docs/walking.md,
// "Tuning on a training suite"). CMA-ES on one deterministic rollout finds θ whose trajectory
// happens to survive; scoring θ on many perturbed walks rewards feedback that stabilises. The
// training cases are deliberately not the standard suite's (other offsets, push forces and
// phases, frictions), so the standard suite stays a test of what the tuning did not see.
#pragma once

#include <vector>

#include "performer/performance_script.h"
#include "robustness/case_runner.h"

namespace kw {

// The pushes of the training suite: each force × 0.2 s in each direction at each phase. A θ that
// walks every case scores only its E, so once the defaults are passed a harder set keeps the
// search pulled toward robustness (docs/walking.md, "Harder pushes in training").
struct TrainingPushes {
  std::vector<double> forces_n = {150.0};
  std::vector<double> phases = {0.1, 0.6};
};

// A 40 s plain walk, offsets ±2 cm along each axis (8 s each), the pushes (3 s walked after
// each), frictions 0.7 and 1.2 (8 s): with the default pushes 17 cases, ~170 s of walking.
// Each of `crouches_m` adds a walk of the reference lowered that much (P_y, 8 s): a person's
// knee bend in live play lowers it up to 15 cm (docs/walking.md, "Crouched walks").
// With `lean`, a scripted person leaning their trunk sideways and forward drives the upper body
// for 15 s, three times (training_lean_keys: as written, mirrored × 1.15, × 1.3; not the suite's
// routine, whose mixed performance stays a test):
// a leaning upper body moves the centre of mass as no offset of the reference does while walking
// (docs/walking.md, "The performance case split").
// With `squat`, a scripted person bends their knees while the biped walks, copied with the trunk
// and arms as play copies them (training_squat_keys: as written and × 1.15; not the suite's
// routine): a pelvis that sinks and rises under way is a reference changing as it is walked,
// which no fixed crouched walk trains (docs/walking.md, "Knee bends in training").
std::vector<SuiteCase> training_suite_cases(const TrainingPushes& pushes = {},
                                            const std::vector<double>& crouches_m = {},
                                            bool lean = false, bool squat = false);

// The training lean's keys (performer/performance_script.h), its angles × `scale`, left and right
// swapped if `mirrored`.
std::vector<PerformanceKey> training_lean_keys(double scale = 1.0, bool mirrored = false);

// The training squat's keys: after the calibration stand the pelvis sinks 8 cm, 15 cm, then 12 cm
// with the trunk 10° forward, each reached in 1–1.5 s, held 1.5 s and risen from; depths ×
// `scale`.
std::vector<PerformanceKey> training_squat_keys(double scale = 1.0);

// Σ over the cases of 1000 · (1 + the share of the case left) for each fall, 1000 for a case
// that stalled (case_runner.h, kMinPace), 0 for a case walked to its end: below 1000 only if
// every case walks; each case walked with `theta`. With
// `base_peak_torque_nm` > 0 the plain walk also scores kPeakTorqueScore per N·m its peak joint
// torque exceeds that (issue 17's 400 N·m): once every case walks, the search is still pulled
// toward the torques a person's joints give.
// With `flight_score` > 0 every case walked also scores that per percent of its steps in the air
// (StepFlight): a walk has no flight, and a search that can survive by bouncing will.
inline constexpr double kPeakTorqueScore = 5.0;  // per N·m: 100 N·m over weighs half a fall
double training_suite_score(const SuiteWorld& world, const std::vector<SuiteCase>& cases,
                            const Theta& theta, double base_peak_torque_nm = 0.0,
                            double flight_score = 0.0);

}  // namespace kw

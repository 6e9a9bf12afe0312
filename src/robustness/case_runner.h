// Running one robustness-suite case (suite_cases.h): the walker (rollout/walker.h) or, for a
// performance, the live loop (live/play_session.h), under the controller and θ of the walk being
// measured, until the case's length or the first fall.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "character/mjcf.h"
#include "params/param_table.h"
#include "robustness/suite_cases.h"
#include "rollout/rollout.h"
#include "sim/mujoco_model.h"

namespace kw {

// What every case shares: the walk being measured and its controller. Immutable while the suite
// runs; the cases read it from several threads.
struct SuiteWorld {
  Skeleton skeleton;
  MjcfOptions world = default_mjcf_options();  // the contact cases vary this
  ModelPtr model;                              // compiled from `world`
  // the reference of the base case (already modulated at p and mirrored, as `walk` has it)
  std::shared_ptr<const ReferenceMotion> reference;
  Motion base_walk;  // the unmodulated walk that the offset cases modulate
  ModulationParams p;
  bool mirror = false;
  Theta theta;  // θ at p
  // with a parameter table: θ of an offset case is its blend at that case's P, and the live
  // loop blends at P_cur (as `walk --params` and `play --params` do); null: `theta` everywhere
  std::shared_ptr<const ParamTable> table;
  // controller settings, tracking gains, torque limits, fall rules; seconds, push and on_frame
  // are the cases' own and ignored
  RolloutOptions rollout;
};

struct CaseResult {
  std::string name, group;
  double length_s = 0.0;  // s the case was to walk
  double walked_s = 0.0;  // s simulated before the fall, or length_s
  bool fell = false;
  std::string fall_reason;
  bool skipped = false;  // not run (e.g. a file is absent)
  std::string skip_reason;
  double peak_torque_nm = 0.0;  // largest |τ| of any joint DoF in any step
  double p99_torque_nm = 0.0;   // 99th percentile over the steps of each step's largest |τ|
  long torque_limit_hits = 0;   // joint-steps clamped at the torque limit
  double push_start_s = -1.0;   // push cases: simulated time the push began (-1: never)
  double airborne_share = 0.0;  // share of the steps with neither foot on the floor
  // progress: the pelvis's travel along its own heading, summed per frame (sway cancels,
  // marching on the spot adds nothing), and that over the reference's mean speed times walked_s;
  // the heading at the end less the one at the start, rad in (−π, π] (a walk that turned round)
  double distance_m = 0.0;
  double heading_change_rad = 0.0;
  double pace = 0.0;
  bool stalled = false;  // did not fall, but made less than kMinPace of the reference's progress
  // each 900 Hz step's largest |τ| (the suite pools them); not printed
  std::vector<double> step_torques;
};

// A case that does not fall but covers less than this share of the distance its reference
// walks in the same time has not walked: it stood, shuffled or marched on the spot
inline constexpr double kMinPace = 0.5;

// Runs `c` in `world` (with `theta`, if given, in place of the world's θ and table: a tuner's
// candidate). Thread-safe for distinct cases; deterministic. A missing or unreadable file of the
// case gives a skipped result with the reason.
CaseResult run_suite_case(const SuiteWorld& world, const SuiteCase& c,
                          const Theta* theta = nullptr);

}  // namespace kw

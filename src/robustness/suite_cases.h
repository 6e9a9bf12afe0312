// The cases of the standard robustness suite (issue 16; docs/walking.md, "The robustness suite"):
// one fixed list of walks that every later change to the controller, contact model, reference
// or parameter table is measured against. This file only lists them; suite_runner.h runs one.
//
// Groups and what each case changes from the plain walk:
//   base        the walk itself, long enough to show a stable cycle rather than a lucky 20 s;
//   offset      the reference modulated at P + an offset along one axis (docs/design.md §7);
//   push        one named push at the chest, started at a phase of a step;
//   contact     the floor's friction, or the contact stiffness (MuJoCo's solref time constant);
//   upper_body  the upper body held still, or driven by a performance through the live loop;
//   reference   the CMU walk as the reference (skipped when the shared data is absent).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/conventions.h"
#include "input/performance.h"
#include "reference/modulated_reference.h"

namespace kw {

// Every tunable of the suite, with its unit. The defaults are the standard suite; tests shorten
// the lengths.
struct SuiteConfig {
  double base_seconds = 120.0;  // s, the plain walk

  // offsets of P (m) along each axis, each with both signs; each offset case walks this long
  std::vector<double> offset_magnitudes_m = {0.001, 0.01, 0.03};
  double offset_seconds = 20.0;  // s

  // pushes at the chest's centre of mass, in the walker's heading frame at the push
  std::vector<double> push_forces_n = {50.0, 100.0, 200.0, 350.0};  // N (SIMBICON's 350 N)
  double push_duration_s = 0.2;                                     // s
  // the push starts when the controller's step phase first reaches one of these (0: a new step)
  // after push_settle_s of walking
  std::vector<double> push_phases = {0.0, 0.25, 0.5, 0.75};
  double push_settle_s = 3.0;    // s of walking before a push may start
  double push_max_wait_s = 2.0;  // s after that in which the phase must come (a step is ~0.5 s)
  double push_walk_on_s = 5.0;   // s walked after the push has ended

  std::vector<double> frictions = {0.5, 0.8, 1.5};  // sliding friction coefficients
  // contact stiffness factors; stiffness ∝ 1/timeconst², so timeconst × 1/√factor
  std::vector<double> stiffness_factors = {0.5, 2.0};
  double contact_seconds = 20.0;  // s

  double still_upper_body_seconds = 20.0;  // s
  // a performance that drives the upper body through the live loop (`kw play`'s path), walked
  // for its whole length
  std::string performance_file;
  // the CMU walk as the reference; skipped (with the reason) when the file is absent
  std::string cmu_reference_file;
  double cmu_seconds = 20.0;  // s

  int threads = 0;  // cases run in parallel on this many threads; ≤ 0: every hardware thread
};

// The standard suite's config: the defaults above, the project's data/performances/mixed.csv
// and the shared folder's CMU walk (../shared/data/mocap/cmu_02_01_walk.bvh).
SuiteConfig default_suite_config();

enum class CaseKind {
  kWalk,            // the controller tracking a reference, nothing else
  kPush,            // a walk with one push
  kStillUpperBody,  // upper-body joints held at the reference's first frame
  kPerformance,     // the live loop with a performance file
  kOtherReference,  // a walk tracking another BVH file's walk
};

// A push case's push.
struct CasePush {
  std::string direction;                  // "forward", "back", "left" or "right"
  Vec3 heading_direction = Vec3::Zero();  // in the heading frame: x forward, y left
  double force_n = 0.0;                   // N
  double duration_s = 0.0;                // s
  double phase = 0.0;                     // step phase at which it starts (0..1)
  double settle_s = 0.0;                  // s walked before it may start
  double max_wait_s = 0.0;                // s after settle_s in which the phase must come
  double walk_on_s = 0.0;                 // s walked after it has ended
};

// One case: what it changes from the plain walk.
struct SuiteCase {
  std::string name;   // unique, e.g. "push_left_100N_phase0.50"
  std::string group;  // base, offset, push, contact, upper_body, performance, reference
  CaseKind kind = CaseKind::kWalk;
  double length_s = 0.0;          // s to walk (push cases: nominal; the push's timing decides)
  ModulationParams p_offset;      // added to the suite's P (offset cases)
  CasePush push;                  // push cases
  double friction = 0.0;          // > 0: every geom's sliding friction (MuJoCo takes a pair's max)
  double stiffness_factor = 1.0;  // contact stiffness × this
  std::string reference_file;     // kOtherReference: the BVH file
  std::string performance_file;   // kPerformance: the input file
  // kPerformance: the input in memory instead of a file (the training suite's scripted lean)
  std::shared_ptr<const Performance> performance;
  bool knee_bend = false;  // kPerformance: the person's knee bend copied too (the walk
                           // lowered by their pelvis height), not only the upper body
};

// The four push directions in the heading frame, in the order the summary reports them.
const std::vector<std::string>& push_directions();

// The suite's cases in a fixed order (the long base walk first, so it starts at once on a
// thread): base, offsets (x, y, z; − then +; by magnitude), pushes (by direction, force, phase),
// contact, upper body, reference.
std::vector<SuiteCase> make_suite_cases(const SuiteConfig& config);

}  // namespace kw

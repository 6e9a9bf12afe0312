// Deciding that a simulated biped has fallen, or that its simulation has diverged
// (docs/design.md §8, "A fall"; STYLE "a diverged simulation is detected and reported as a fall,
// not a crash").
//
// Checked in this order, the first that applies is reported:
//   1. a NaN or infinity in qpos, qvel or qacc;
//   2. a MuJoCo warning raised since the last reset (bad qpos/qvel/qacc, which MuJoCo answers by
//      resetting the state, a full contact or constraint list, a singular inertia; not a viewer's
//      full scene);
//   3. a joint speed or root speed of the character above FallOptions::max_speed;
//   4. the pelvis below a fraction of its standing height;
//   5. a character geom other than the feet touching the floor.
#pragma once

#include <string>

#include "sim/simulation.h"

namespace kw {

struct FallOptions {
  // the pelvis (root frame origin) may not sink below this fraction of its standing height
  // (standing_pelvis_height, 0.924 m for the default character)
  double min_pelvis_height_fraction = 0.6;
  // largest |qvel| entry allowed: rad/s for joint rates, m/s for the root's linear velocity
  double max_speed = 100.0;
  bool non_foot_contact_is_fall = true;  // any body but the feet touching the floor
  bool mujoco_warning_is_fall = true;    // any MuJoCo warning since the last reset
};

inline FallOptions default_fall_options() {
  return {};
}

enum class FallReason {
  kNone,
  kNonFinite,       // NaN or infinity in the state or its acceleration
  kMujocoWarning,   // MuJoCo raised a warning (it resets the state on bad numbers)
  kExcessiveSpeed,  // a velocity above max_speed
  kPelvisLow,       // pelvis below min_pelvis_height_fraction of its standing height
  kBodyContact,     // a body other than the feet touches the floor
};

struct FallCheck {
  bool fell = false;
  FallReason reason = FallReason::kNone;
  std::string text;  // what happened, e.g. "pelvis at 0.41 m, below 0.55 m"; empty if no fall

  explicit operator bool() const { return fell; }
};

// Height of the root (pelvis) frame above the floor when the character stands in its rest pose
// with flat feet, m: the leg's joint offsets plus the flat-foot ankle height.
double standing_pelvis_height(const Skeleton& skeleton);

// Whether `sim` has fallen. Reads the state only; safe on any state, however bad.
FallCheck check_fall(const Simulation& sim, const FallOptions& options = default_fall_options());

// a short name of the reason ("none", "non-finite", ...)
const char* fall_reason_name(FallReason reason);

}  // namespace kw

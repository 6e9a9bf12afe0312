// Compliant legs on the floor (docs/walking.md, "A compliant loaded leg"): while a foot touches
// the floor, its leg's hip, knee and ankle realise their desired accelerations only through an
// apparent inertia k (sim/hybrid_dynamics.h, JointCompliance), around the slow torque τ̄ the joint
// has been applying (its torque low-passed with time constant T). A leg on the floor is otherwise
// a rigid strut from the floor to the pelvis: a heel strike or a posture one frame off the
// reference's throws the whole body (the open-loop bounce, docs/walking.md). Swing legs and the
// upper body stay prescribed.
#pragma once

#include <string>

#include "character/character.h"
#include "sim/hybrid_dynamics.h"

namespace kw {

struct LegComplianceSettings {
  // apparent inertia per joint of a leg on the floor, kg m² (0: prescribed, the default)
  double hip = 0.0, knee = 0.0, ankle = 0.0;
  // time constant of τ̄, the low-passed torque the compliant joint yields around, s
  double torque_time_constant = 0.05;
  // only the swing leg (the trailing foot still on the floor early in a step), the stance leg
  // prescribed
  bool swing_leg_only = false;
  // with swing_leg_only: the stance leg too, for this long after its foot touches down, s (the
  // heel strike's impact then meets a yielding leg, not a strut; 0: never)
  double touchdown_s = 0.0;
  // the swing leg turns compliant already once its sole is this close to the floor, m (0: only
  // from the step after it touches). Compliance follows the contact state of the step before, so
  // otherwise the heel strike's first contact step meets a leg whose accelerations are all
  // prescribed: the floor then stops the whole body at the heel (~1.2 kN, hip ~0.9 kN m within
  // one step, docs/walking.md "The first contact step")
  double before_touchdown_m = 0.0;
  // with swing_leg_only: the stance ankle's pitch too, with this apparent inertia, kg m², while
  // its foot touches the floor (0: prescribed). A prescribed ankle cannot let the floor turn the
  // foot: an ankle target a few degrees off the floor's plane (rule 6 tilting the stance foot
  // with the velocity error) turns the whole body about the foot instead, rolling it onto the
  // heel late in stance; the body drops and lands on both feet at ~3.5 body weights, ~590 N m on
  // that ankle's pitch. The roll stays prescribed: rule 6's coronal part is the lateral balance
  // (docs/walking.md, "A yielding stance ankle")
  double stance_ankle_pitch = 0.0;
  bool enabled() const {
    return hip > 0.0 || knee > 0.0 || ankle > 0.0 || stance_ankle_pitch > 0.0;
  }
};

// "HIP,KNEE,ANKLE[,T][,swing[:TD]][,before:M][,stance-ankle-pitch:K]" (the command line's
// --compliance); throws InputError on anything but finite inertias in [0, 1e4] kg m²,
// 1 ms <= T <= 10 s, 0 <= TD <= 1 s, 0 <= M <= 0.1 m and K in [0, 1e4] kg m² with ',swing'
LegComplianceSettings parse_leg_compliance(const std::string& text);

class LegCompliance {
 public:
  LegCompliance(const Simulation& sim, const LegComplianceSettings& settings);

  // This physics step's compliance: the legs whose feet touch the floor now, or swing within
  // before_touchdown_m of it (with swing_leg_only: the swing leg's, `swing` 0 left, 1 right, -1
  // none, the stance leg's within touchdown_s of its touchdown, and the stance ankle's pitch with
  // stance_ankle_pitch).
  const JointCompliance& before_step(const Simulation& sim, int swing);
  // τ̄ follows the torques the step applied (every internal DoF, prescribed or not, so a joint
  // turning compliant starts from its own torque)
  void after_step(const Eigen::VectorXd& torques, double timestep);
  void reset();

  const LegComplianceSettings& settings() const { return settings_; }

 private:
  LegComplianceSettings settings_;
  JointCompliance compliance_;
  struct LegDofs {
    int hip, knee, ankle;  // first DoF of each joint
    int hip_count, knee_count, ankle_count;
  };
  LegDofs legs_[2];
  bool started_ = false;
  bool touching_[2] = {true, true};     // each foot on the floor in the last step
  double touchdown_[2] = {-1e9, -1e9};  // simulated time each foot last touched down, s
};

}  // namespace kw

// The data-driven walking controller (Lee, Kim & Lee 2010, "Data-Driven Biped Control";
// docs/design.md §5) that the paper's lower body uses (Lee & Kwon 2017 §3): per 30 Hz frame it
// takes the reference frame of the current step and modifies it by feedback rules into the target
// pose that the joint-level tracking (sim/) follows at 900 Hz.
//
// Steps follow the reference's segmentation. A swing step ends at the swing foot's touchdown once
// its phase passes touchdown_phase (contact-timing synchronisation); the difference from the
// reference's step end accumulates in the timing offset, and a reference step that ends before
// touchdown is extended. The next step is stitched onto the last target pose.
#pragma once

#include <functional>
#include <memory>

#include "controller/feedforward_mends.h"
#include "controller/simulated_frame.h"
#include "controller/theta.h"
#include "reference/reference_motion.h"

namespace kw {

struct ControllerSettings {
  FeedforwardMends mends;            // legacy: none
  double touchdown_phase = 0.7;      // a swing may end at touchdown once t exceeds this
  int max_extension_frames = 15;     // a step extended this long (0.5 s) ends anyway
  double push_off_gain = 0.0;        // K_stp_pos, rad per m (rule 5; off in the baseline)
  double push_off_phase = 0.6;       // push-off acts over this first part of a step
  bool stance_ankle_uses_g = false;  // rule 6 weight: g(t) instead of h(t)
  // rule 2 weight: h(t) as the 2010 controller has it (docs/design.md §5), or (false) 1 over the
  // whole step, so the stance hip servoes the pelvis from touchdown on; measured better
  // (docs/walking.md)
  bool stance_hip_ramp = false;
  // rule 1/6: the stance foot's target is realised under slerp(simulated shin, reference shin, w)
  double stance_ankle_shin_blend = 0.5;
  // heading: the swing hip twists the leg toward the heading goal by this fraction of the yaw
  // error per step, at most heading_max_turn rad. Nothing else holds the walking direction (a
  // still upper body lets the walk turn by ~20 degrees a second), but with the baseline θ any
  // gain from 0.05 up makes the 20 s evaluation fall at 4.7 s (docs/walking.md), so it is off
  double heading_gain = 0.0;
  double heading_max_turn = 0.2;
  // stance leg for pelvis height: the stance leg's length is set so that the pelvis stands as high
  // above the stance ankle as the reference's does, instead of by the reference's knee angle (a
  // leg placed more upright than the reference's launches the body when its knee extends,
  // docs/walking.md); 0 off, else the fraction of the height error corrected
  double stance_height_servo = 0.0;
  // rule 1 aims the stance foot flat on the floor (the reference's yaw only) instead of at the
  // reference's orientation: a box foot rolling over its front edge in terminal stance leaves the
  // body a passive pendulum about that edge (docs/walking.md)
  bool flat_stance_foot = false;
  // while a step is extended past its reference end, the swing hip holds its last reference
  // angle instead of swinging on at constant rate (a late touchdown otherwise carries the foot
  // ever further forward: the body falls back into a split, docs/walking.md)
  bool extension_holds_swing_hip = false;
  // the sagittal part of v_d is the reference step's mean forward velocity, not the frame's: a
  // reference whose pelvis surges within each step (the base walk: 0.72-1.93 m/s) gives the
  // frame's v_d a swing of +-0.6 m/s that the simulated body, moving at 1.0-1.3 m/s, never
  // follows, so the velocity error is mostly the reference's surge and rule 3 cannot weigh it
  // (docs/walking.md, "The shipped default")
  bool mean_step_velocity = false;
  // rule 4 raises the swing ankle only once the swing foot has left the floor: a captured walk's
  // swing step begins in double support (the CMU walk: about four frames, the swing foot still
  // pushing off), and its mid-swing lift then shortens a loaded leg and sinks the body
  // (docs/walking.md, "Captured walks on a rigid foot")
  bool swing_lift_airborne = false;
  // rule 3's coronal part fades in over the swing as √h(t) rather than h(t): the sideways step
  // is asked for while the leg still has time to reach it. With h the target moved out only in
  // the swing's last quarter, at ~1 m/s, and after a 200 N push the foot landed 0.11–0.15 m short
  // of it (docs/walking.md, "Progress, heading and the lateral pushes")
  bool early_coronal_placement = false;
};

// The legacy controller with every feed-forward mend on.
inline ControllerSettings mended_controller_settings() {
  ControllerSettings s;
  s.mends = FeedforwardMends::all();
  return s;
}

// What the joint tracking feeds forward around the frame being tracked (rates by differences of
// prev, cur and next; sim/joint_tracking.h), and how much of it each body gets.
struct Feedforward {
  Pose prev, cur, next;
  std::vector<double> weight;  // per skeleton body, 0..1
};

// The controller's state after an update, for logs, objectives and viewers.
struct ControllerStatus {
  StepType step = StepType::kStop;
  double phase = 0.0;                  // t of the current step
  int reference_frame = 0;             // frame of the endless reference being tracked
  int timing_offset = 0;               // frames: accumulated (reference end - touchdown)
  int extended_frames = 0;             // frames the current step has been extended
  Vec3 velocity_error = Vec3::Zero();  // Δv in the heading frame (x sagittal, y coronal)
  Vec3 position_error = Vec3::Zero();  // Δd in the heading frame
  double swing_lift = 0.0;             // δ of rule 4, m (negative: stance ankle raised)
};

class WalkingController {
 public:
  WalkingController(const Skeleton& skeleton, std::shared_ptr<const ReferenceMotion> reference,
                    ControllerSettings settings = {});

  // Starts tracking at a reference frame; the heading goal becomes the simulated heading at the
  // first update.
  void reset(int reference_frame = 0);
  // The direction to walk in: yaw about up, rad (world).
  void set_heading_goal(double yaw) {
    heading_goal_ = yaw;
    have_heading_goal_ = true;
  }

  // An edit applied to every reference frame before the feedback rules (live input replaces the
  // upper body with the person's and bends the knees, docs/design.md §9); empty for none.
  void set_reference_edit(std::function<void(Pose&)> edit) { edit_ = std::move(edit); }
  // That edit applied to a pose of the reference (a reset starts on the edited pose).
  void edit_reference(Pose& pose) const {
    if (edit_) edit_(pose);
  }

  // One 30 Hz frame: the target pose for the next frame interval, in the reference's own frame
  // (only its joint rotations are tracked; the root is unactuated).
  const Pose& update(const SimulatedFrame& sim, const Theta& theta);

  // The unmodified reference pose of the frame last tracked (the one E_track compares with).
  const Pose& reference_pose() const { return reference_now_; }
  const Pose& target_pose() const { return target_; }
  const ControllerStatus& status() const { return status_; }
  // the feed-forward of the frame last tracked; its prev, mended, is also what v_d and E_track's
  // reference velocity are measured against
  const Feedforward& feedforward() const { return feedforward_; }
  // the reference frame v_d of the frame last tracked was measured from: in an extension under
  // extension_rates or extension_velocity the extension's own previous frame
  const Pose& previous_pose() const { return previous_; }
  const ControllerSettings& settings() const { return settings_; }
  const ReferenceMotion& reference() const { return *reference_; }

 private:
  void begin_step(int frame);
  Pose extended_pose(int frames_past_end) const;
  Pose timeline_frame(int k) const;  // the reference at k, extrapolated before frame 0 if mended
  void update_feedforward();
  Pose stitched(const Pose& base, double t) const;
  void apply_feedback(Pose& target, const SimulatedFrame& sim, const Theta& theta, double t);

  const Skeleton& skeleton_;
  std::shared_ptr<const ReferenceMotion> reference_;
  ControllerSettings settings_;

  Step step_;         // current step on the endless reference timeline
  int frame_ = 0;     // reference frame to track next
  int extended_ = 0;  // frames past the reference step's end
  Pose previous_;     // v_d's predecessor (previous_pose())
  int timing_offset_ = 0;
  std::vector<Quat> stitch_;  // per-joint displacement faded out over the step
  double swing_error_prev_ = 0.0;
  bool have_prev_error_ = false;
  double touchdown_lead_ref_ = 0.0, touchdown_lead_sim_ = 0.0;  // L of rule 5
  bool fresh_ = true;                                           // no target yet
  double heading_goal_ = 0.0;
  bool have_heading_goal_ = false;
  std::function<void(Pose&)> edit_;
  Pose reference_now_, target_;
  Feedforward feedforward_;
  ControllerStatus status_;
};

// The foot that swings in a step (-1 for STOP) and the one that stands: 0 left, 1 right.
int swing_side(StepType type);

}  // namespace kw

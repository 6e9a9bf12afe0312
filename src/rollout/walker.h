// The walking biped, one 30 Hz control frame at a time (docs/design.md §5, §6, §9): the walking
// controller's target pose, then 30 physics steps of desired accelerations and hybrid-dynamics
// torques. The one loop behind rollouts, objectives, live play and the games; only named pushes
// act from outside.
#pragma once

#include <functional>
#include <memory>

#include "rollout/rollout.h"

namespace kw {

class Walker {
 public:
  // `skeleton`, `model` and the reference must outlive the walker. Starts upright on the
  // reference at options.start_frame.
  Walker(const Skeleton& skeleton, const mjModel* model,
         std::shared_ptr<const ReferenceMotion> reference, const RolloutOptions& options = {});

  // Starts over upright on the reference at `start_frame`, moving with it; with `place`, the
  // start pose is turned by `yaw` (rad, about up) and moved so its pelvis is horizontally at
  // `place` (a reset after a fall continues from where the biped lay).
  void reset(int start_frame, const Vec3* place = nullptr, double yaw = 0.0);

  // An edit of each reference frame before the feedback rules (live input: the person's upper
  // body and knee bend, docs/design.md §9); empty for none.
  void set_reference_edit(std::function<void(Pose&)> edit) {
    controller_.set_reference_edit(std::move(edit));
  }

  // One 30 Hz frame with feedback parameters θ; `mid_frame`, if given, runs halfway through its
  // physics steps (viewers stream at 60 Hz).
  WalkerFrame step(const Theta& theta, const std::function<void()>& mid_frame = {});

  // A named push from outside (the viewer's push button): `force` (N, world) at the chest for
  // `seconds` from now, on top of any scheduled push.
  void push_once(const Vec3& force, double seconds);

  // Runs after every physics step (900 Hz) with the simulation, e.g. for a game to see every
  // contact of its objects, however brief; reads only. Empty for none.
  void set_step_observer(std::function<void(const Simulation&)> observer) {
    step_observer_ = std::move(observer);
  }

  const Simulation& simulation() const { return sim_; }
  Simulation& simulation() { return sim_; }
  const WalkingController& controller() const { return controller_; }
  // horizontal yaw of the simulated pelvis's heading, rad
  double heading_yaw() const;

 private:
  const Skeleton& skeleton_;
  const mjModel* model_;
  std::shared_ptr<const ReferenceMotion> reference_;
  RolloutOptions options_;
  Simulation sim_;
  WalkingController controller_;
  HybridDynamics dynamics_;
  LegCompliance compliance_;
  Eigen::VectorXd qacc_;
  TrackingTarget moved_;  // the frame's target moved on to the physics step's time
  int chest_ = 0;
  int frame_ = 0;  // control frames since the last reset
  Vec3 root_prev_ = Vec3::Zero();
  Vec3 push_force_ = Vec3::Zero();
  double push_until_s_ = -1.0;
  std::function<void(const Simulation&)> step_observer_;
};

}  // namespace kw

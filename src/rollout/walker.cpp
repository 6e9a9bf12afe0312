#include "rollout/walker.h"

#include <chrono>
#include <cmath>

#include "character/character.h"
#include "kinematics/foot_geometry.h"
#include "kinematics/forward_kinematics.h"
#include "kinematics/heading.h"

namespace kw {

Walker::Walker(const Skeleton& skeleton, const mjModel* model,
               std::shared_ptr<const ReferenceMotion> reference, const RolloutOptions& options)
    : skeleton_(skeleton),
      model_(model),
      reference_(std::move(reference)),
      options_(options),
      sim_(skeleton, model),
      controller_(skeleton, reference_, options.controller),
      dynamics_(sim_, options.hybrid),
      compliance_(sim_, options.compliance),
      qacc_(model->nv) {
  chest_ = sim_.body_map().body[kChest];
  reset(options.start_frame);
}

void Walker::reset(int start_frame, const Vec3* place, double yaw) {
  const FeedforwardMends& mends = options_.controller.mends;
  Pose start = reference_->frame(start_frame);
  Pose next = reference_->frame(start_frame + 1);
  // mended: the start velocity is the central difference about the start frame (the reference
  // extrapolated before frame 0), legacy the forward difference
  Pose before = !mends.first_frame_rates ? start
                : start_frame > 0        ? reference_->frame(start_frame - 1)
                                         : extrapolate_before(start, next, reference_->frame(2));
  // the reference as the controller tracks it: a reset after a fall in live play starts with
  // the person's knee bend and upper body, not upright against a lowered reference
  for (Pose* p : {&start, &next, &before}) controller_.edit_reference(*p);
  if (place) {
    // turn about the start pelvis, then move it horizontally onto `place`
    const Quat turn(Eigen::AngleAxisd(yaw, kUp));
    const Vec3 pivot = start.root_position;
    for (Pose* p : {&start, &next, &before}) {
      p->root_position = pivot + turn * (p->root_position - pivot);
      p->rotations[kPelvis] = turn * p->rotations[kPelvis];
    }
    const Vec3 shift = horizontal(*place - start.root_position);
    for (Pose* p : {&start, &next, &before}) p->root_position += shift;
  }
  if (mends.start_on_floor) {
    // the lowest sole corner exactly on the floor: neither in the air nor inside it
    const double lift = -lowest_foot_point(skeleton_, forward_kinematics(skeleton_, start));
    for (Pose* p : {&start, &next, &before}) p->root_position.z() += lift;
  }
  if (mends.first_frame_rates)
    sim_.reset(start, before, next, 1.0 / reference_->fps());
  else
    sim_.reset(start, &next, 1.0 / reference_->fps());
  controller_.reset(start_frame);
  compliance_.reset();
  frame_ = 0;
  root_prev_ = sim_.root_position();
  push_until_s_ = -1.0;
}

double Walker::heading_yaw() const {
  const Vec3 f = heading_frame(sim_.root_position(), sim_.body_orientation(kPelvis)).forward();
  return std::atan2(f.y(), f.x());
}

void Walker::push_once(const Vec3& force, double seconds) {
  push_force_ = force;
  push_until_s_ = sim_.time() + seconds;
}

WalkerFrame Walker::step(const Theta& theta, const std::function<void()>& mid_frame) {
  WalkerFrame out;
  const auto control_start = std::chrono::steady_clock::now();
  const double fps = reference_->fps();
  // what the controller sees: the simulated pose, its pelvis velocity over the last frame, foot
  // contacts
  SimulatedFrame seen;
  seen.pose = sim_.pose();
  seen.global = forward_kinematics(skeleton_, seen.pose);
  seen.root_velocity =
      frame_ == 0 ? sim_.root_linear_velocity() : Vec3((sim_.root_position() - root_prev_) * fps);
  root_prev_ = sim_.root_position();
  seen.foot_contact = {sim_.foot_contact(Side::kLeft).touching,
                       sim_.foot_contact(Side::kRight).touching};
  const Pose& target = controller_.update(seen, theta);
  out.control_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - control_start)
          .count();
  const int r = controller_.status().reference_frame;
  const Feedforward& ff = controller_.feedforward();
  const FeedforwardMends& mends = options_.controller.mends;
  const bool mended_velocity = mends.extension_rates || mends.first_frame_rates;
  // E_track's reference velocity over the last frame, from v_d's predecessor (legacy: the frame
  // counter's, none at frame 0; mended: the controller's own timeline's), the feed-forward's
  // under the mended feed-forward
  const Pose& previous = mended_velocity ? ff.prev : controller_.previous_pose();
  const Vec3 reference_velocity =
      (controller_.reference_pose().root_position - previous.root_position) * fps;
  out.track_error = tracking_error(
      skeleton_, seen.pose, controller_.reference_pose(), seen.root_velocity,
      r > 0 || mended_velocity ? reference_velocity : seen.root_velocity, options_.weights);

  // feedforward rates of the tracked motion around this frame (central differences,
  // controller.feedforward()); the feedback and stitching offsets change slowly by comparison
  TrackingTarget tracking = make_tracking_target(skeleton_, ff.prev, ff.cur, ff.next, 1.0 / fps);
  for (int b = 0; b < skeleton_.size(); ++b) {
    tracking.angular_velocity[b] *= ff.weight[b];
    tracking.angular_acceleration[b] *= ff.weight[b];
  }
  const int substeps = static_cast<int>(std::lround(1.0 / (fps * model_->opt.timestep)));
  tracking.pose = target;
  for (int s = 0; s < substeps; ++s) {
    // the target moves on within the frame (RolloutOptions::quadratic_target)
    advance_tracking_target(tracking, s * model_->opt.timestep, options_.quadratic_target, moved_);
    // a named perturbation: a push at the chest, or nothing
    mjData* d = sim_.data();
    const Vec3 push = options_.push.force_at(d->time) +
                      (d->time < push_until_s_ ? push_force_ : Vec3(Vec3::Zero()));
    for (int i = 0; i < 3; ++i) d->xfrc_applied[6 * chest_ + i] = push[i];
    if (mid_frame && s == substeps / 2) mid_frame();
    desired_accelerations(sim_, moved_, options_.gains, qacc_);
    const bool compliant = options_.compliance.enabled();
    const HybridStepResult step = dynamics_.step(
        sim_, qacc_,
        compliant ? &compliance_.before_step(sim_, swing_side(controller_.status().step))
                  : nullptr);
    if (compliant) compliance_.after_step(dynamics_.torques(), model_->opt.timestep);
    out.torque_limit_hits += step.torque_limit_hits;
    Eigen::Index peak_dof = 0;
    const double peak = dynamics_.torques().cwiseAbs().maxCoeff(&peak_dof);
    if (peak > out.peak_torque) {
      out.peak_torque = peak;
      out.peak_torque_dof = static_cast<int>(peak_dof);
      out.peak_torque_time_s = d->time;
    }
    out.newton_iterations = std::max(out.newton_iterations, step.newton_iterations);
    if (options_.measure_floor_force) {
      const FootContact l = sim_.foot_contact(Side::kLeft), r = sim_.foot_contact(Side::kRight);
      out.peak_floor_force = std::max(out.peak_floor_force, l.normal_force + r.normal_force);
      if (!l.touching && !r.touching) ++out.airborne_steps;
      if (l.touching && r.touching) {
        ++out.double_support_steps;
        out.peak_torque_double_support = std::max(out.peak_torque_double_support, peak);
      } else if (l.touching || r.touching) {
        out.peak_torque_single_support = std::max(out.peak_torque_single_support, peak);
      }
    }
    if (step_observer_) step_observer_(sim_);
  }
  ++frame_;
  const FallCheck fall = check_fall(sim_, options_.fall);
  out.fell = fall.fell;
  out.fall_reason = fall.text;
  return out;
}

}  // namespace kw

#include "live/play_session.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "character/character.h"
#include "kinematics/heading.h"

namespace kw {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

bool finite_pose(const PersonPose& p) {
  for (const Vec3& j : p.joints)
    if (!j.allFinite()) return false;
  for (const Quat& q : p.orientation)
    if (!q.coeffs().allFinite()) return false;
  return true;
}

}  // namespace

PlaySession::PlaySession(const Skeleton& skeleton, const mjModel* model,
                         std::shared_ptr<const ReferenceMotion> walk, ThetaSource theta,
                         PlayOptions options)
    : skeleton_(skeleton),
      walk_(walk),
      theta_source_(std::move(theta)),
      options_(std::move(options)),
      walker_(skeleton, model, walk, options_.rollout) {
  walker_.set_reference_edit([this](Pose& reference) { edit_reference(reference); });
}

void PlaySession::edit_reference(Pose& reference) {
  if (!person_ || weight_ <= 0.0) {
    p_raw_ = {};
    p_ = {};
    return;
  }
  const Pose walk = reference;
  Pose performed = reference;
  apply_upper_body(skeleton_, *person_, performed);
  // the person's upper body, by the weight that eases it out when tracking is lost
  const PerformerCopy& copy = options_.copy;
  for (int b = 0; b < skeleton_.size(); ++b) {
    if (!skeleton_.bodies[b].upper_body) continue;
    const bool arm = b == kUpperArmL || b == kForearmL || b == kUpperArmR || b == kForearmR;
    if (arm ? copy.arms : copy.trunk)
      reference.rotations[b] = walk.rotations[b].slerp(weight_, performed.rotations[b]);
  }
  project_to_hinges(skeleton_, reference);
  // the knee bend: the pelvis lowered by the person's offset, feet kept (docs/design.md §9)
  const double p_y = copy.knees ? p_y_ * weight_ : 0.0;
  if (p_y < 0.0) lower_pelvis(skeleton_, reference, -p_y);
  p_raw_ = performance_parameters(skeleton_, reference, walk, p_y);
  p_ = clamp_to_grid(p_raw_);
}

void PlaySession::tick(const PersonFrame* input, const std::function<void()>& mid_frame) {
  const auto t0 = Clock::now();
  const double dt = 1.0 / walk_->fps();
  ++stats_.frames;
  if (input) {
    ++stats_.input_frames;
    if (!calibration_) {
      // the first ~second of standing calibrates; the walk runs unedited meanwhile
      ++stats_.calibration_frames;
      calibrating_.push_back(*input);
      if (calibrating_.back().time_s - calibrating_.front().time_s >=
          options_.calibration.seconds - 0.5 * dt) {
        try {
          calibration_ = calibrate(calibrating_, skeleton_, options_.calibration);
          calibrating_.clear();
        } catch (const std::invalid_argument&) {
          calibrating_.erase(calibrating_.begin());  // not enough of a body yet: slide on
        }
      }
    } else {
      PersonPose pose = person_pose(*input, *calibration_);
      if (pose.upper_body_tracked && finite_pose(pose)) {
        p_y_ = std::clamp(pelvis_offset(pose, *calibration_), -0.2, 0.0);
        person_ = std::move(pose);
        since_good_s_ = 0.0;
      } else {
        ++stats_.tracking_lost_frames;
        since_good_s_ += dt;
      }
    }
  } else {
    ++stats_.input_frames_reused;
    since_good_s_ += dt;
  }
  weight_ = !person_
                ? 0.0
                : std::clamp(1.0 - (since_good_s_ - options_.hold_s) / options_.ease_s, 0.0, 1.0);

  // θ for the P of the last edit (one frame behind: the edit runs inside the controller)
  theta_ = theta_source_.at(p_);
  const double before_step_ms = ms_since(t0);
  last_frame_ = walker_.step(theta_, mid_frame);
  const WalkerFrame& f = last_frame_;
  if (input) stats_.add_latency(before_step_ms + f.control_ms);

  if (person_ && weight_ >= 1.0) {
    const Simulation& sim = walker_.simulation();
    stats_.upper_body_error_deg_sum += upper_body_error_deg(skeleton_, *person_, sim.pose());
    const int r = walker_.controller().status().reference_frame;
    const double offset = sim.root_position().z() - walk_->frame(r).root_position.z();
    stats_.pelvis_offset_error_m_sum += std::abs(offset - p_y_);
    ++stats_.compared_frames;
  }
  stats_.p_sum = {stats_.p_sum.x + p_.x, stats_.p_sum.y + p_.y, stats_.p_sum.z + p_.z};
  stats_.p_abs_max = {std::max(stats_.p_abs_max.x, std::abs(p_.x)),
                      std::max(stats_.p_abs_max.y, std::abs(p_.y)),
                      std::max(stats_.p_abs_max.z, std::abs(p_.z))};
  if (f.fell) {
    ++stats_.falls;
    if (stats_.fall_times_s.size() < PlayStats::kMaxFallTimes)
      stats_.fall_times_s.push_back(stats_.frames / walk_->fps());
    if (stats_.first_fall_reason.empty()) stats_.first_fall_reason = f.fall_reason;
    reset_at_fall();
  }
}

void PlaySession::reset_at_fall() {
  // upright again on the walk's first frame, where the biped lay and facing its way
  const Vec3 at = walker_.simulation().root_position();
  const double yaw = walker_.heading_yaw();
  const double walk_yaw = heading_angle(walk_->frame(0).rotations[kPelvis]);
  if (at.allFinite() && std::isfinite(yaw))
    walker_.reset(0, &at, yaw - walk_yaw);
  else
    walker_.reset(0);
}

void PlaySession::reset() {
  reset_at_fall();
}

void PlaySession::recalibrate() {
  calibration_.reset();
  calibrating_.clear();
  person_.reset();
  weight_ = 0.0;
  p_y_ = 0.0;
}

}  // namespace kw

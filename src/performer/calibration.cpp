#include "performer/calibration.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "character/character.h"

namespace kw {
namespace {

bool tracked(const PersonFrame& f, Joint j) {
  return f.state(j) != TrackingState::kNotTracked;
}

bool trunk_tracked(const PersonFrame& f) {
  for (Joint j : {Joint::kSpineBase, Joint::kSpineShoulder, Joint::kHipLeft, Joint::kHipRight})
    if (!tracked(f, j)) return false;
  return f.body_present;
}

bool legs_tracked(const PersonFrame& f) {
  for (Joint j : {Joint::kKneeLeft, Joint::kAnkleLeft, Joint::kKneeRight, Joint::kAnkleRight})
    if (f.state(j) != TrackingState::kTracked) return false;
  return true;
}

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

}  // namespace

double character_leg_length(const Skeleton& skeleton) {
  return skeleton.bodies[kShinL].offset.norm() + skeleton.bodies[kFootL].offset.norm();
}

Calibration calibrate(const std::vector<PersonFrame>& frames, const Skeleton& skeleton,
                      const CalibrationOptions& o) {
  std::vector<const PersonFrame*> use;
  const double t0 = frames.empty() ? 0.0 : frames.front().time_s;
  for (const PersonFrame& f : frames) {
    if (f.time_s - t0 > o.seconds) break;
    if (trunk_tracked(f)) use.push_back(&f);
  }
  if (static_cast<int>(use.size()) < o.min_frames)
    throw std::invalid_argument("calibration: " + std::to_string(use.size()) +
                                " frames with the trunk tracked in the first " +
                                std::to_string(o.seconds) + " s, need " +
                                std::to_string(o.min_frames) + " (stand in view at the start)");
  Calibration c;
  c.frames_used = static_cast<int>(use.size());
  int with_legs = 0;
  for (const PersonFrame* f : use) with_legs += legs_tracked(*f);
  c.legs_tracked = with_legs * 2 >= static_cast<int>(use.size());

  // up: a standing person's long axis, from between the ankles (or the spine base) to the neck
  Vec3 up = Vec3::Zero(), left = Vec3::Zero(), base = Vec3::Zero();
  std::vector<double> leg, trunk;
  for (const PersonFrame* f : use) {
    const Vec3 bottom = c.legs_tracked
                            ? Vec3(0.5 * (f->at(Joint::kAnkleLeft) + f->at(Joint::kAnkleRight)))
                            : f->at(Joint::kSpineBase);
    up += (f->at(Joint::kSpineShoulder) - bottom).normalized();
    left += f->at(Joint::kHipLeft) - f->at(Joint::kHipRight);
    base += f->at(Joint::kSpineBase);
    trunk.push_back((f->at(Joint::kSpineShoulder) - f->at(Joint::kSpineBase)).norm());
    if (c.legs_tracked) {
      double sum = 0.0;
      for (auto [hip, knee, ankle] :
           {std::tuple{Joint::kHipLeft, Joint::kKneeLeft, Joint::kAnkleLeft},
            std::tuple{Joint::kHipRight, Joint::kKneeRight, Joint::kAnkleRight}})
        sum += (f->at(knee) - f->at(hip)).norm() + (f->at(ankle) - f->at(knee)).norm();
      leg.push_back(0.5 * sum);
    }
  }
  up.normalize();
  base /= static_cast<double>(use.size());
  left -= left.dot(up) * up;
  if (left.norm() < 1e-9) throw std::invalid_argument("calibration: hips coincide");
  left.normalize();
  const Vec3 forward = left.cross(up);
  Mat3 world_axes_in_camera;
  world_axes_in_camera << forward, left, up;
  c.camera_to_world = Quat(world_axes_in_camera.transpose()).normalized();
  c.tilt_deg = to_deg(std::acos(std::clamp(up.dot(Vec3::UnitY()), -1.0, 1.0)));

  // leg length; without tracked legs, from the trunk by the character's proportions
  const double trunk_len = median(trunk);
  c.leg_length = c.legs_tracked ? median(leg) : trunk_len * 1.7;
  c.scale = character_leg_length(skeleton) / c.leg_length;
  // the floor: the ankles sit about a foot's height above it; without legs, a leg below the hips
  std::vector<double> pelvis_height;
  for (const PersonFrame* f : use) {
    const double pelvis = f->at(Joint::kSpineBase).dot(up);
    const double ankles = c.legs_tracked
                              ? 0.5 * (f->at(Joint::kAnkleLeft) + f->at(Joint::kAnkleRight)).dot(up)
                              : pelvis - c.leg_length;
    pelvis_height.push_back(pelvis - ankles);
  }
  // spine base to ankles plus the ankle's height above the floor, in the person's metres
  const double ankle_height = flat_foot_ankle_height(skeleton) / c.scale;
  c.standing_pelvis_height = median(pelvis_height) + ankle_height;
  c.origin = base - c.standing_pelvis_height * up;
  return c;
}

}  // namespace kw

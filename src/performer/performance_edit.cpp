#include "performer/performance_edit.h"

#include <algorithm>
#include <cmath>

#include "character/character.h"
#include "kinematics/forward_kinematics.h"
#include "kinematics/heading.h"

namespace kw {
namespace {

constexpr int kTrunk[] = {kAbdomen, kChest, kHead};
constexpr int kSegments[] = {kAbdomen, kChest, kHead, kUpperArmL, kForearmL, kUpperArmR, kForearmR};

// the long axis of a segment in its own frame: up the trunk, down the arms
Vec3 long_axis(int body) {
  return body == kAbdomen || body == kChest || body == kHead ? Vec3(Vec3::UnitZ())
                                                             : Vec3(-Vec3::UnitZ());
}

}  // namespace

ModulationParams clamp_to_grid(const ModulationParams& p) {
  return {std::clamp(p.x, -0.2, 0.2), std::clamp(p.y, -0.2, 0.0), std::clamp(p.z, -0.2, 0.2)};
}

void apply_upper_body(const Skeleton& skeleton, const PersonPose& person, Pose& pose) {
  const auto& R = person.orientation;
  // the trunk's first segment in the character's heading as the person's is in theirs
  const Quat turn =
      heading_rotation(pose.rotations[kPelvis]) * heading_rotation(R[kPelvis]).conjugate();
  pose.rotations[kAbdomen] =
      (pose.rotations[kPelvis].conjugate() * turn * R[kAbdomen]).normalized();
  for (int b : kTrunk)
    if (b != kAbdomen)
      pose.rotations[b] = (R[skeleton.bodies[b].parent].conjugate() * R[b]).normalized();
  for (int b : {kUpperArmL, kForearmL, kUpperArmR, kForearmR})
    pose.rotations[b] = (R[skeleton.bodies[b].parent].conjugate() * R[b]).normalized();
  project_to_hinges(skeleton, pose);
}

double pelvis_offset(const PersonPose& person, const Calibration& c) {
  return person.pelvis_height - c.standing_pelvis_height * c.scale;
}

ModulationParams performance_parameters(const Skeleton& skeleton, const Pose& performed,
                                        const Pose& base, double p_y) {
  const Eigen::Vector2d xz = upper_body_com_offset(skeleton, performed, base);
  return {xz.x(), p_y, xz.y()};
}

double upper_body_error_deg(const Skeleton& skeleton, const PersonPose& person, const Pose& pose) {
  const GlobalPose g = forward_kinematics(skeleton, pose);
  const Quat person_heading = heading_rotation(person.orientation[kPelvis]).conjugate();
  const Quat pose_heading = heading_rotation(pose.rotations[kPelvis]).conjugate();
  double sum = 0.0;
  for (int b : kSegments) {
    const Vec3 a = person_heading * (person.orientation[b] * long_axis(b));
    const Vec3 c = pose_heading * (g.orientations[b] * long_axis(b));
    sum += std::acos(std::clamp(a.dot(c), -1.0, 1.0));
  }
  return to_deg(sum / std::size(kSegments));
}

}  // namespace kw

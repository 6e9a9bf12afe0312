#include "reference/modulated_reference.h"

#include <algorithm>

#include "character/character.h"
#include "kinematics/center_of_mass.h"
#include "kinematics/forward_kinematics.h"
#include "kinematics/heading.h"
#include "kinematics/leg_ik.h"

namespace kw {

Eigen::Vector2d upper_body_com_offset(const Skeleton& skeleton, const Pose& pose,
                                      const Pose& base) {
  Pose aligned = base;
  aligned.root_position.head<2>() = pose.root_position.head<2>();
  const Vec3 c = upper_body_com(skeleton, forward_kinematics(skeleton, pose));
  const Vec3 c0 = upper_body_com(skeleton, forward_kinematics(skeleton, aligned));
  const HeadingFrame h = heading_frame(aligned.root_position, aligned.rotations[kPelvis]);
  const Vec3 d = h.to_local_vector(c - c0);
  return {d.y(), d.x()};  // (P_x lateral, P_z sagittal)
}

double lower_pelvis(const Skeleton& skeleton, Pose& pose, double drop) {
  // pelvis down, feet back in place (analytic leg IK)
  const GlobalPose g = forward_kinematics(skeleton, pose);
  pose.root_position.z() -= drop;
  double worst = 0.0;
  for (const Leg& leg : {kLeftLeg, kRightLeg}) {
    solve_leg_ik(skeleton, pose, leg, g.positions[leg.foot], g.orientations[leg.foot]);
    worst = std::max(worst, (ankle_position(skeleton, pose, leg) - g.positions[leg.foot]).norm());
  }
  return worst;
}

ModulationResult modulate_reference(const Skeleton& skeleton, const Motion& base,
                                    const ModulationParams& params, const ComIkOptions& com_ik) {
  ModulationResult out;
  out.motion.fps = base.fps;
  out.motion.frames.reserve(base.frames.size());
  for (const Pose& b : base.frames) {
    const GlobalPose g = forward_kinematics(skeleton, b);
    Pose p = b;
    out.worst_foot_error_m =
        std::max(out.worst_foot_error_m, lower_pelvis(skeleton, p, std::abs(params.y)));
    // upper-body CM by (P_x, P_z) in the heading frame (Jacobian-transpose IK)
    const HeadingFrame h = heading_frame(b.root_position, b.rotations[kPelvis]);
    const Vec3 target = upper_body_com(skeleton, g) + params.x * h.left() + params.z * h.forward();
    const ComIkResult r = solve_upper_body_com_ik(skeleton, p, target, com_ik);
    out.worst_com_error_m = std::max(out.worst_com_error_m, r.error_m);
    out.motion.frames.push_back(std::move(p));
  }
  return out;
}

}  // namespace kw

// Modulated reference motions (docs/design.md §7; Lee & Kwon 2017 §4.1): the base walk edited frame
// by frame so that its upper-body CM is offset horizontally by (P_x, P_z) in the heading frame and
// its pelvis is lowered by |P_y|, the feet kept where they were.
#pragma once

#include "kinematics/com_ik.h"
#include "motion/motion.h"

namespace kw {

// The paper's parameter P (metres): P_x lateral (along the heading frame's left), P_y vertical
// pelvis offset (<= 0 lowers it), P_z sagittal (along heading forward).
struct ModulationParams {
  double x = 0.0, y = 0.0, z = 0.0;
  Vec3 vec() const { return {x, y, z}; }
};

struct ModulationResult {
  Motion motion;
  double worst_com_error_m = 0.0;   // largest CM IK miss over the frames
  double worst_foot_error_m = 0.0;  // largest leg IK miss (ankle) over the frames
};

// Lowers the root by `drop` (m, >= 0) and puts both ankles back where they were with leg IK
// (feet keep position and orientation); returns the larger ankle miss, m.
double lower_pelvis(const Skeleton& skeleton, Pose& pose, double drop);

// Per frame: lower the root by |P_y| and put both ankles back with leg IK (feet keep position and
// orientation), then move the upper-body CM by (P_x, P_z) with the Jacobian-transpose CM IK.
ModulationResult modulate_reference(const Skeleton& skeleton, const Motion& base,
                                    const ModulationParams& params,
                                    const ComIkOptions& com_ik = default_com_ik_options());

// The horizontal upper-body CM offset of `pose` from `base` in base's heading frame, after
// translating base horizontally so the pelvises coincide (docs/design.md §7): (lateral P_x,
// sagittal P_z).
Eigen::Vector2d upper_body_com_offset(const Skeleton& skeleton, const Pose& pose, const Pose& base);

}  // namespace kw

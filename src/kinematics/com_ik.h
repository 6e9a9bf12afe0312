// Jacobian-transpose IK that moves the upper-body CM horizontally (docs/design.md §7, Lee & Kwon
// 2017 §4.1): the edit that builds a modulated reference for the grid point (P_x, P_z). Only the
// upper-body joints turn; the pelvis and the legs, hence the feet, stay exactly where they were.
//
// Method: Jacobian transpose (Wolovich & Elliott 1984; Buss 2004, "Introduction to inverse
// kinematics with Jacobian transpose, pseudoinverse and damped least squares methods", §4) on the
// horizontal CM error e, each joint turned by w_j = W_j J_j^T y about a world axis, with the step
// length that is optimal for the linearised problem, y = alpha e, alpha = (e.Ae) / |Ae|^2,
// A = J W J^T, backtracked if the error grows. Joint limits (a cone about the input pose) are
// kept by projecting a joint's step on the limit when it would pass it (projected gradient).
//
// What the character needs: its upper body (36 kg) has its CM only ~0.25 m above the lumbar
// joint with the arms hanging, so a 0.2 m offset takes a ~45-60 deg trunk lean and the grid
// corner (0.2, 0.2) (0.28 m) cannot be reached by the trunk alone; the arms then reach out.
#pragma once

#include <vector>

#include "character/character.h"
#include "kinematics/pose.h"

namespace kw {

// One joint the CM IK may turn: the (ball) joint that connects `body` to its parent; not the root.
struct ComIkJoint {
  int body = -1;
  // share of the update (the joint's entry in the diagonal metric W; larger turns more). A
  // joint's effect on the CM grows with (carried mass x lever)^2, so a light limb needs a large
  // weight to take part at all.
  double weight = 1.0;
  double max_angle = kPi;  // rad; most the joint may turn away from its rotation in the input pose
};

// How an iteration turns the error into joint rotations (both are Jacobian-transpose updates
// w_j = W_j J_j^T y; they differ in the output-space vector y).
enum class ComIkStep {
  // y = alpha e with the optimal step length: the plain JT method (the paper's). With lean-only
  // axes A is close to isotropic here, so it converges as fast as the least-squares step.
  kTranspose,
  // y = (A + damping^2 I)^-1 e: damped least squares (Buss 2004 §5), the weighted minimum-norm
  // step, a 2x2 solve; for joint sets or weights that make A badly conditioned.
  kDampedLeastSquares,
};

struct ComIkOptions {
  // The spine (lumbar and thoracic joints) carries the lean, within about an adult's flexion
  // range; the neck follows partly. The shoulders' large weight makes the arms hang in the world
  // as the trunk leans (what lets a 0.2 m offset need ~45 deg of lean rather than ~55) and reach
  // out toward the offset once the spine is at its limits.
  std::vector<ComIkJoint> joints = {{kAbdomen, 1.0, deg(45)},
                                    {kChest, 1.0, deg(35)},
                                    {kHead, 0.3, deg(30)},
                                    {kUpperArmL, 10.0, kPi},
                                    {kUpperArmR, 10.0, kPi}};
  double tolerance = 1e-4;   // m; stop when the horizontal CM error is below this
  int max_iterations = 100;  // from walking poses, |offset| <= 0.28 m takes ~5-20
  double max_step = 0.2;     // rad; largest rotation of any joint in one iteration
  // scales the world-vertical part of each rotation: 0 turns joints about horizontal (lean) axes
  // only, so the trunk leans and never twists about the vertical
  double vertical_weight = 0.0;
  ComIkStep step = ComIkStep::kTranspose;
  double damping = 1e-3;   // m; kDampedLeastSquares: regularises A near singular poses
  int max_backtracks = 8;  // halvings of the step when it makes the error grow
};

inline ComIkOptions default_com_ik_options() {
  return {};
}

struct ComIkResult {
  bool converged = false;  // error_m <= tolerance
  int iterations = 0;      // Jacobian evaluations (updates tried)
  double error_m = 0.0;    // final horizontal distance of the upper-body CM from the target, m
};

// Turns the upper-body joints of `pose` so that the upper-body CM (kw::upper_body_com) moves to
// the horizontal position of `target_com` (world; only x and y are used, the CM height is free).
// Leaves the root and every joint not in options.joints untouched. Without convergence (target
// out of reach within the joint limits) the pose is the best one found.
ComIkResult solve_upper_body_com_ik(const Skeleton& skeleton, Pose& pose, const Vec3& target_com,
                                    const ComIkOptions& options = default_com_ik_options());

}  // namespace kw

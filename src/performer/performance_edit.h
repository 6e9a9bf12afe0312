// What the person does to the walk (docs/design.md §7, §9; Lee & Kwon 2017 §4, §6): their
// upper-body rotations replace the reference's, their pelvis height bends the knees (the pelvis
// lowered by leg IK, feet kept), and both give the performance parameters P_cur that pick θ from
// the table.
#pragma once

#include "character/skeleton.h"
#include "kinematics/pose.h"
#include "performer/person_pose.h"
#include "reference/modulated_reference.h"

namespace kw {

// The paper's parameter range (docs/design.md §7): P_x in [-0.2, 0.2] (negative uses |P_x|), P_y in
// [-0.2, 0], P_z in [-0.2, 0.2], m.
ModulationParams clamp_to_grid(const ModulationParams& p);

// Sets `pose`'s upper body from the person: the trunk (abdomen, chest, head) turned as the
// person's is relative to their heading, the arms as theirs are relative to their chest.
void apply_upper_body(const Skeleton& skeleton, const PersonPose& person, Pose& pose);

// The person's pelvis height offset from standing upright, character metres (<= 0 bends).
double pelvis_offset(const PersonPose& person, const Calibration& calibration);

// P_cur for a reference pose `base` edited into `performed` by apply_upper_body, with the pelvis
// offset `p_y` (docs/design.md §7): (P_x lateral, P_y, P_z sagittal) of the upper-body CM,
// unclamped.
ModulationParams performance_parameters(const Skeleton& skeleton, const Pose& performed,
                                        const Pose& base, double p_y);

// Mean angle between the person's and `pose`'s upper-body segment directions (abdomen, chest,
// head, upper arms, forearms), each in its own heading frame, degrees.
double upper_body_error_deg(const Skeleton& skeleton, const PersonPose& person, const Pose& pose);

}  // namespace kw

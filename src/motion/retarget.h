// Retargeting a BVH clip onto the character (docs/design.md §4): rotations by the joint map, the
// root from the midpoint of the source's hips scaled by leg length, the walk turned to run along
// +x, and the feet put on the floor.
#pragma once

#include <string>

#include "bvh/bvh.h"
#include "bvh/bvh_import.h"
#include "motion/joint_map.h"
#include "motion/motion.h"

namespace kw {

struct RetargetOptions {
  bool align_heading = true;  // turn and shift the clip to start at the origin walking along +x
  bool ground_feet = true;    // shift vertically so the stance feet stand on z = 0
  bool drop_calibration_pose = true;  // drop a first frame the clip jumps away from (T-pose)
};

// The clip at its own frame rate on the character. The kw layout is copied exactly (no heading
// alignment or grounding), so a motion written by write_motion_bvh reads back unchanged.
Motion retarget(const Skeleton& skeleton, const BvhClip& clip, const JointMap& map,
                const RetargetOptions& options = {});

// Resamples to `fps` (root linearly, rotations by slerp), covering the clip's duration.
Motion resample(const Motion& motion, double fps);

// A BVH file on the character, with what was found out reading it.
struct MotionImport {
  Motion motion;  // at 30 Hz
  JointMap map;   // the layout, which joint each body maps to, the joints folded away
  BvhUnits units;
  bool length_guessed = false, up_axis_guessed = false;
  std::vector<std::string> warnings;  // the reader's
};

// Reads a BVH file of any recognisable layout (bvh_import.h: units and up axis guessed unless
// given, `import_options.map_path` a user's name table) and returns it on the character at 30 Hz.
// Throws InputError naming the file if it cannot be read or mapped.
MotionImport import_motion_bvh(const Skeleton& skeleton, const std::string& path,
                               const RetargetOptions& options = {},
                               const BvhImportOptions& import_options = {});
Motion load_motion_bvh(const Skeleton& skeleton, const std::string& path,
                       const RetargetOptions& options = {},
                       const BvhImportOptions& import_options = {});

// The character's motion as a BVH clip in its own layout (root: 6 channels, others Z Y X
// rotations), and the file written from it (y up, metres).
BvhClip motion_to_bvh(const Skeleton& skeleton, const Motion& motion);
void write_motion_bvh(const Skeleton& skeleton, const Motion& motion, const std::string& path);

}  // namespace kw

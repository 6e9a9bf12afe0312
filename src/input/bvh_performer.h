// A motion-capture clip as the person (docs/design.md §10): BVH joint positions turned into Kinect
// v2 body frames, as if the performer stood in front of the sensor facing it.
//
// Any skeleton the retargeting map recognises (bvh_skeleton_map.h: the same map `reference` and
// `walk` use), the project's own (data/base_walk.bvh) with a table of its own. Frames keep the
// clip's rate (the frame sanitizer resamples to 30 Hz).
#pragma once

#include <string>

#include "bvh/bvh.h"
#include "bvh/bvh_import.h"
#include "bvh/bvh_skeleton_map.h"
#include "input/performance.h"

namespace kw {

struct BvhPerformerOptions {
  double distance_m = 2.5;       // from the sensor to the performer's hips, horizontally
  double sensor_height_m = 1.0;  // the sensor above the clip's floor (z = 0)
  // cancel the root's horizontal travel (a walk becomes walking on the spot, as in front of a
  // sensor); false keeps it, relative to the first frame
  bool in_place = true;
  // drop a first frame the clip jumps away from (the CMU conversions start with a T-pose): a
  // joint faster than this between frames 1 and 2, m/s
  bool drop_calibration_pose = true;
  double calibration_jump_speed_mps = 10.0;
};
BvhPerformerOptions default_bvh_performer_options();

// The clip's frames as Kinect frames, every joint kTracked (kInferred where the layout has no
// counterpart, e.g. the hands of the project's skeleton). The performer faces the sensor in the
// first frame (facing from the hip line) with the hips `distance_m` in front of it; a dropped
// calibration pose is reported in the warnings. No orientations. Throws InputError naming `source`
// if the skeleton cannot be mapped (map_bvh_skeleton).
Performance bvh_performance(const BvhClip& clip, const std::string& source,
                            const BvhPerformerOptions& options = {});
Performance bvh_performance(const BvhClip& clip, const BvhSkeletonMap& map,
                            const std::string& source, const BvhPerformerOptions& options = {});
// Reads the file (bvh_import.h: units and up axis guessed unless given) and converts it.
Performance read_bvh_performance(const std::string& path, const BvhPerformerOptions& options = {},
                                 const BvhImportOptions& import_options = {});

}  // namespace kw

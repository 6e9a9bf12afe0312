// BlazePose world landmarks (MediaPipe Pose, docs/design.md §10): a webcam pose estimator's 33
// points in metres, centred on the hips, x to the image's right, y down, z away from the camera.
// This maps them onto the 25 Kinect v2 joints in Kinect camera space, and reads them from a file.
//
// File format (".jsonl", one JSON object per line; docs/recording_format.md):
//   {"t": 12.345, "landmarks": [[x, y, z, visibility], ... 33 in MediaPipe order]}
// "t" in seconds (any origin; times count from the first line), "landmarks": [] for a frame in
// which the estimator saw nobody. Blank lines are skipped; other keys are ignored.
#pragma once

#include <array>
#include <string>
#include <string_view>

#include "input/performance.h"

namespace kw {

inline constexpr int kBlazePoseLandmarkCount = 33;

struct BlazePoseLandmark {
  Vec3 position = Vec3::Zero();  // m, BlazePose world axes (x right, y down, z away), hip-centred
  double visibility = 0.0;       // 0..1, the estimator's confidence that the point is in view
};
using BlazePoseLandmarks = std::array<BlazePoseLandmark, kBlazePoseLandmarkCount>;

struct BlazePoseOptions {
  // where the hip centre (BlazePose's origin) is put in Kinect camera space, m: straight in front
  // of the sensor at the distance a Kinect user stands (the landmarks carry no absolute position)
  Vec3 hip_centre_m = Vec3(0.0, 0.0, 2.5);
  double tracked_visibility = 0.5;  // at or above: kTracked
  double inferred_visibility =
      0.1;  // at or above (and below tracked): kInferred; below: kNotTracked
};
BlazePoseOptions default_blazepose_options();

// The Kinect joints of one set of landmarks. Landmarks with a Kinect counterpart (shoulders,
// elbows, wrists, index finger -> hand tip, thumbs, hips, knees, ankles, foot index -> foot)
// keep their visibility's state; the rest are built from neighbours and marked kInferred (or
// kNotTracked where a neighbour is): spine base = hip midpoint, spine shoulder = shoulder
// midpoint, spine mid between them, head = ear midpoint, neck between spine shoulder and head,
// hand = between the wrist and the knuckles. Axes: x -> -x, y -> -y (y up), z -> z.
PersonFrame kinect_frame_from_blazepose(const BlazePoseLandmarks& landmarks, double time_s,
                                        const BlazePoseOptions& options = {});

// Reads the JSON-lines format above. Throws InputError naming source, line and field.
Performance parse_blazepose_jsonl(std::string_view text, const std::string& source,
                                  const BlazePoseOptions& options = {});
Performance read_blazepose_jsonl(const std::string& path, const BlazePoseOptions& options = {});

}  // namespace kw

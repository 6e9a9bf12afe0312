// Cleaning a stream of body frames as they arrive (docs/design.md §9, issue "Bad input, nothing
// lost"): whatever the source sends, what comes out is finite, in time order and at the pose rate,
// and every repair is counted.
//
// Per input frame, in this order:
//   - a non-finite time drops the frame; a time equal to the last one (duplicate) or before it
//     (out of order) drops the frame;
//   - a joint with a non-finite position, or farther than max_distance_m from the sensor, is
//     marked not tracked and held at its last good position; a non-finite orientation becomes
//     identity;
//   - a tracked joint that moved faster than max_joint_speed_mps since it was last accepted
//     (a teleport) is marked not tracked for this frame and held where it was.
// Then the accepted frames are resampled onto a grid at output_rate_hz starting at the first
// frame's time: positions interpolated linearly, orientations by slerp, tracking the weaker of
// the two states. Where the input has a gap (an interval longer than gap_factor x its usual
// interval), a grid time with no input frame within half an output period is emitted as
// `missing`: the previous frame held, for the caller to reuse the previous pose.
#pragma once

#include <deque>
#include <vector>

#include "input/person_frame.h"

namespace kw {

struct FrameSanitizerOptions {
  double output_rate_hz = kPoseRateHz;  // frames out per second (the controller's pose rate)
  double max_distance_m = 10.0;         // from the sensor; farther is absurd (Kinect v2: < 8 m)
  double max_joint_speed_mps = 10.0;    // faster is a teleport (a fist punch peaks at ~ 10 m/s)
  double gap_factor = 1.5;              // an input interval this many times the usual is a gap
  int rate_window = 9;                  // the usual interval: median of this many recent ones
  double max_gap_s = 5.0;  // a longer pause restarts the output clock (no missing frames for it)
};
FrameSanitizerOptions default_frame_sanitizer_options();

// What the sanitizer handled, by kind.
struct FrameSanitizerStats {
  int frames_in = 0;                // frames pushed
  int frames_out = 0;               // frames emitted (missing ones included)
  int dropped_invalid_time = 0;     // non-finite timestamp
  int dropped_duplicate = 0;        // same timestamp as the last accepted frame
  int dropped_out_of_order = 0;     // earlier than the last accepted frame
  int joints_not_finite = 0;        // NaN or infinite position
  int joints_absurd = 0;            // farther than max_distance_m
  int joints_teleported = 0;        // faster than max_joint_speed_mps
  int orientations_not_finite = 0;  // NaN or infinite orientation, replaced by identity
  int gaps = 0;                     // input intervals longer than gap_factor x the usual
  int frames_missing = 0;           // output frames inside gaps (the previous pose reused)
  int frames_interpolated = 0;      // output frames between two input frames' times
  int clock_restarts = 0;           // pauses longer than max_gap_s
};

struct SanitizedFrame {
  PersonFrame frame;     // at its grid time, finite, body-absent frames with nothing tracked
  bool missing = false;  // no input near this time: `frame` is the last input held
};

class FrameSanitizer {
 public:
  explicit FrameSanitizer(const FrameSanitizerOptions& options = {});

  // One input frame as it arrives; appends the output frames that became due (those whose grid
  // time is at or before this frame's time) to `out`, in time order, and returns how many.
  int push(const PersonFrame& frame, std::vector<SanitizedFrame>& out);
  std::vector<SanitizedFrame> push(const PersonFrame& frame);

  const FrameSanitizerStats& stats() const { return stats_; }
  const FrameSanitizerOptions& options() const { return options_; }
  // back to the state before the first frame (stats cleared)
  void reset();

 private:
  void clean_joints(PersonFrame& frame);
  double usual_interval(double fallback) const;
  void emit(const PersonFrame& frame, double time, bool missing, std::vector<SanitizedFrame>& out);

  FrameSanitizerOptions options_;
  FrameSanitizerStats stats_;
  bool started_ = false;
  PersonFrame last_;              // the last accepted (cleaned) input frame
  double grid_start_s_ = 0.0;     // the output grid: grid_start_s_ + n / output_rate_hz
  long long next_grid_ = 0;       // n of the next output frame
  std::deque<double> intervals_;  // recent input intervals, s
  // per joint: the last finite position (held in place of a bad one) and the last position
  // accepted while tracked, with its time (the teleport test's reference)
  std::array<Vec3, kJointCount> held_;
  std::array<Vec3, kJointCount> reference_;
  std::array<double, kJointCount> reference_time_s_{};
  std::array<bool, kJointCount> has_reference_{};
};

// A whole performance through one sanitizer.
struct SanitizedPerformance {
  std::vector<SanitizedFrame> frames;
  FrameSanitizerStats stats;
};
SanitizedPerformance sanitize_frames(const std::vector<PersonFrame>& frames,
                                     const FrameSanitizerOptions& options = {});

}  // namespace kw

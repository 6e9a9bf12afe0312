// The frame sanitizer: each kind of bad input handled and counted exactly, resampling to 30 Hz.
#include "input/frame_sanitizer.h"

#include <gtest/gtest.h>

#include <limits>

#include "input/kinect_csv.h"
#include "support/test_data.h"
#include "test_frames.h"

namespace kw {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// n frames at `rate_hz` from t = 0, standing still
std::vector<PersonFrame> still_stream(int n, double rate_hz = 30.0) {
  std::vector<PersonFrame> frames;
  for (int k = 0; k < n; ++k) frames.push_back(test::standing_frame(k / rate_hz));
  return frames;
}

void expect_all_finite(const SanitizedPerformance& s) {
  for (const SanitizedFrame& f : s.frames) {
    for (const Vec3& p : f.frame.positions) ASSERT_TRUE(p.allFinite());
    for (const Quat& q : f.frame.orientations) ASSERT_TRUE(q.coeffs().allFinite());
  }
}

// every counter of a stats struct, for comparing whole structs
std::vector<int> counters(const FrameSanitizerStats& s) {
  return {s.frames_in,
          s.frames_out,
          s.dropped_invalid_time,
          s.dropped_duplicate,
          s.dropped_out_of_order,
          s.joints_not_finite,
          s.joints_absurd,
          s.joints_teleported,
          s.orientations_not_finite,
          s.gaps,
          s.frames_missing,
          s.frames_interpolated,
          s.clock_restarts};
}

TEST(FrameSanitizer, ACleanStreamAtThePoseRatePassesUnchanged) {
  const std::vector<PersonFrame> in = still_stream(30);
  const SanitizedPerformance s = sanitize_frames(in);
  FrameSanitizerStats expected;
  expected.frames_in = expected.frames_out = 30;
  EXPECT_EQ(counters(s.stats), counters(expected));
  ASSERT_EQ(s.frames.size(), 30u);
  for (int k = 0; k < 30; ++k) {
    EXPECT_FALSE(s.frames[k].missing);
    PersonFrame frame = s.frames[k].frame;
    EXPECT_NEAR(frame.time_s, k / 30.0, 1e-12);
    frame.time_s = in[k].time_s;
    EXPECT_TRUE(frame == in[k]) << k;
  }
}

TEST(FrameSanitizer, NanJointsAreHeldUntrackedAndCounted) {
  std::vector<PersonFrame> in = still_stream(30);
  for (int k = 5; k < 10; ++k) in[k].positions[3] = Vec3(kNan, 0, 0);  // 5 joints
  for (Vec3& p : in[12].positions) p.setConstant(kNan);                // 25 joints
  in[14].positions[8].z() = std::numeric_limits<double>::infinity();   // 1 joint
  in[20].has_orientations = true;
  in[20].orientations[2].coeffs().setConstant(kNan);  // 1 orientation
  const SanitizedPerformance s = sanitize_frames(in);
  EXPECT_EQ(s.stats.joints_not_finite, 31);
  EXPECT_EQ(s.stats.orientations_not_finite, 1);
  EXPECT_EQ(s.stats.frames_out, 30);
  EXPECT_EQ(s.stats.joints_teleported, 0);
  expect_all_finite(s);
  // held at the last good position, not tracked for those frames only
  EXPECT_EQ(s.frames[7].frame.positions[3], in[4].positions[3]);
  EXPECT_EQ(s.frames[7].frame.tracking[3], TrackingState::kNotTracked);
  EXPECT_EQ(s.frames[10].frame.tracking[3], TrackingState::kTracked);
  EXPECT_EQ(s.frames[12].frame.at(Joint::kHead), in[11].at(Joint::kHead));
  EXPECT_EQ(s.frames[20].frame.orientations[2].coeffs(), Quat::Identity().coeffs());
}

TEST(FrameSanitizer, AnAllNanStreamNeverYieldsANan) {
  std::vector<PersonFrame> in = still_stream(10);
  for (PersonFrame& f : in) {
    for (Vec3& p : f.positions) p.setConstant(kNan);
  }
  const SanitizedPerformance s = sanitize_frames(in);
  EXPECT_EQ(s.stats.joints_not_finite, 250);
  EXPECT_EQ(s.stats.frames_out, 10);
  expect_all_finite(s);
  for (TrackingState t : s.frames.back().frame.tracking) EXPECT_EQ(t, TrackingState::kNotTracked);
}

TEST(FrameSanitizer, AbsurdJointsAreCounted) {
  std::vector<PersonFrame> in = still_stream(10);
  in[3].positions[2] = Vec3(0, 0, 50);     // 50 m from the sensor
  in[4].positions[2] = Vec3(0, 9.9, 2.5);  // 10.2 m
  in[5].positions[2] = Vec3(0, 9.0, 2.5);  // 9.3 m: far, but a position (then a teleport)
  const SanitizedPerformance s = sanitize_frames(in);
  EXPECT_EQ(s.stats.joints_absurd, 2);
  EXPECT_EQ(s.stats.joints_teleported, 1);
  EXPECT_EQ(s.frames[3].frame.positions[2], in[2].positions[2]);
}

TEST(FrameSanitizer, ATeleportingJointIsNotTrackedForThatFrame) {
  std::vector<PersonFrame> in = still_stream(30);
  in[10].positions[6] += Vec3(1.0, 0, 0);  // 1 m in 1/30 s, then back
  const SanitizedPerformance s = sanitize_frames(in);
  EXPECT_EQ(s.stats.joints_teleported, 1);
  EXPECT_EQ(s.frames[10].frame.tracking[6], TrackingState::kNotTracked);
  EXPECT_EQ(s.frames[10].frame.positions[6], in[9].positions[6]);
  EXPECT_EQ(s.frames[11].frame.tracking[6], TrackingState::kTracked);
  // every other joint of that frame untouched
  EXPECT_EQ(s.frames[10].frame.tracking[5], TrackingState::kTracked);
}

TEST(FrameSanitizer, AJointThatReallyMovedIsAcceptedOnceThePaceIsBelievable) {
  std::vector<PersonFrame> in = still_stream(30);
  for (int k = 10; k < 30; ++k) in[k].positions[6] += Vec3(0, 0.5, 0);  // stays moved
  const SanitizedPerformance s = sanitize_frames(in);
  // 0.5 m in 1/30 s is 15 m/s (refused); in 2/30 s 7.5 m/s (accepted)
  EXPECT_EQ(s.stats.joints_teleported, 1);
  EXPECT_EQ(s.frames[11].frame.positions[6], in[11].positions[6]);
  EXPECT_EQ(s.frames[11].frame.tracking[6], TrackingState::kTracked);
}

TEST(FrameSanitizer, FastButPlausibleMotionIsNotATeleport) {
  std::vector<PersonFrame> in = still_stream(30);
  // a hand at 8 m/s
  for (int k = 0; k < 30; ++k) in[k].positions[7] += Vec3(8.0 * k / 30.0, 0, 0) * 0.1;
  for (int k = 0; k < 30; ++k) in[k].positions[11] += Vec3(0, 8.0 * k / 30.0, 0);
  const SanitizedPerformance s = sanitize_frames(in);
  EXPECT_EQ(s.stats.joints_teleported, 0);
}

TEST(FrameSanitizer, DuplicatesAreDropped) {
  const std::vector<PersonFrame> clean = still_stream(30);
  std::vector<PersonFrame> in;
  for (int k = 0; k < 30; ++k) {
    in.push_back(clean[k]);
    if (k == 5 || k == 6 || k == 20) in.push_back(clean[k]);
  }
  const SanitizedPerformance s = sanitize_frames(in);
  EXPECT_EQ(s.stats.frames_in, 33);
  EXPECT_EQ(s.stats.dropped_duplicate, 3);
  EXPECT_EQ(s.stats.frames_out, 30);
  EXPECT_EQ(s.stats.gaps, 0);
}

TEST(FrameSanitizer, OutOfOrderFramesAreDropped) {
  const std::vector<PersonFrame> clean = still_stream(30);
  std::vector<PersonFrame> in(clean.begin(), clean.begin() + 10);
  in.push_back(clean[4]);  // late by 5 frames
  for (int k = 10; k < 30; ++k) in.push_back(clean[k]);
  std::swap(in[16], in[17]);  // frames 15 and 16 swapped: 15 arrives after 16
  const SanitizedPerformance s = sanitize_frames(in);
  EXPECT_EQ(s.stats.frames_in, 31);
  EXPECT_EQ(s.stats.dropped_out_of_order, 2);
  // frame 15's slot has no input within half a period: reused
  EXPECT_EQ(s.stats.gaps, 1);
  EXPECT_EQ(s.stats.frames_missing, 1);
  EXPECT_EQ(s.stats.frames_out, 30);
  EXPECT_TRUE(s.frames[15].missing);
  EXPECT_NEAR(s.frames[15].frame.time_s, 15 / 30.0, 1e-12);
}

TEST(FrameSanitizer, InvalidTimesAreDropped) {
  std::vector<PersonFrame> in = still_stream(10);
  in[4].time_s = kNan;
  in[6].time_s = std::numeric_limits<double>::infinity();
  const SanitizedPerformance s = sanitize_frames(in);
  EXPECT_EQ(s.stats.dropped_invalid_time, 2);
  EXPECT_EQ(s.stats.frames_missing, 2);
  EXPECT_EQ(s.stats.frames_out, 10);
}

TEST(FrameSanitizer, GapsAreReportedAsMissingFrames) {
  std::vector<PersonFrame> in;
  for (const PersonFrame& f : still_stream(60)) {
    const int k = static_cast<int>(std::lround(f.time_s * 30));
    if (k != 10 && k != 20 && k != 21 && k != 22) in.push_back(f);
  }
  const SanitizedPerformance s = sanitize_frames(in);
  EXPECT_EQ(s.stats.frames_in, 56);
  EXPECT_EQ(s.stats.gaps, 2);
  EXPECT_EQ(s.stats.frames_missing, 4);
  EXPECT_EQ(s.stats.frames_out, 60);
  EXPECT_EQ(s.stats.frames_interpolated, 0);
  for (int k : {10, 20, 21, 22}) {
    EXPECT_TRUE(s.frames[k].missing) << k;
    // the previous frame held
    EXPECT_EQ(s.frames[k].frame.positions, s.frames[k - 1].frame.positions);
  }
  EXPECT_FALSE(s.frames[23].missing);
}

TEST(FrameSanitizer, PushReturnsFramesAsTheyBecomeDue) {
  FrameSanitizer sanitizer;
  EXPECT_EQ(sanitizer.push(test::standing_frame(0.0)).size(), 1u);
  EXPECT_EQ(sanitizer.push(test::standing_frame(1 / 30.0)).size(), 1u);
  // two frames lost: the next one brings them, flagged missing
  const std::vector<SanitizedFrame> after_gap = sanitizer.push(test::standing_frame(4 / 30.0));
  ASSERT_EQ(after_gap.size(), 3u);
  EXPECT_TRUE(after_gap[0].missing);
  EXPECT_TRUE(after_gap[1].missing);
  EXPECT_FALSE(after_gap[2].missing);
  // at 60 Hz every other frame is due
  FrameSanitizer fast;
  int due = 0;
  for (int k = 0; k < 10; ++k)
    due += static_cast<int>(fast.push(test::standing_frame(k / 60.0)).size());
  EXPECT_EQ(due, 5);
  fast.reset();
  EXPECT_EQ(fast.stats().frames_in, 0);
}

// a person whose joints move linearly and turn at a constant rate: resampling is exact
PersonFrame moving_frame(double t) {
  PersonFrame f = test::oriented_frame(t, 2.0 * t);
  for (Vec3& p : f.positions) p += Vec3(0.5 * t, -0.2 * t, 0.1 * t);
  return f;
}

void expect_resampled(const SanitizedPerformance& s, int frames_out, int interpolated) {
  EXPECT_EQ(s.stats.frames_out, frames_out);
  EXPECT_EQ(s.stats.frames_interpolated, interpolated);
  EXPECT_EQ(s.stats.gaps, 0);
  EXPECT_EQ(s.stats.frames_missing, 0);
  EXPECT_EQ(s.stats.joints_teleported, 0);
  for (int n = 0; n < static_cast<int>(s.frames.size()); ++n) {
    const PersonFrame& f = s.frames[n].frame;
    ASSERT_NEAR(f.time_s, n / 30.0, 1e-12);
    const PersonFrame expected = moving_frame(f.time_s);
    for (int j = 0; j < kJointCount; ++j) {
      ASSERT_LT((f.positions[j] - expected.positions[j]).norm(), 1e-12) << n << " " << j;
      ASSERT_LT(f.orientations[j].angularDistance(expected.orientations[j]), 1e-9) << n << " " << j;
    }
  }
}

TEST(FrameSanitizer, SixtyHertzIsResampledToThirty) {
  std::vector<PersonFrame> in;
  for (int k = 0; k <= 60; ++k) in.push_back(moving_frame(k / 60.0));
  const SanitizedPerformance s = sanitize_frames(in);
  EXPECT_EQ(s.stats.frames_in, 61);
  expect_resampled(s, 31, 0);  // every other input frame, exactly
}

TEST(FrameSanitizer, FiftyHertzIsInterpolated) {
  std::vector<PersonFrame> in;
  for (int k = 0; k <= 50; ++k) in.push_back(moving_frame(k / 50.0));
  // grid n/30 meets an input where 5n = 3k: n = 0, 3, ..., 30 (11 of 31)
  expect_resampled(sanitize_frames(in), 31, 20);
}

TEST(FrameSanitizer, TwentyHertzIsInterpolatedNotGaps) {
  std::vector<PersonFrame> in;
  for (int k = 0; k <= 20; ++k) in.push_back(moving_frame(k / 20.0));
  expect_resampled(sanitize_frames(in), 31, 20);
}

TEST(FrameSanitizer, ALongPauseRestartsTheClock) {
  std::vector<PersonFrame> in = still_stream(10);
  for (int k = 0; k < 10; ++k) in.push_back(test::standing_frame(20.0 + k / 30.0));
  const SanitizedPerformance s = sanitize_frames(in);
  EXPECT_EQ(s.stats.clock_restarts, 1);
  EXPECT_EQ(s.stats.frames_missing, 0);
  EXPECT_EQ(s.stats.frames_out, 20);
  EXPECT_EQ(s.frames[10].frame.time_s, 20.0);
}

TEST(FrameSanitizer, FramesWithoutABodyHaveNothingTracked) {
  std::vector<PersonFrame> in = still_stream(10);
  in[5].body_present = false;
  in[6].body_present = false;
  const SanitizedPerformance s = sanitize_frames(in);
  EXPECT_FALSE(s.frames[5].frame.body_present);
  for (TrackingState t : s.frames[5].frame.tracking) EXPECT_EQ(t, TrackingState::kNotTracked);
  EXPECT_TRUE(s.frames[7].frame.body_present);
  EXPECT_EQ(s.stats.joints_teleported, 0);
}

TEST(FrameSanitizer, BadOptionsAreRefused) {
  FrameSanitizerOptions options;
  options.output_rate_hz = 0;
  EXPECT_THROW(FrameSanitizer{options}, std::invalid_argument);
}

TEST(FrameSanitizer, KinectRecordingWithDroppedFrames) {
  const std::string path = test::shared_data("kinect2/labanotation/Ges01_wavehand.csv");
  KW_REQUIRE_FILE(path);
  const Performance p = read_kinect_csv(path);
  const SanitizedPerformance s = sanitize_frames(p.frames);
  // 154 frames over 5.167 s with two 66 ms intervals (one frame lost in each)
  EXPECT_EQ(s.stats.frames_in, 154);
  EXPECT_EQ(s.stats.gaps, 2);
  EXPECT_EQ(s.stats.frames_missing, 2);
  EXPECT_EQ(s.stats.frames_out, 156);
  EXPECT_EQ(s.stats.joints_teleported, 0);
  EXPECT_EQ(s.stats.joints_absurd + s.stats.joints_not_finite, 0);
  EXPECT_EQ(s.stats.dropped_duplicate + s.stats.dropped_out_of_order, 0);
}

}  // namespace
}  // namespace kw

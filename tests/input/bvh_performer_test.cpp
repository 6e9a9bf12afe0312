// A BVH clip as the person: the CMU walk and the project's base walk placed in front of the
// sensor, facing it.
#include "input/bvh_performer.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/error.h"
#include "support/layout_fixtures.h"
#include "support/test_data.h"
#include "test_frames.h"

namespace kw {
namespace {

const std::string kCmuWalk = test::shared_data("mocap/cmu_02_01_walk.bvh");
const std::string kBaseWalk = test::project_data("base_walk.bvh");

// what any performer in front of the sensor satisfies, frame by frame
void expect_standing_in_front(const Performance& p, double distance_m) {
  for (const PersonFrame& f : p.frames) {
    const Vec3 root = f.at(Joint::kSpineBase);
    ASSERT_NEAR(root.z(), distance_m, 0.4);
    ASSERT_NEAR(root.x(), 0.0, 0.4);
    // upright: head above neck above spine base above the knees above the ankles
    ASSERT_GT(f.at(Joint::kHead).y(), f.at(Joint::kNeck).y());
    ASSERT_GT(f.at(Joint::kNeck).y(), root.y());
    ASSERT_GT(root.y(), f.at(Joint::kKneeLeft).y());
    ASSERT_GT(f.at(Joint::kKneeRight).y(), f.at(Joint::kAnkleRight).y());
    // feet near the floor, 1 m below the sensor
    ASSERT_NEAR(std::min(f.at(Joint::kAnkleLeft).y(), f.at(Joint::kAnkleRight).y()), -1.0, 0.2);
  }
  // facing the sensor: the person's left at the sensor's right (-x)
  const PersonFrame& first = p.frames.front();
  EXPECT_LT(first.at(Joint::kHipLeft).x(), first.at(Joint::kHipRight).x());
  EXPECT_LT(first.at(Joint::kShoulderLeft).x(), first.at(Joint::kShoulderRight).x());
}

TEST(BvhPerformer, CmuWalkStandsInFrontOfTheSensor) {
  KW_REQUIRE_FILE(kCmuWalk);
  const Performance p = read_bvh_performance(kCmuWalk);
  EXPECT_EQ(p.format, "bvh");
  // 344 frames at 120 Hz, the first a T-pose
  ASSERT_EQ(p.frames.size(), 343u);
  ASSERT_EQ(p.warnings.size(), 1u);
  EXPECT_NE(p.warnings[0].find("calibration pose"), std::string::npos);
  EXPECT_NEAR(p.frames[120].time_s, 120 * 0.0083333, 1e-9);
  expect_standing_in_front(p, 2.5);
  // in place: the hips stay at the distance
  for (const PersonFrame& f : p.frames) EXPECT_NEAR(f.at(Joint::kSpineBase).z(), 2.5, 0.15);
  const BvhPerformerOptions keep{.drop_calibration_pose = false};
  EXPECT_EQ(read_bvh_performance(kCmuWalk, keep).frames.size(), 344u);
  for (TrackingState s : p.frames[0].tracking) EXPECT_EQ(s, TrackingState::kTracked);
  // CMU's skeleton (x 0.056444): head 0.45 m above the hips, shoulders 0.25 - 0.45 m apart,
  // arms down (not the T-pose)
  const PersonFrame& f = p.frames[0];
  EXPECT_GT(f.at(Joint::kHead).y() - f.at(Joint::kSpineBase).y(), 0.4);
  EXPECT_LT(f.at(Joint::kWristLeft).y(), f.at(Joint::kElbowLeft).y() - 0.15);
  EXPECT_LT(f.at(Joint::kHead).y() - f.at(Joint::kSpineBase).y(), 0.9);
  const double shoulders = (f.at(Joint::kShoulderLeft) - f.at(Joint::kShoulderRight)).norm();
  EXPECT_GT(shoulders, 0.25);
  EXPECT_LT(shoulders, 0.45);
}

TEST(BvhPerformer, CmuWalkTravellingWalksTowardTheSensor) {
  KW_REQUIRE_FILE(kCmuWalk);
  BvhPerformerOptions options;
  options.in_place = false;
  const Performance p = read_bvh_performance(kCmuWalk, options);
  // the clip walks ~3.4 m forward: toward the sensor, along -z
  const double travel =
      p.frames.back().at(Joint::kSpineBase).z() - p.frames.front().at(Joint::kSpineBase).z();
  EXPECT_NEAR(travel, -3.4, 0.4);
  EXPECT_NEAR(p.frames.front().at(Joint::kSpineBase).z(), 2.5, 1e-9);
}

TEST(BvhPerformer, BaseWalkStandsInFrontOfTheSensor) {
  KW_REQUIRE_FILE(kBaseWalk);
  const Performance p = read_bvh_performance(kBaseWalk);
  ASSERT_EQ(p.frames.size(), 129u);  // 129 frames at 30 Hz, no calibration pose
  EXPECT_TRUE(p.warnings.empty());
  EXPECT_NEAR(p.frames[30].time_s, 1.0, 1e-9);
  expect_standing_in_front(p, 2.5);
  // the project's skeleton has no hands: those joints are inferred
  EXPECT_EQ(p.frames[0].state(Joint::kHandLeft), TrackingState::kInferred);
  EXPECT_EQ(p.frames[0].state(Joint::kSpineShoulder), TrackingState::kInferred);
  EXPECT_EQ(p.frames[0].state(Joint::kElbowRight), TrackingState::kTracked);
  // the hand lies beyond the wrist along the forearm
  const PersonFrame& f = p.frames[0];
  const Vec3 forearm = f.at(Joint::kWristLeft) - f.at(Joint::kElbowLeft);
  const Vec3 hand = f.at(Joint::kHandLeft) - f.at(Joint::kWristLeft);
  EXPECT_NEAR(hand.norm(), 0.08 * forearm.norm(), 1e-9);
  EXPECT_GT(hand.normalized().dot(forearm.normalized()), 1 - 1e-9);
}

TEST(BvhPerformer, OptionsMoveTheSensor) {
  KW_REQUIRE_FILE(kBaseWalk);
  BvhPerformerOptions options;
  options.distance_m = 4.0;
  options.sensor_height_m = 0.5;
  const Performance near = read_bvh_performance(kBaseWalk);
  const Performance far = read_bvh_performance(kBaseWalk, options);
  const Vec3 shift = far.frames[7].at(Joint::kHead) - near.frames[7].at(Joint::kHead);
  EXPECT_LT((shift - Vec3(0, 0.5, 1.5)).norm(), 1e-9);
}

// The same map as the retargeting: any of the fixture layouts stands in front of the sensor, every
// Kinect joint from a joint of the file where it has one.
TEST(BvhPerformer, EveryFixtureLayoutStandsInFrontOfTheSensor) {
  Motion m;
  for (int f = 0; f < 3; ++f)
    m.frames.push_back(Pose::rest(test::fixture_character(), Vec3(0.01 * f, 0, 0.924)));
  for (const test::FixtureLayout& layout : test::fixture_layouts()) {
    const std::string text = format_bvh(test::fixture_clip(layout, m), layout.units);
    const BvhImport in = import_bvh(text, layout.name);
    const Performance p = bvh_performance(in.clip, in.map, layout.name);
    ASSERT_EQ(p.frames.size(), 3u) << layout.name;
    expect_standing_in_front(p, 2.5);
    const PersonFrame& f = p.frames[0];
    EXPECT_EQ(f.state(Joint::kElbowLeft), TrackingState::kTracked) << layout.name;
    EXPECT_NEAR((f.at(Joint::kKneeLeft) - f.at(Joint::kAnkleLeft)).norm(),
                -test::fixture_character()[kFootL].offset.z(), 1e-6)
        << layout.name;
  }
}

TEST(BvhPerformer, AnUnknownSkeletonIsRefused) {
  const std::string text =
      "HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\nCHANNELS 3 Xposition Yposition Zposition\n"
      "End Site\n{\nOFFSET 0 1 0\n}\n}\nMOTION\nFrames: 1\nFrame Time: 0.1\n0 0 0\n";
  try {
    bvh_performance(parse_bvh(text, "odd.bvh", {1.0, 'y'}), "odd.bvh");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "odd.bvh");
    EXPECT_NE(e.problem().find("cannot map this skeleton onto the character"), std::string::npos);
  }
}

}  // namespace
}  // namespace kw

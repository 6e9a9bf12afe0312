// BlazePose world landmarks onto Kinect joints: axes, inferred joints, visibility, the JSON-lines
// reader. tests/data/input/blazepose_standing.jsonl is synthetic (a standing person, written for
// these tests): frames at t = 100, 100.0333 (left knee hidden, right wrist doubtful), an empty
// frame, 100.1 (everything 3 cm to the image's right).
#include "input/blazepose.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "test_frames.h"

namespace kw {
namespace {

constexpr double kTight = 1e-12;

void expect_near(const Vec3& actual, const Vec3& expected, const char* what) {
  EXPECT_LT((actual - expected).norm(), kTight) << what << ": " << actual.transpose();
}

TEST(BlazePose, ReadsTheFixture) {
  const Performance p = read_blazepose_jsonl(test::input_data("blazepose_standing.jsonl"));
  EXPECT_EQ(p.format, "blazepose");
  ASSERT_EQ(p.frames.size(), 4u);
  EXPECT_EQ(p.frames[0].time_s, 0.0);
  EXPECT_NEAR(p.frames[1].time_s, 0.0333, 1e-9);
  EXPECT_NEAR(p.frames[3].time_s, 0.1, 1e-9);
  EXPECT_FALSE(p.frames[2].body_present);
  EXPECT_TRUE(p.frames[3].body_present);
  EXPECT_TRUE(p.warnings.empty());
}

TEST(BlazePose, JointsAreInKinectCameraSpaceWithYUp) {
  const Performance p = read_blazepose_jsonl(test::input_data("blazepose_standing.jsonl"));
  const PersonFrame& f = p.frames[0];
  // hips (+-0.1, 0, 0) in BlazePose -> spine base at the hip centre, 2.5 m in front
  expect_near(f.at(Joint::kSpineBase), Vec3(0, 0, 2.5), "SpineBase");
  // the person's left (BlazePose +x, the image's right) is the sensor's right: Kinect -x
  expect_near(f.at(Joint::kHipLeft), Vec3(-0.1, 0, 2.5), "HipLeft");
  // shoulders at y = -0.5 (up, in BlazePose's y-down) -> +0.5
  expect_near(f.at(Joint::kShoulderLeft), Vec3(-0.18, 0.5, 2.5), "ShoulderLeft");
  expect_near(f.at(Joint::kShoulderRight), Vec3(0.18, 0.5, 2.5), "ShoulderRight");
  expect_near(f.at(Joint::kFootLeft), Vec3(-0.11, -0.88, 2.4), "FootLeft (foot index)");
  expect_near(f.at(Joint::kHandTipRight), Vec3(0.21, -0.12, 2.48), "HandTipRight (index)");
  // inferred joints from their neighbours
  expect_near(f.at(Joint::kSpineShoulder), Vec3(0, 0.5, 2.5), "SpineShoulder");
  expect_near(f.at(Joint::kSpineMid), Vec3(0, 0.58 * 0.5, 2.5), "SpineMid");
  expect_near(f.at(Joint::kHead), Vec3(0, 0.66, 2.5), "Head (ear midpoint)");
  expect_near(f.at(Joint::kNeck), Vec3(0, 0.5 + 0.35 * 0.16, 2.5), "Neck");
  expect_near(f.at(Joint::kHandLeft), Vec3(-0.2125, -0.07, 2.495), "HandLeft");
  for (Joint j : {Joint::kSpineBase, Joint::kSpineMid, Joint::kNeck, Joint::kHead,
                  Joint::kSpineShoulder, Joint::kHandLeft, Joint::kHandRight}) {
    EXPECT_EQ(f.state(j), TrackingState::kInferred) << joint_name(j);
  }
  for (Joint j : {Joint::kShoulderLeft, Joint::kWristRight, Joint::kKneeLeft, Joint::kFootRight}) {
    EXPECT_EQ(f.state(j), TrackingState::kTracked) << joint_name(j);
  }
  // the last frame: everything 3 cm to the image's right = 3 cm to Kinect -x
  expect_near(p.frames[3].at(Joint::kSpineBase), Vec3(-0.03, 0, 2.5), "SpineBase, frame 4");
}

TEST(BlazePose, VisibilityGivesTheTrackingState) {
  const Performance p = read_blazepose_jsonl(test::input_data("blazepose_standing.jsonl"));
  const PersonFrame& f = p.frames[1];
  EXPECT_EQ(f.state(Joint::kKneeLeft), TrackingState::kNotTracked);  // visibility 0.05
  EXPECT_EQ(f.state(Joint::kWristRight), TrackingState::kInferred);  // 0.3
  EXPECT_EQ(f.state(Joint::kHandRight), TrackingState::kInferred);   // from the wrist
  EXPECT_EQ(f.state(Joint::kKneeRight), TrackingState::kTracked);    // 0.95
}

TEST(BlazePose, AnInferredJointIsNotTrackedWhereANeighbourIsNot) {
  BlazePoseLandmarks landmarks;
  for (BlazePoseLandmark& l : landmarks) l.visibility = 1.0;
  landmarks[23].visibility = 0.0;  // left hip
  const PersonFrame f = kinect_frame_from_blazepose(landmarks, 0.0);
  EXPECT_EQ(f.state(Joint::kHipLeft), TrackingState::kNotTracked);
  EXPECT_EQ(f.state(Joint::kSpineBase), TrackingState::kNotTracked);
  EXPECT_EQ(f.state(Joint::kSpineMid), TrackingState::kNotTracked);
  EXPECT_EQ(f.state(Joint::kSpineShoulder), TrackingState::kInferred);
}

TEST(BlazePose, OptionsPlaceTheHips) {
  BlazePoseLandmarks landmarks;
  BlazePoseOptions options;
  options.hip_centre_m = Vec3(0.5, -0.3, 3.0);
  const PersonFrame f = kinect_frame_from_blazepose(landmarks, 2.0, options);
  expect_near(f.at(Joint::kSpineBase), options.hip_centre_m, "SpineBase");
  EXPECT_EQ(f.time_s, 2.0);
}

TEST(BlazePose, HugeOrDeeplyNestedLinesAreRefusedCleanly) {
  try {
    parse_blazepose_jsonl(std::string(2 << 20, ' ') + "{}", "long.jsonl");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(e.problem().find("too long"), std::string::npos) << e.what();
  }
  // 500000 nested arrays: parsed and destroyed without recursion, then refused
  const std::string deep = std::string(500'000, '[') + std::string(500'000, ']');
  try {
    parse_blazepose_jsonl(deep, "deep.jsonl");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(e.problem().find("expected a JSON object"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace kw

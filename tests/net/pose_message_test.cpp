#include "net/pose_message.h"

#include <gtest/gtest.h>

#include <string>

#include "core/error.h"
#include "input/blazepose.h"
#include "net/pose_json.h"

namespace kw {
namespace {

using nlohmann::json;

// the parser's error for `message`, or "" if it parsed
std::string error_of(const std::string& text) {
  try {
    parse_pose_message(text);
    return "";
  } catch (const InputError& e) {
    return e.problem();
  }
}

TEST(PoseMessage, KinectMessageGivesTheFrame) {
  const PersonFrame frame = parse_pose_message(test::kinect_pose_json(1.5).dump());
  EXPECT_DOUBLE_EQ(frame.time_s, 1.5);
  EXPECT_TRUE(frame.body_present);
  EXPECT_FALSE(frame.has_orientations);
  for (int j = 0; j < kJointCount; ++j) {
    EXPECT_TRUE(frame.positions[j].isApprox(test::test_joint_position(j))) << j;
    EXPECT_EQ(frame.tracking[j], j == 3 ? TrackingState::kInferred : TrackingState::kTracked);
  }
  EXPECT_EQ(frame.hand_left, HandState::kClosed);
  EXPECT_EQ(frame.hand_right, HandState::kUnknown);
}

TEST(PoseMessage, OrientationsAreReadAsWxyzAndZeroMeansLeaf) {
  json message = test::kinect_pose_json();
  json orientations = json::array();
  for (int j = 0; j < kJointCount; ++j) {
    orientations.push_back(j == 7 ? json{0, 0, 0, 0} : json{0.0, 0.0, 1.0, 0.0});  // 180° about y
  }
  message["orientations"] = orientations;
  const PersonFrame frame = parse_pose_message(message.dump());
  EXPECT_TRUE(frame.has_orientations);
  EXPECT_DOUBLE_EQ(frame.orientations[0].y(), 1.0);
  EXPECT_DOUBLE_EQ(frame.orientations[0].w(), 0.0);
  EXPECT_TRUE(frame.orientations[7].isApprox(Quat::Identity()));
}

TEST(PoseMessage, NoBodyNeedsNoJoints) {
  const PersonFrame frame =
      parse_pose_message(R"({"type":"pose","version":1,"time":3,"body":false})");
  EXPECT_FALSE(frame.body_present);
  EXPECT_EQ(frame.tracking[0], TrackingState::kNotTracked);
}

TEST(PoseMessage, TrackingDefaultsToTracked) {
  json message = test::kinect_pose_json();
  message.erase("tracking");
  const PersonFrame frame = parse_pose_message(message.dump());
  for (int j = 0; j < kJointCount; ++j) EXPECT_EQ(frame.tracking[j], TrackingState::kTracked);
}

TEST(PoseMessage, BlazePoseVariantIsMappedOntoKinectJoints) {
  const PersonFrame frame = parse_pose_message(test::blazepose_json(2.0).dump());
  EXPECT_DOUBLE_EQ(frame.time_s, 2.0);
  // left elbow is landmark 13 at (0.13, -0.26, 0.065): Kinect camera space flips x and y, and
  // the hip centre is put in front of the sensor
  const Vec3 expected = Vec3(-0.13, 0.26, 0.065) + default_blazepose_options().hip_centre_m;
  EXPECT_TRUE(frame.at(Joint::kElbowLeft).isApprox(expected)) << frame.at(Joint::kElbowLeft);
  EXPECT_EQ(frame.state(Joint::kElbowLeft), TrackingState::kTracked);
  EXPECT_EQ(frame.state(Joint::kSpineMid), TrackingState::kInferred);
}

TEST(PoseMessage, EveryBrokenFieldIsNamed) {
  const json good = test::kinect_pose_json();
  struct Case {
    const char* what;
    json message;
    const char* expected;  // part of the error
  };
  auto with = [&](const char* key, json value) {
    json m = good;
    m[key] = std::move(value);
    return m;
  };
  auto without = [&](const char* key) {
    json m = good;
    m.erase(key);
    return m;
  };
  json short_joint = good;
  short_joint["joints"][3] = {1.0, 2.0};
  json string_coordinate = good;
  string_coordinate["joints"][5][1] = "1.0";
  json absurd = good;
  absurd["joints"][0][2] = 1e9;
  json bad_state = good;
  bad_state["tracking"][4] = 3;
  json bad_quat = good;
  bad_quat["orientations"] = json::array();
  for (int j = 0; j < kJointCount; ++j) bad_quat["orientations"].push_back({2, 0, 0, 0});
  json short_landmarks = test::blazepose_json();
  short_landmarks["landmarks"].erase(0);
  json bad_visibility = test::blazepose_json();
  bad_visibility["landmarks"][2][3] = 1.5;

  const Case cases[] = {
      {"missing time", without("time"), "missing field 'time'"},
      {"negative time", with("time", -1), "time:"},
      {"time as string", with("time", "now"), "time: expected a number"},
      {"missing joints", without("joints"), "missing field 'joints'"},
      {"24 joints", with("joints", json(std::vector<json>(24, json{0, 0, 0}))),
       "joints: expected 25 elements, got 24"},
      {"joint of two", short_joint, "joints[3] (Head): expected 3 elements, got 2"},
      {"string coordinate", string_coordinate, "joints[5] (ElbowLeft)[1]: expected a number"},
      {"absurd coordinate", absurd, "joints[0] (SpineBase)[2]"},
      {"tracking 3", bad_state, "tracking[4] (ShoulderLeft)"},
      {"non-unit quaternion", bad_quat, "quaternion norm"},
      {"hand state", with("hands", {{"left", "fist"}}), "hands.left"},
      {"hands not object", with("hands", 3), "hands: expected an object"},
      {"unknown field", with("tracknig", 1), "unknown field 'tracknig'"},
      {"body not bool", with("body", 1), "body: expected true or false"},
      {"unknown format", with("format", "openpose"), "format: expected kinect or blazepose"},
      {"wrong version", with("version", 2), "version"},
      {"wrong type", with("type", "control"), "command"},
      {"32 landmarks", short_landmarks, "landmarks: expected 33 elements, got 32"},
      {"visibility > 1", bad_visibility, "landmarks[2][3]"},
  };
  for (const Case& c : cases) {
    const std::string error = error_of(c.message.dump());
    EXPECT_NE(error.find(c.expected), std::string::npos)
        << c.what << ": got \"" << error << "\", expected it to contain \"" << c.expected << "\"";
  }
}

TEST(PoseMessage, GarbageTextGivesAnInputErrorNeverACrash) {
  const std::string texts[] = {
      "",
      "{",
      "null",
      "[1,2,3]",
      "\"pose\"",
      "{\"type\":1}",
      "{\"type\":\"pose\"}",
      "{\"type\":\"pose\",\"version\":1.5}",
      "{\"type\":\"pose\",\"version\":1,\"time\":1e999}",
      "{\"type\":\"pose\",\"version\":1,\"time\":NaN}",
      std::string("{\"type\":\"pose\"\0,\"version\":1}", 28),
      "\xff\xfe garbage",
      std::string(100000, '['),  // deep nesting
      std::string(50000, '[') + std::string(50000, ']'),
  };
  for (const std::string& text : texts) {
    EXPECT_THROW(parse_pose_message(text), InputError) << text.substr(0, 40);
  }
}

TEST(PoseMessage, ParseErrorsSayWhere) {
  const std::string error = error_of("{\"type\": \"pose\", oops}");
  EXPECT_NE(error.find("not valid JSON"), std::string::npos) << error;
  EXPECT_NE(error.find("column"), std::string::npos) << error;
}

// the writer is the reader's inverse: every field of a frame survives the round trip
TEST(PoseMessageWriter, RoundTripsEveryField) {
  PersonFrame f;
  f.time_s = 12.25;
  f.has_orientations = true;
  f.hand_left = HandState::kLasso;
  f.hand_right = HandState::kNotTracked;
  for (int j = 0; j < kJointCount; ++j) {
    f.positions[j] = test::test_joint_position(j);
    f.tracking[j] = static_cast<TrackingState>(j % 3);
    f.orientations[j] = Quat(Eigen::AngleAxisd(0.1 * j, Vec3(0, 1, 0)));
  }
  const PersonFrame g = parse_pose_message(write_pose_message(f));
  EXPECT_DOUBLE_EQ(g.time_s, 12.25);
  EXPECT_TRUE(g.has_orientations);
  EXPECT_EQ(g.hand_left, HandState::kLasso);
  EXPECT_EQ(g.hand_right, HandState::kNotTracked);
  for (int j = 0; j < kJointCount; ++j) {
    EXPECT_TRUE(g.positions[j].isApprox(f.positions[j])) << j;
    EXPECT_EQ(g.tracking[j], f.tracking[j]) << j;
    EXPECT_TRUE(g.orientations[j].isApprox(f.orientations[j])) << j;
  }
}

// parts left out are absent from the message (the reader's defaults apply); no body: no joints
TEST(PoseMessageWriter, LeavesOutWhatItIsToldToAndBodylessFrames) {
  PersonFrame f;
  f.time_s = 1.0;
  f.has_orientations = true;
  f.hand_left = HandState::kClosed;
  const json joints_only =
      pose_message_json(f, {.tracking = false, .orientations = false, .hands = false});
  EXPECT_FALSE(joints_only.contains("tracking"));
  EXPECT_FALSE(joints_only.contains("orientations"));
  EXPECT_FALSE(joints_only.contains("hands"));
  EXPECT_EQ(parse_pose_message(joints_only.dump()).tracking[0], TrackingState::kTracked);
  f.hand_left = HandState::kUnknown;
  f.has_orientations = false;
  const json unknown = pose_message_json(f);
  EXPECT_FALSE(unknown.contains("hands"));
  EXPECT_FALSE(unknown.contains("orientations"));
  f.body_present = false;
  EXPECT_EQ(write_pose_message(f), R"({"body":false,"time":1.0,"type":"pose","version":1})");
  EXPECT_FALSE(parse_pose_message(write_pose_message(f)).body_present);
}

}  // namespace
}  // namespace kw

// The skeleton map finds the character's bodies in skeletons of many sources, and refuses, with
// an error naming what is missing, the skeletons it cannot place.
#include "bvh/bvh_skeleton_map.h"

#include <gtest/gtest.h>

#include <string>

#include "core/error.h"
#include "support/layout_fixtures.h"
#include "support/test_data.h"

namespace kw {
namespace {

// a clip of a layout, two frames of the standing character
BvhClip standing(const test::FixtureLayout& layout) {
  Motion m;
  m.frames = {Pose::rest(test::fixture_character(), Vec3(0, 0, 0.924)),
              Pose::rest(test::fixture_character(), Vec3(0.01, 0, 0.924))};
  return test::fixture_clip(layout, m);
}

std::string joint_of(const BvhClip& clip, const BvhSkeletonMap& map, const std::string& body) {
  for (const auto& [b, j] : map.mapped())
    if (b == body) return clip.joints[j].name;
  return "";
}

// the problem of the InputError `f` throws, or "" if none
template <typename F>
std::string refusal(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.problem();
  }
  return "";
}

TEST(BvhSkeletonMap, EveryFixtureLayoutMapsToTheExpectedJoints) {
  for (const test::FixtureLayout& layout : test::fixture_layouts()) {
    const BvhClip clip = standing(layout);
    const BvhSkeletonMap map = map_bvh_skeleton(clip, layout.name);
    EXPECT_EQ(map.layout, "auto") << layout.name;
    for (const auto& [body, joint] : layout.expected)
      EXPECT_EQ(joint_of(clip, map, body), joint) << layout.name << " " << body;
    // every joint is either one of the 14 bodies or folded away
    EXPECT_EQ(map.mapped().size() + map.ignored.size(), clip.joints.size()) << layout.name;
  }
}

// Twist bones are folded in: the segment's last joint drives the body.
TEST(BvhSkeletonMap, TwistBonesDriveTheirSegment) {
  const BvhClip clip = standing(test::four_spine_layout());
  const BvhSkeletonMap map = map_bvh_skeleton(clip, "four_spine");
  EXPECT_EQ(clip.joints[map.arms[0].upper].name, "Character1_LeftArm");
  EXPECT_EQ(clip.joints[map.arms[0].upper_driver].name, "Character1_LeftArmRoll");
  EXPECT_EQ(clip.joints[map.arms[1].middle_driver].name, "Character1_RightForeArmRoll");
  EXPECT_EQ(clip.joints[map.legs[0].upper_driver].name, "Character1_LeftUpLegRoll");
  EXPECT_EQ(map.spine.size(), 4u);
}

TEST(BvhSkeletonMap, TheCmuWalkMapsAsItsOldTableDid) {
  const std::string path = test::shared_data("mocap/cmu_02_01_walk.bvh");
  KW_REQUIRE_FILE(path);
  const BvhClip clip = read_bvh(path);
  const BvhSkeletonMap map = map_bvh_skeleton(clip, path);
  const std::vector<std::pair<std::string, std::string>> table = {
      {"pelvis", "Hips"},          {"abdomen", "LowerBack"},      {"chest", "Spine1"},
      {"head", "Neck1"},           {"upper_arm_l", "LeftArm"},    {"forearm_l", "LeftForeArm"},
      {"upper_arm_r", "RightArm"}, {"forearm_r", "RightForeArm"}, {"thigh_l", "LeftUpLeg"},
      {"shin_l", "LeftLeg"},       {"foot_l", "LeftFoot"},        {"thigh_r", "RightUpLeg"},
      {"shin_r", "RightLeg"},      {"foot_r", "RightFoot"}};
  for (const auto& [body, joint] : table) EXPECT_EQ(joint_of(clip, map, body), joint) << body;
}

TEST(BvhSkeletonMap, ThePoserLayoutMapsAsItsOldTableDid) {
  const std::string path = std::string(test::kAssimpBvhDir) + "/Boxing_Toes.bvh";
  KW_REQUIRE_FILE(path);
  const BvhClip clip = read_bvh(path);
  const BvhSkeletonMap map = map_bvh_skeleton(clip, path);
  const std::vector<std::pair<std::string, std::string>> table = {{"pelvis", "Hips"},
                                                                  {"abdomen", "Ab"},
                                                                  {"chest", "Chest"},
                                                                  {"head", "Neck"},
                                                                  {"upper_arm_l", "LeftShoulder"},
                                                                  {"forearm_r", "RightElbow"},
                                                                  {"thigh_l", "LeftHip"},
                                                                  {"shin_r", "RightKnee"},
                                                                  {"foot_l", "LeftAnkle"}};
  for (const auto& [body, joint] : table) EXPECT_EQ(joint_of(clip, map, body), joint) << body;
}

TEST(BvhSkeletonMap, AMissingLegIsRefusedNamingWhatIsMissing) {
  const BvhClip clip = standing(test::without(test::mixamo_like_layout(), "RightUpLeg"));
  const std::string problem = refusal([&] { map_bvh_skeleton(clip, "one_leg.bvh"); });
  EXPECT_NE(problem.find("cannot map this skeleton onto the character"), std::string::npos)
      << problem;
  EXPECT_NE(problem.find("not found: thigh_r (right up leg/thigh/hip), shin_r (right "
                         "leg/knee/shin/calf), foot_r (right foot/ankle)"),
            std::string::npos)
      << problem;
  EXPECT_NE(problem.find("joints not placed: none"), std::string::npos) << problem;
  EXPECT_NE(problem.find("--map"), std::string::npos) << problem;
}

// The right leg's names lose their side: which leg is which cannot be told.
TEST(BvhSkeletonMap, SidelessLegsAreRefusedAsAmbiguous) {
  const BvhClip clip = standing(test::renamed(
      test::renamed(test::renamed(test::renamed(test::mixamo_like_layout(), "RightUpLeg", "UpLeg"),
                                  "RightLeg", "Leg"),
                    "RightFoot", "Foot"),
      "RightToe", "Toe"));
  const std::string problem = refusal([&] { map_bvh_skeleton(clip, "scrambled.bvh"); });
  EXPECT_NE(problem.find("left/right ambiguous: 'mixamorig:UpLeg', 'mixamorig:Leg', "
                         "'mixamorig:Foot' name no side"),
            std::string::npos)
      << problem;
  EXPECT_NE(problem.find("not found: thigh_r"), std::string::npos) << problem;
}

// Names that say left on the right are refused, not used: the toes show which way is forward.
TEST(BvhSkeletonMap, SwappedLegsAreRefusedAsAmbiguous) {
  // every joint of the two legs renamed Left <-> Right
  test::FixtureLayout l = test::sfu_like_layout();
  for (test::FixtureJoint& j : l.joints) {
    for (std::string* s : {&j.name, &j.parent}) {
      const bool leg = s->find("Leg") != std::string::npos ||
                       s->find("Foot") != std::string::npos || s->find("Toe") != std::string::npos;
      if (!leg) continue;
      if (s->rfind("Left", 0) == 0)
        *s = "Right" + s->substr(4);
      else if (s->rfind("Right", 0) == 0)
        *s = "Left" + s->substr(5);
    }
  }
  const BvhClip clip = standing(l);
  const std::string problem = refusal([&] { map_bvh_skeleton(clip, "swapped.bvh"); });
  EXPECT_NE(problem.find("left/right ambiguous: the thigh named left, 'LeftUpLeg', is on the "
                         "right of 'RightUpLeg'"),
            std::string::npos)
      << problem;
}

TEST(BvhSkeletonMap, UnknownNamesAreListedAsNotPlaced) {
  test::FixtureLayout l = test::sfu_like_layout();
  for (test::FixtureJoint& j : l.joints) {
    for (std::string* s : {&j.name, &j.parent})
      if (!s->empty() && s->find("Left") != std::string::npos) *s = "j" + s->substr(4);
  }
  const BvhClip clip = standing(l);
  const std::string problem = refusal([&] { map_bvh_skeleton(clip, "odd.bvh"); });
  EXPECT_NE(problem.find(
                "not found: thigh_l (left up leg/thigh/hip), shin_l (left leg/knee/shin/calf), "
                "foot_l (left foot/ankle), upper_arm_l (left arm/upper arm/shoulder), forearm_l"),
            std::string::npos)
      << problem;
  EXPECT_NE(problem.find("joints not placed: 'jUpLeg', 'jLeg', 'jFoot'"), std::string::npos)
      << problem;
}

TEST(BvhSkeletonMap, ANameTablePlacesJointsTheRecogniserDoesNotKnow) {
  test::FixtureLayout l = test::sfu_like_layout();
  l = test::renamed(l, "LeftUpLeg", "lf_a");
  l = test::renamed(l, "LeftLeg", "lf_b");
  l = test::renamed(l, "LeftFoot", "lf_c");
  const BvhClip clip = standing(l);
  EXPECT_NE(refusal([&] { map_bvh_skeleton(clip, "lf.bvh"); }), "");
  const BvhNameTable table{"lf.json",
                           {{"thigh_l", "lf_a"}, {"shin_l", "lf_b"}, {"foot_l", "lf_c"}}};
  const BvhSkeletonMap map = map_bvh_skeleton(clip, "lf.bvh", &table);
  EXPECT_EQ(map.layout, "map");
  EXPECT_EQ(joint_of(clip, map, "thigh_l"), "lf_a");
  EXPECT_EQ(joint_of(clip, map, "foot_l"), "lf_c");
  EXPECT_EQ(joint_of(clip, map, "thigh_r"), "RightUpLeg");
  // a table naming a joint the file lacks
  const BvhNameTable wrong{"lf.json", {{"thigh_l", "nope"}}};
  const std::string problem = refusal([&] { map_bvh_skeleton(clip, "lf.bvh", &wrong); });
  EXPECT_NE(problem.find("role 'thigh_l' names joint 'nope'"), std::string::npos) << problem;
}

TEST(BvhSkeletonMap, ArmsOffTheHipsAreRefused) {
  test::FixtureLayout l = test::sfu_like_layout();
  for (test::FixtureJoint& j : l.joints)
    if (j.name.find("Shoulder") != std::string::npos) j.parent = "Hips";
  const BvhClip clip = standing(l);
  const std::string problem = refusal([&] { map_bvh_skeleton(clip, "arms.bvh"); });
  EXPECT_NE(problem.find("the arms do not branch from a spine above the pelvis 'Hips'"),
            std::string::npos)
      << problem;
}

TEST(BvhSkeletonMap, TheProjectsOwnNamesAreItsLayout) {
  test::FixtureLayout l;
  l.rest = test::posed({});
  const Skeleton& sk = test::fixture_character();
  for (int b = 0; b < sk.size(); ++b)
    l.joints.push_back(
        {sk[b].name, sk[b].parent < 0 ? "" : sk[sk[b].parent].name, b, Vec3::Zero()});
  const BvhSkeletonMap map = map_bvh_skeleton(standing(l), "kw.bvh");
  EXPECT_EQ(map.layout, "kw");
  EXPECT_TRUE(map.ignored.empty());
}

TEST(BvhSkeletonMap, NoJointsIsAnError) {
  EXPECT_THROW(map_bvh_skeleton(BvhClip{}, "empty.bvh"), InputError);
}

}  // namespace
}  // namespace kw

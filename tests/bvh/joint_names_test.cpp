// Joint names of many tools read as the same body parts and sides.
#include "bvh/joint_names.h"

#include <gtest/gtest.h>

namespace kw {
namespace {

struct Case {
  const char* name;
  JointKind kind;
  JointSide side;
};

TEST(JointNames, SpellingsOfManyToolsAreRecognised) {
  constexpr JointSide L = JointSide::kLeft, R = JointSide::kRight, N = JointSide::kNone;
  const Case cases[] = {
      {"Hips", JointKind::kHips, N},
      {"mixamorig:Hips", JointKind::kHips, N},
      {"Character1_Hips", JointKind::kHips, N},
      {"pelvis", JointKind::kHips, N},
      {"Bip01 Pelvis", JointKind::kHips, N},
      {"SpineBase", JointKind::kHips, N},
      {"LowerBack", JointKind::kSpine, N},
      {"Spine1", JointKind::kSpine, N},
      {"spine_03", JointKind::kSpine, N},
      {"Chest", JointKind::kSpine, N},
      {"Ab", JointKind::kSpine, N},
      {"Neck1", JointKind::kNeck, N},
      {"neck_01", JointKind::kNeck, N},
      {"Head", JointKind::kHead, N},
      {"HeadTop_End", JointKind::kEnd, N},
      {"LeftShoulder", JointKind::kShoulder, L},
      {"clavicle_r", JointKind::kClavicle, R},
      {"LeftCollar", JointKind::kClavicle, L},
      {"mixamorig:RightArm", JointKind::kUpperArm, R},
      {"upper_arm.L", JointKind::kUpperArm, L},
      {"upperarm_r", JointKind::kUpperArm, R},
      {"LeftForeArm", JointKind::kForearm, L},
      {"lowerarm_l", JointKind::kForearm, L},
      {"RightElbow", JointKind::kForearm, R},
      {"ElbowLeft", JointKind::kForearm, L},
      {"LeftHand", JointKind::kHand, L},
      {"WristRight", JointKind::kHand, R},
      {"LeftHandThumb", JointKind::kFinger, L},
      {"LThumb", JointKind::kFinger, L},
      {"LeftHandIndex1", JointKind::kFinger, L},
      {"LeftFingerBase", JointKind::kFinger, L},
      {"L_Wrist_End", JointKind::kEnd, L},
      {"HandTipLeft", JointKind::kEnd, L},
      {"LeftUpLeg", JointKind::kThigh, L},
      {"thigh_l", JointKind::kThigh, L},
      {"LHipJoint", JointKind::kThigh, L},
      {"RightHip", JointKind::kThigh, R},
      {"Bip01_R_Thigh", JointKind::kThigh, R},
      {"LeftLeg", JointKind::kShin, L},
      {"calf_r", JointKind::kShin, R},
      {"shin.R", JointKind::kShin, R},
      {"KneeLeft", JointKind::kShin, L},
      {"LeftFoot", JointKind::kFoot, L},
      {"RightAnkle", JointKind::kFoot, R},
      {"LeftToeBase", JointKind::kToe, L},
      {"ball_r", JointKind::kToe, R},
      {"LeftToe_End", JointKind::kEnd, L},
      {"Character1_LeftArmRoll", JointKind::kTwist, L},
      {"upperarm_twist_01_l", JointKind::kTwist, L},
      {"Root", JointKind::kUnknown, N},
      {"Prop1", JointKind::kUnknown, N},
      {"", JointKind::kUnknown, N},
  };
  for (const Case& c : cases) {
    const JointName n = read_joint_name(c.name);
    EXPECT_EQ(n.kind, c.kind) << c.name << " read as " << joint_kind_name(n.kind);
    EXPECT_EQ(n.side, c.side) << c.name;
  }
}

TEST(JointNames, WordsDropPrefixesSideAndNumbers) {
  const JointName n = read_joint_name("mixamorig:LeftUpLeg");
  ASSERT_EQ(n.words.size(), 2u);
  EXPECT_EQ(n.words[0], "up");
  EXPECT_EQ(n.words[1], "leg");
  EXPECT_EQ(read_joint_name("Character1_Spine2").words, std::vector<std::string>{"spine"});
}

// Odd bytes are only unknown names, never a crash.
TEST(JointNames, OddNamesAreUnknown) {
  for (const char* name : {"::", "|", "___", "L", "Left", "123", "\xff\xfe", "a:b|c:"}) {
    const JointName n = read_joint_name(name);
    EXPECT_EQ(n.kind, JointKind::kUnknown) << name;
  }
}

}  // namespace
}  // namespace kw

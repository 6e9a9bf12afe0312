#include "motion/retarget.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "character/character.h"
#include "core/error.h"
#include "kinematics/foot_geometry.h"
#include "kinematics/forward_kinematics.h"
#include "motion/foot_contact.h"
#include "motion/steps.h"
#include "reference/base_walk.h"
#include "reference/reference_summary.h"
#include "support/layout_fixtures.h"
#include "support/scratch_dir.h"
#include "support/test_data.h"

namespace kw {
namespace {

const Skeleton& character() {
  static const Skeleton sk = make_character();
  return sk;
}

// every frame finite, pelvis above the floor, and the feet standing on the floor in most frames
void expect_plausible(const Motion& m) {
  ASSERT_GT(m.size(), 0);
  std::vector<double> lowest;
  for (const Pose& p : m.frames) {
    ASSERT_TRUE(p.root_position.allFinite());
    EXPECT_GT(p.root_position.z(), 0.0);  // the boxer of Boxing_Toes.bvh goes down
    EXPECT_LT(p.root_position.z(), 2.5);  // 01_01 climbs playground equipment
    const double z = lowest_foot_point(character(), forward_kinematics(character(), p));
    lowest.push_back(z);
  }
  std::sort(lowest.begin(), lowest.end());
  EXPECT_NEAR(lowest[lowest.size() / 2], 0.0, 0.05);
}

TEST(Retarget, CmuWalkAt30HzWalksLikeAPerson) {
  const std::string path = test::shared_data("mocap/cmu_02_01_walk.bvh");
  KW_REQUIRE_FILE(path);
  const Motion m = load_motion_bvh(character(), path);
  EXPECT_DOUBLE_EQ(m.fps, 30.0);
  EXPECT_EQ(m.size(), 86);  // 343 frames at 120 Hz after the calibration frame = 2.85 s
  expect_plausible(m);
  const ReferenceSummary s = summarize_reference(character(), m);
  EXPECT_GE(s.speed_mps, 1.0);
  EXPECT_LE(s.speed_mps, 1.4);
  int swings = 0;
  for (const Step& st : s.steps) swings += st.type != StepType::kStop;
  EXPECT_GE(swings, 4);
  // turned to walk along +x
  EXPECT_GT(m.frames.back().root_position.x(), 2.5);
  EXPECT_LT(std::abs(m.frames.back().root_position.y()), 0.3);
}

// The knee bends as much as the source's: the angle between its thigh and shank bones.
TEST(Retarget, KneeFlexionFollowsTheSource) {
  const std::string path = test::shared_data("mocap/cmu_02_01_walk.bvh");
  KW_REQUIRE_FILE(path);
  const BvhClip clip = read_bvh(path);
  RetargetOptions o;
  o.drop_calibration_pose = false;
  const Motion m = retarget(character(), clip, detect_joint_map(character(), clip, path), o);
  ASSERT_EQ(m.size(), static_cast<int>(clip.frames.size()));
  const int hip = clip.find("LeftUpLeg"), knee = clip.find("LeftLeg"),
            ankle = clip.find("LeftFoot");
  for (int f = 1; f < m.size(); ++f) {
    // source joint positions by the clip's own FK
    std::vector<Vec3> pos(clip.joints.size());
    std::vector<Quat> rot(clip.joints.size());
    for (size_t j = 0; j < clip.joints.size(); ++j) {
      const int p = clip.joints[j].parent;
      const Vec3 t = clip.local_translation(f, j);
      const Quat r = clip.local_rotation(f, j);
      pos[j] = p < 0 ? t : Vec3(pos[p] + rot[p] * t);
      rot[j] = p < 0 ? r : Quat(rot[p] * r);
    }
    const Vec3 thigh = pos[knee] - pos[hip], shank = pos[ankle] - pos[knee];
    const double source = std::acos(thigh.normalized().dot(shank.normalized()));
    const double ours = hinge_angle(m.frames[f].rotations[kShinL], character()[kShinL].hinge_axis);
    ASSERT_NEAR(to_deg(ours), to_deg(source), 3.0) << "frame " << f;
  }
}

TEST(Retarget, AssimpCmuFilesParseAndRetarget) {
  for (const char* name : {"01_01.bvh", "01_03.bvh"}) {
    const std::string path = std::string(test::kAssimpBvhDir) + "/" + name;
    KW_REQUIRE_FILE(path);
    const BvhClip clip = read_bvh(path);
    EXPECT_EQ(detect_joint_map(character(), clip, path).layout, "auto") << name;
    expect_plausible(load_motion_bvh(character(), path));
  }
}

TEST(Retarget, PoserLayoutRetargets) {
  const std::string path = std::string(test::kAssimpBvhDir) + "/Boxing_Toes.bvh";
  KW_REQUIRE_FILE(path);
  const BvhClip clip = read_bvh(path);
  EXPECT_EQ(detect_joint_map(character(), clip, path).layout, "auto");
  const Motion m = load_motion_bvh(character(), path);
  EXPECT_EQ(m.size(), static_cast<int>((clip.frames.size() - 1) * clip.frame_time * 30.0) + 1);
  expect_plausible(m);
}

TEST(Retarget, OwnLayoutRoundTripsExactly) {
  const Motion walk = synthesize_base_walk(character());
  const auto path = std::filesystem::temp_directory_path() / "kw_retarget_roundtrip.bvh";
  write_motion_bvh(character(), walk, path.string());
  const Motion back = load_motion_bvh(character(), path.string());
  std::filesystem::remove(path);
  ASSERT_EQ(back.size(), walk.size());
  for (int f = 0; f < walk.size(); ++f) {
    const GlobalPose a = forward_kinematics(character(), walk.frames[f]);
    const GlobalPose b = forward_kinematics(character(), back.frames[f]);
    for (int i = 0; i < character().size(); ++i)
      ASSERT_LT((a.positions[i] - b.positions[i]).norm(), 1e-9) << "frame " << f << " body " << i;
  }
}

TEST(Retarget, UnknownLayoutIsAClearError) {
  BvhClip clip;
  clip.joints.push_back({"Root", -1, Vec3::Zero(), {}, Vec3::Zero(), false});
  try {
    detect_joint_map(character(), clip, "odd.bvh");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("odd.bvh"), std::string::npos);
  }
}

// The character's own walk written under six other layouts (names, extra joints, rest poses,
// units, up axes) reads back as the same walk: every joint angle within 1 degree, the same foot
// contacts (issue 19).
TEST(Retarget, SixLayoutsRoundTripToTheSameWalk) {
  const Motion walk = load_motion_bvh(character(), test::project_data("base_walk.bvh"));
  const FootContacts contacts = detect_foot_contacts(character(), walk);
  const auto dir = test::scratch_dir("retarget", "layouts");
  for (const test::FixtureLayout& layout : test::fixture_layouts()) {
    const std::string path = (dir / (layout.name + ".bvh")).string();
    write_bvh(path, test::fixture_clip(layout, walk), layout.units);
    const MotionImport in = import_motion_bvh(character(), path);
    EXPECT_EQ(in.map.layout, "auto") << layout.name;
    EXPECT_EQ(in.units.length_scale, layout.units.length_scale) << layout.name;
    EXPECT_EQ(in.units.up_axis, layout.units.up_axis) << layout.name;
    const Motion& back = in.motion;
    ASSERT_EQ(back.size(), walk.size()) << layout.name;
    // the root turned by one constant yaw (the walk is aligned to +x), the joints unchanged
    const Quat turn = back.frames[0].rotations[0] * walk.frames[0].rotations[0].conjugate();
    double worst_deg = 0.0;
    for (int f = 0; f < walk.size(); ++f) {
      const Pose &a = walk.frames[f], &b = back.frames[f];
      worst_deg =
          std::max(worst_deg, to_deg((turn * a.rotations[0]).angularDistance(b.rotations[0])));
      for (int i = 1; i < character().size(); ++i)
        worst_deg = std::max(worst_deg, to_deg(a.rotations[i].angularDistance(b.rotations[i])));
      const Vec3 travel = turn * (a.root_position - walk.frames[0].root_position);
      ASSERT_LT((travel - (b.root_position - back.frames[0].root_position)).norm(), 0.005)
          << layout.name << " frame " << f;
    }
    EXPECT_LE(worst_deg, 1.0) << layout.name;
    std::printf("%s: worst joint angle difference %.2e deg\n", layout.name.c_str(), worst_deg);
    const FootContacts c = detect_foot_contacts(character(), back);
    EXPECT_EQ(c.left, contacts.left) << layout.name;
    EXPECT_EQ(c.right, contacts.right) << layout.name;
  }
}

// Twist bones carry part of the twist: a map that used the segment's first joint would be off.
TEST(Retarget, TwistBonesAreFoldedIntoTheirBody) {
  const Motion walk = load_motion_bvh(character(), test::project_data("base_walk.bvh"));
  const test::FixtureLayout layout = test::four_spine_layout();
  const BvhClip clip = test::fixture_clip(layout, walk);
  const JointMap map = detect_joint_map(character(), clip, "four_spine");
  EXPECT_EQ(map.entry("upper_arm_l").source, "Character1_LeftArmRoll");
  EXPECT_EQ(map.entry("upper_arm_l").source_bone_start, "Character1_LeftArm");
  EXPECT_EQ(map.entry("upper_arm_l").source_bone_end, "Character1_LeftForeArm");
  EXPECT_EQ(map.entry("forearm_r").source, "Character1_RightForeArmRoll");
  EXPECT_EQ(map.entry("forearm_r").source_bone_end, "Character1_RightHand");
}

TEST(Resample, HalvesTheRateAndInterpolates) {
  Motion m;
  m.fps = 60;
  for (int f = 0; f < 61; ++f) m.frames.push_back(Pose::rest(character(), Vec3(f / 60.0, 0, 0.9)));
  const Motion r = resample(m, 30);
  ASSERT_EQ(r.size(), 31);
  EXPECT_NEAR(r.frames[15].root_position.x(), 0.5, 1e-12);
  EXPECT_NEAR(r.duration(), 1.0, 1e-12);
}

}  // namespace
}  // namespace kw

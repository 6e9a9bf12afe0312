// Test fixtures for the retargeting map: the character's own walk written as BVH files of other
// skeletons (other names, extra joints, rest poses, units and up axes), so that reading one back
// must give the walk again.
//
// A layout lists its joints, each moving with one of the character's bodies at a point of that
// body; its rest pose is the character posed so (T-pose, A-pose, CMU's, ...). Each joint's
// orientation in a frame is its body's times the inverse of the body's rest rotation, so positions
// agree with the character's forward kinematics joint for joint. Each joint must sit at a point
// fixed in its parent joint's body (a body's origin, or any point of the same body).
#pragma once

#include <algorithm>
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "bvh/bvh.h"
#include "character/anthropometry.h"
#include "character/character.h"
#include "kinematics/forward_kinematics.h"
#include "motion/motion.h"

namespace kw::test {

struct FixtureJoint {
  std::string name;
  std::string parent;         // "" for the root
  int body = -1;              // the character body it moves with; -1: the world (a fixed root)
  Vec3 point = Vec3::Zero();  // in the body's frame (the world's for -1), m
  // a twist about the bone to its first child, undone by that child: the body's orientation is
  // only the segment's last joint's (twist bones are folded in, not ignored)
  double twist_deg = 0.0;
};

struct FixtureLayout {
  std::string name;
  std::vector<FixtureJoint> joints;
  Pose rest;                                   // the character posed as the file's rest pose
  BvhUnits units{1.0, 'y'};                    // how the file is written
  std::array<int, 3> rotation_order{2, 1, 0};  // world axes, composed left to right
  bool position_channels_everywhere = false;   // every joint with 3 position channels (Mixamo)
  double facing_deg = 0.0;                     // the whole file (rest and motion) turned about up
  std::vector<std::pair<std::string, std::string>> expected;  // body -> joint the map must find
};

inline const Skeleton& fixture_character() {
  static const Skeleton sk = make_character();
  return sk;
}

// the character's global rotations of a pose given by some local rotations of its rest
inline Pose posed(std::initializer_list<std::pair<int, Quat>> locals) {
  Pose p = Pose::rest(fixture_character(), Vec3(0, 0, 0.924));
  for (const auto& [body, q] : locals) p.rotations[body] = q;
  return p;
}
inline Quat about_x(double deg) {
  return Quat(Eigen::AngleAxisd(deg * kPi / 180.0, Vec3::UnitX()));
}

// Writes the motion as the layout's BVH clip (metres, world axes; format_bvh with layout.units
// gives the file).
inline BvhClip fixture_clip(const FixtureLayout& layout, const Motion& motion) {
  const Skeleton& sk = fixture_character();
  const Quat turn(Eigen::AngleAxisd(layout.facing_deg * kPi / 180.0, kUp));
  const int n = static_cast<int>(layout.joints.size());
  BvhClip clip;
  clip.frame_time = motion.frame_time();
  std::vector<int> parent(n, -1);
  for (int j = 0; j < n; ++j) {
    const FixtureJoint& fj = layout.joints[j];
    BvhJoint joint;
    joint.name = fj.name;
    for (int k = 0; k < j && !fj.parent.empty(); ++k)
      if (layout.joints[k].name == fj.parent) parent[j] = k;
    joint.parent = parent[j];
    clip.joints.push_back(joint);
  }
  // rest positions and rotations, the whole file turned
  const GlobalPose rest = forward_kinematics(sk, layout.rest);
  const auto rest_rotation = [&](int body) {
    return body < 0 ? turn : Quat(turn * rest.orientations[body]);
  };
  std::vector<Vec3> rest_at(n);
  for (int j = 0; j < n; ++j) {
    const FixtureJoint& fj = layout.joints[j];
    rest_at[j] =
        fj.body < 0 ? Vec3(turn * fj.point) : Vec3(turn * body_point(rest, fj.body, fj.point));
  }
  std::vector<bool> leaf(n, true);
  for (int j = 0; j < n; ++j)
    if (parent[j] >= 0) leaf[parent[j]] = false;
  for (int j = 0; j < n; ++j) {
    BvhJoint& joint = clip.joints[j];
    joint.offset = parent[j] < 0 ? Vec3::Zero() : Vec3(rest_at[j] - rest_at[parent[j]]);
    const bool moves = layout.joints[j].body >= 0;
    const bool positions = parent[j] < 0 || layout.position_channels_everywhere ||
                           (moves && layout.joints[parent[j]].body < 0);
    if (positions)
      joint.channels = {BvhChannel::kXposition, BvhChannel::kYposition, BvhChannel::kZposition};
    for (int axis : layout.rotation_order)
      joint.channels.push_back(
          static_cast<BvhChannel>(static_cast<int>(BvhChannel::kXrotation) + axis));
    if (leaf[j]) {
      joint.has_end_site = true;
      const Vec3 bone = parent[j] < 0 ? Vec3::Zero() : joint.offset;
      joint.end_site =
          bone.norm() > 1e-6 ? Vec3(0.05 * bone.normalized()) : Vec3(turn * Vec3(0, 0, 0.05));
    }
  }
  // the twist axes: the rest bone to the first child
  std::vector<Quat> twist(n, Quat::Identity());
  for (int j = 0; j < n; ++j) {
    if (layout.joints[j].twist_deg == 0.0) continue;
    for (int c = j + 1; c < n; ++c) {
      if (parent[c] != j) continue;
      const Vec3 axis = (rest_at[c] - rest_at[j]).normalized();
      twist[j] = Quat(Eigen::AngleAxisd(layout.joints[j].twist_deg * kPi / 180.0, axis));
      break;
    }
  }
  for (const Pose& pose : motion.frames) {
    const GlobalPose g = forward_kinematics(sk, pose);
    std::vector<Quat> orientation(n);
    std::vector<Vec3> position(n);
    for (int j = 0; j < n; ++j) {
      const FixtureJoint& fj = layout.joints[j];
      if (fj.body < 0) {
        orientation[j] = Quat::Identity();
        position[j] = rest_at[j];
      } else {
        orientation[j] = turn * g.orientations[fj.body] * rest_rotation(fj.body).conjugate() *
                         twist[j].conjugate();
        position[j] = turn * body_point(g, fj.body, fj.point);
      }
    }
    std::vector<double> values;
    for (int j = 0; j < n; ++j) {
      const int p = parent[j];
      const Quat local = p < 0 ? orientation[j] : Quat(orientation[p].conjugate() * orientation[j]);
      const BvhJoint& joint = clip.joints[j];
      if (joint.channels.size() == 6) {
        // a moving joint under a fixed one (the root) carries its place; others their offset
        const bool placed = p < 0 || layout.joints[p].body < 0;
        const Vec3 t = !placed ? joint.offset
                       : p < 0 ? position[j]
                               : Vec3(orientation[p].conjugate() * (position[j] - position[p]));
        values.insert(values.end(), {t.x(), t.y(), t.z()});
      }
      const auto& o = layout.rotation_order;
      const Vec3 e = local.normalized().toRotationMatrix().eulerAngles(o[0], o[1], o[2]);
      values.insert(values.end(), {e[0], e[1], e[2]});
    }
    clip.frames.push_back(std::move(values));
  }
  return clip;
}

// ---- the six layouts ----

// points of the character's bodies the layouts put joints at (default character, m)
struct BodyPoints {
  const Skeleton& sk = fixture_character();
  Vec3 chest_top = sk[kHead].offset;           // in the chest
  Vec3 abdomen_mid = 0.5 * sk[kChest].offset;  // in the abdomen
  Vec3 chest_mid = 0.5 * sk[kHead].offset;     // in the chest
  Vec3 head_mid{0, 0, 0.1};                    // in the head
  Vec3 head_top{0, 0, 0.2};
  Vec3 elbow = sk[kForearmL].offset;                  // in the upper arm
  Vec3 wrist{0, 0, -anthropometry::kForearm.length};  // in the forearm
  Vec3 toe{0.14, 0, -0.06};                           // in the foot
  Vec3 clavicle(double y) const { return {0, y * 0.03, sk[kUpperArmL].offset.z()}; }
  Vec3 finger(double along, double forward = 0) const { return wrist + Vec3(forward, 0, -along); }
};

inline Pose t_pose() {
  return posed({{kUpperArmL, about_x(90)}, {kUpperArmR, about_x(-90)}});
}
inline Pose a_pose() {
  return posed({{kUpperArmL, about_x(45)}, {kUpperArmR, about_x(-45)}});
}
// CMU's rest: arms out, legs a little apart (the whole leg, the foot flat)
inline Pose cmu_rest() {
  return posed({{kUpperArmL, about_x(90)},
                {kUpperArmR, about_x(-90)},
                {kThighL, about_x(20)},
                {kFootL, about_x(-20)},
                {kThighR, about_x(-20)},
                {kFootR, about_x(20)}});
}

inline FixtureLayout cmu_like_layout() {
  const BodyPoints at;
  FixtureLayout l;
  l.name = "cmu_like";
  l.rest = cmu_rest();
  l.units = {0.056444, 'y'};
  l.rotation_order = {0, 2, 1};  // the file's Zrotation Yrotation Xrotation
  l.joints = {{"Hips", "", kPelvis, Vec3::Zero()}};
  for (int s = 0; s < 2; ++s) {
    const std::string side = s == 0 ? "Left" : "Right";
    const std::string c = s == 0 ? "L" : "R";
    const int thigh = s == 0 ? kThighL : kThighR, shin = s == 0 ? kShinL : kShinR;
    const int foot = s == 0 ? kFootL : kFootR;
    l.joints.push_back({c + "HipJoint", "Hips", kPelvis, Vec3::Zero()});
    l.joints.push_back({side + "UpLeg", c + "HipJoint", thigh, Vec3::Zero()});
    l.joints.push_back({side + "Leg", side + "UpLeg", shin, Vec3::Zero()});
    l.joints.push_back({side + "Foot", side + "Leg", foot, Vec3::Zero()});
    l.joints.push_back({side + "ToeBase", side + "Foot", foot, at.toe});
  }
  l.joints.push_back({"LowerBack", "Hips", kAbdomen, Vec3::Zero()});
  l.joints.push_back({"Spine", "LowerBack", kAbdomen, at.abdomen_mid});
  l.joints.push_back({"Spine1", "Spine", kChest, Vec3::Zero()});
  l.joints.push_back({"Neck", "Spine1", kChest, at.chest_top});
  l.joints.push_back({"Neck1", "Neck", kHead, Vec3::Zero()});
  l.joints.push_back({"Head", "Neck1", kHead, at.head_mid});
  for (int s = 0; s < 2; ++s) {
    const std::string side = s == 0 ? "Left" : "Right";
    const std::string c = s == 0 ? "L" : "R";
    const double y = s == 0 ? 1 : -1;
    const int upper = s == 0 ? kUpperArmL : kUpperArmR, fore = s == 0 ? kForearmL : kForearmR;
    l.joints.push_back({side + "Shoulder", "Spine1", kChest, at.clavicle(y)});
    l.joints.push_back({side + "Arm", side + "Shoulder", upper, Vec3::Zero()});
    l.joints.push_back({side + "ForeArm", side + "Arm", fore, Vec3::Zero()});
    l.joints.push_back({side + "Hand", side + "ForeArm", fore, at.wrist});
    l.joints.push_back({side + "FingerBase", side + "Hand", fore, at.wrist});
    l.joints.push_back({side + "HandIndex1", side + "FingerBase", fore, at.finger(0.05)});
    l.joints.push_back({c + "Thumb", side + "Hand", fore, at.finger(0.02, 0.02)});
  }
  l.expected = {{"pelvis", "Hips"},       {"abdomen", "LowerBack"},   {"chest", "Spine1"},
                {"head", "Neck1"},        {"upper_arm_l", "LeftArm"}, {"forearm_r", "RightForeArm"},
                {"thigh_l", "LeftUpLeg"}, {"foot_r", "RightFoot"}};
  return l;
}

// SFU's (and LAFAN1's) names, the issue's example: an end joint and a thumb, arms hanging
inline FixtureLayout sfu_like_layout() {
  const BodyPoints at;
  FixtureLayout l;
  l.name = "sfu_like";
  l.rest = posed({});
  l.units = {0.01, 'y'};
  l.rotation_order = {0, 1, 2};
  l.joints = {{"Hips", "", kPelvis, Vec3::Zero()}};
  for (int s = 0; s < 2; ++s) {
    const std::string side = s == 0 ? "Left" : "Right";
    const int thigh = s == 0 ? kThighL : kThighR, shin = s == 0 ? kShinL : kShinR;
    const int foot = s == 0 ? kFootL : kFootR;
    l.joints.push_back({side + "UpLeg", "Hips", thigh, Vec3::Zero()});
    l.joints.push_back({side + "Leg", side + "UpLeg", shin, Vec3::Zero()});
    l.joints.push_back({side + "Foot", side + "Leg", foot, Vec3::Zero()});
    l.joints.push_back({side + "ToeBase", side + "Foot", foot, at.toe});
  }
  l.joints.push_back({"Spine", "Hips", kAbdomen, Vec3::Zero()});
  l.joints.push_back({"Spine1", "Spine", kChest, Vec3::Zero()});
  l.joints.push_back({"Neck", "Spine1", kHead, Vec3::Zero()});
  l.joints.push_back({"Head", "Neck", kHead, at.head_mid});
  for (int s = 0; s < 2; ++s) {
    const std::string side = s == 0 ? "Left" : "Right";
    const std::string c = s == 0 ? "L" : "R";
    const double y = s == 0 ? 1 : -1;
    const int upper = s == 0 ? kUpperArmL : kUpperArmR, fore = s == 0 ? kForearmL : kForearmR;
    l.joints.push_back({side + "Shoulder", "Spine1", kChest, at.clavicle(y)});
    l.joints.push_back({side + "Arm", side + "Shoulder", upper, Vec3::Zero()});
    l.joints.push_back({side + "ForeArm", side + "Arm", fore, Vec3::Zero()});
    l.joints.push_back({side + "Hand", side + "ForeArm", fore, at.wrist});
    l.joints.push_back({side + "HandThumb", side + "Hand", fore, at.finger(0.02, 0.02)});
    l.joints.push_back({c + "_Wrist_End", side + "Hand", fore, at.finger(0.08)});
  }
  l.expected = {{"pelvis", "Hips"},    {"abdomen", "Spine"},        {"chest", "Spine1"},
                {"head", "Neck"},      {"upper_arm_r", "RightArm"}, {"forearm_l", "LeftForeArm"},
                {"shin_l", "LeftLeg"}, {"foot_l", "LeftFoot"}};
  return l;
}

// Mixamo: "mixamorig:" before every name, a T-pose, fingers, end joints, 6 channels everywhere
inline FixtureLayout mixamo_like_layout() {
  const BodyPoints at;
  const std::string m = "mixamorig:";
  FixtureLayout l;
  l.name = "mixamo_like";
  l.rest = t_pose();
  l.units = {0.01, 'y'};
  l.rotation_order = {1, 0, 2};  // the file's Zrotation Xrotation Yrotation
  l.position_channels_everywhere = true;
  l.joints = {{m + "Hips", "", kPelvis, Vec3::Zero()}};
  l.joints.push_back({m + "Spine", m + "Hips", kAbdomen, Vec3::Zero()});
  l.joints.push_back({m + "Spine1", m + "Spine", kChest, Vec3::Zero()});
  l.joints.push_back({m + "Spine2", m + "Spine1", kChest, at.chest_mid});
  l.joints.push_back({m + "Neck", m + "Spine2", kHead, Vec3::Zero()});
  l.joints.push_back({m + "Head", m + "Neck", kHead, at.head_mid});
  l.joints.push_back({m + "HeadTop_End", m + "Head", kHead, at.head_top});
  for (int s = 0; s < 2; ++s) {
    const std::string side = s == 0 ? "Left" : "Right";
    const double y = s == 0 ? 1 : -1;
    const int upper = s == 0 ? kUpperArmL : kUpperArmR, fore = s == 0 ? kForearmL : kForearmR;
    l.joints.push_back({m + side + "Shoulder", m + "Spine2", kChest, at.clavicle(y)});
    l.joints.push_back({m + side + "Arm", m + side + "Shoulder", upper, Vec3::Zero()});
    l.joints.push_back({m + side + "ForeArm", m + side + "Arm", fore, Vec3::Zero()});
    l.joints.push_back({m + side + "Hand", m + side + "ForeArm", fore, at.wrist});
    for (const std::string finger : {"Thumb", "Index"}) {
      const double forward = finger == "Thumb" ? 0.02 : 0.0;
      std::string parent = m + side + "Hand";
      for (int k = 1; k <= 3; ++k) {
        const std::string name = m + side + "Hand" + finger + std::to_string(k);
        l.joints.push_back({name, parent, fore, at.finger(0.02 + 0.025 * k, forward)});
        parent = name;
      }
    }
  }
  for (int s = 0; s < 2; ++s) {
    const std::string side = s == 0 ? "Left" : "Right";
    const int thigh = s == 0 ? kThighL : kThighR, shin = s == 0 ? kShinL : kShinR;
    const int foot = s == 0 ? kFootL : kFootR;
    l.joints.push_back({m + side + "UpLeg", m + "Hips", thigh, Vec3::Zero()});
    l.joints.push_back({m + side + "Leg", m + side + "UpLeg", shin, Vec3::Zero()});
    l.joints.push_back({m + side + "Foot", m + side + "Leg", foot, Vec3::Zero()});
    l.joints.push_back({m + side + "ToeBase", m + side + "Foot", foot, at.toe});
    l.joints.push_back(
        {m + side + "Toe_End", m + side + "ToeBase", foot, at.toe + Vec3(0.05, 0, 0)});
  }
  l.expected = {{"pelvis", m + "Hips"},         {"abdomen", m + "Spine"},
                {"chest", m + "Spine2"},        {"head", m + "Neck"},
                {"upper_arm_l", m + "LeftArm"}, {"forearm_l", m + "LeftForeArm"},
                {"thigh_r", m + "RightUpLeg"},  {"shin_r", m + "RightLeg"}};
  return l;
}

// MotionBuilder/HumanIK: "Character1_", four spine joints, roll (twist) bones in the arm and leg
// chains carrying part of the twist, three fingers of three joints
inline FixtureLayout four_spine_layout() {
  const BodyPoints at;
  const std::string c = "Character1_";
  FixtureLayout l;
  l.name = "four_spine";
  l.rest = t_pose();
  l.units = {0.01, 'y'};
  l.rotation_order = {2, 0, 1};
  l.joints = {{c + "Hips", "", kPelvis, Vec3::Zero()}};
  for (int s = 0; s < 2; ++s) {
    const std::string side = s == 0 ? "Left" : "Right";
    const int thigh = s == 0 ? kThighL : kThighR, shin = s == 0 ? kShinL : kShinR;
    const int foot = s == 0 ? kFootL : kFootR;
    const Vec3 knee = fixture_character()[shin].offset;
    l.joints.push_back({c + side + "UpLeg", c + "Hips", thigh, Vec3::Zero(), 20.0});
    l.joints.push_back({c + side + "UpLegRoll", c + side + "UpLeg", thigh, 0.5 * knee});
    l.joints.push_back({c + side + "Leg", c + side + "UpLegRoll", shin, Vec3::Zero()});
    l.joints.push_back({c + side + "Foot", c + side + "Leg", foot, Vec3::Zero()});
    l.joints.push_back({c + side + "ToeBase", c + side + "Foot", foot, at.toe});
  }
  l.joints.push_back({c + "Spine", c + "Hips", kAbdomen, Vec3::Zero()});
  l.joints.push_back({c + "Spine1", c + "Spine", kAbdomen, at.abdomen_mid});
  l.joints.push_back({c + "Spine2", c + "Spine1", kChest, Vec3::Zero()});
  l.joints.push_back({c + "Spine3", c + "Spine2", kChest, 0.6 * at.chest_top});
  l.joints.push_back({c + "Neck", c + "Spine3", kHead, Vec3::Zero()});
  l.joints.push_back({c + "Head", c + "Neck", kHead, at.head_mid});
  for (int s = 0; s < 2; ++s) {
    const std::string side = s == 0 ? "Left" : "Right";
    const double y = s == 0 ? 1 : -1;
    const int upper = s == 0 ? kUpperArmL : kUpperArmR, fore = s == 0 ? kForearmL : kForearmR;
    l.joints.push_back({c + side + "Shoulder", c + "Spine3", kChest, at.clavicle(y)});
    l.joints.push_back({c + side + "Arm", c + side + "Shoulder", upper, Vec3::Zero(), 30.0});
    l.joints.push_back({c + side + "ArmRoll", c + side + "Arm", upper, 0.5 * at.elbow});
    l.joints.push_back({c + side + "ForeArm", c + side + "ArmRoll", fore, Vec3::Zero(), -25.0});
    l.joints.push_back({c + side + "ForeArmRoll", c + side + "ForeArm", fore, 0.5 * at.wrist});
    l.joints.push_back({c + side + "Hand", c + side + "ForeArmRoll", fore, at.wrist});
    for (const std::string finger : {"Thumb", "Index", "Middle"}) {
      const double forward = finger == "Thumb" ? 0.02 : finger == "Index" ? 0.01 : 0.0;
      std::string parent = c + side + "Hand";
      for (int k = 1; k <= 3; ++k) {
        const std::string name = c + side + "Hand" + finger + std::to_string(k);
        l.joints.push_back({name, parent, fore, at.finger(0.02 + 0.025 * k, forward)});
        parent = name;
      }
    }
  }
  l.expected = {{"pelvis", c + "Hips"},         {"abdomen", c + "Spine"},
                {"chest", c + "Spine3"},        {"head", c + "Neck"},
                {"upper_arm_l", c + "LeftArm"}, {"forearm_r", c + "RightForeArm"},
                {"thigh_l", c + "LeftUpLeg"},   {"shin_r", c + "RightLeg"}};
  return l;
}

// Blender: metres, z up, facing -y, ".L"/".R" names, a fixed root joint on the floor
inline FixtureLayout metre_z_up_layout() {
  const BodyPoints at;
  FixtureLayout l;
  l.name = "metre_z_up";
  l.rest = posed({});
  l.units = {1.0, 'z'};
  l.facing_deg = -90.0;
  l.rotation_order = {0, 1, 2};
  l.joints = {{"root", "", -1, Vec3::Zero()}, {"hips", "root", kPelvis, Vec3::Zero()}};
  l.joints.push_back({"spine", "hips", kAbdomen, Vec3::Zero()});
  l.joints.push_back({"chest", "spine", kChest, Vec3::Zero()});
  l.joints.push_back({"neck", "chest", kHead, Vec3::Zero()});
  l.joints.push_back({"head", "neck", kHead, at.head_mid});
  for (int s = 0; s < 2; ++s) {
    const std::string x = s == 0 ? ".L" : ".R";
    const double y = s == 0 ? 1 : -1;
    const int upper = s == 0 ? kUpperArmL : kUpperArmR, fore = s == 0 ? kForearmL : kForearmR;
    l.joints.push_back({"shoulder" + x, "chest", kChest, at.clavicle(y)});
    l.joints.push_back({"upper_arm" + x, "shoulder" + x, upper, Vec3::Zero()});
    l.joints.push_back({"forearm" + x, "upper_arm" + x, fore, Vec3::Zero()});
    l.joints.push_back({"hand" + x, "forearm" + x, fore, at.wrist});
  }
  for (int s = 0; s < 2; ++s) {
    const std::string x = s == 0 ? ".L" : ".R";
    const int thigh = s == 0 ? kThighL : kThighR, shin = s == 0 ? kShinL : kShinR;
    const int foot = s == 0 ? kFootL : kFootR;
    l.joints.push_back({"thigh" + x, "hips", thigh, Vec3::Zero()});
    l.joints.push_back({"shin" + x, "thigh" + x, shin, Vec3::Zero()});
    l.joints.push_back({"foot" + x, "shin" + x, foot, Vec3::Zero()});
    l.joints.push_back({"toe" + x, "foot" + x, foot, at.toe});
  }
  l.expected = {{"pelvis", "hips"},
                {"abdomen", "spine"},
                {"chest", "chest"},
                {"head", "neck"},
                {"upper_arm_l", "upper_arm.L"},
                {"forearm_r", "forearm.R"},
                {"thigh_r", "thigh.R"},
                {"foot_l", "foot.L"}};
  return l;
}

// Unreal-style names ("thigh_l", "calf_l", "upperarm_l", "lowerarm_l", "ball_l"), inches, an
// A-pose
inline FixtureLayout inch_a_pose_layout() {
  const BodyPoints at;
  FixtureLayout l;
  l.name = "inch_a_pose";
  l.rest = a_pose();
  l.units = {0.0254, 'y'};
  l.rotation_order = {1, 2, 0};
  l.joints = {{"pelvis", "", kPelvis, Vec3::Zero()}};
  l.joints.push_back({"spine_01", "pelvis", kAbdomen, Vec3::Zero()});
  l.joints.push_back({"spine_02", "spine_01", kAbdomen, at.abdomen_mid});
  l.joints.push_back({"spine_03", "spine_02", kChest, Vec3::Zero()});
  l.joints.push_back({"neck_01", "spine_03", kHead, Vec3::Zero()});
  l.joints.push_back({"head", "neck_01", kHead, at.head_mid});
  for (int s = 0; s < 2; ++s) {
    const std::string x = s == 0 ? "_l" : "_r";
    const double y = s == 0 ? 1 : -1;
    const int upper = s == 0 ? kUpperArmL : kUpperArmR, fore = s == 0 ? kForearmL : kForearmR;
    l.joints.push_back({"clavicle" + x, "spine_03", kChest, at.clavicle(y)});
    l.joints.push_back({"upperarm" + x, "clavicle" + x, upper, Vec3::Zero()});
    l.joints.push_back({"lowerarm" + x, "upperarm" + x, fore, Vec3::Zero()});
    l.joints.push_back({"hand" + x, "lowerarm" + x, fore, at.wrist});
    l.joints.push_back({"thumb_01" + x, "hand" + x, fore, at.finger(0.02, 0.02)});
    l.joints.push_back({"index_01" + x, "hand" + x, fore, at.finger(0.05)});
  }
  for (int s = 0; s < 2; ++s) {
    const std::string x = s == 0 ? "_l" : "_r";
    const int thigh = s == 0 ? kThighL : kThighR, shin = s == 0 ? kShinL : kShinR;
    const int foot = s == 0 ? kFootL : kFootR;
    l.joints.push_back({"thigh" + x, "pelvis", thigh, Vec3::Zero()});
    l.joints.push_back({"calf" + x, "thigh" + x, shin, Vec3::Zero()});
    l.joints.push_back({"foot" + x, "calf" + x, foot, Vec3::Zero()});
    l.joints.push_back({"ball" + x, "foot" + x, foot, at.toe});
  }
  l.expected = {{"pelvis", "pelvis"}, {"abdomen", "spine_01"},       {"chest", "spine_03"},
                {"head", "neck_01"},  {"upper_arm_l", "upperarm_l"}, {"forearm_l", "lowerarm_l"},
                {"shin_l", "calf_l"}, {"foot_r", "foot_r"}};
  return l;
}

inline std::vector<FixtureLayout> fixture_layouts() {
  return {cmu_like_layout(),   sfu_like_layout(),   mixamo_like_layout(),
          four_spine_layout(), metre_z_up_layout(), inch_a_pose_layout()};
}

// the layout without the joints whose names contain `part` (and everything below them)
inline FixtureLayout without(FixtureLayout l, const std::string& part) {
  std::vector<FixtureJoint> kept;
  std::vector<std::string> removed;
  for (const FixtureJoint& j : l.joints) {
    const bool below = std::find(removed.begin(), removed.end(), j.parent) != removed.end();
    if (below || j.name.find(part) != std::string::npos) {
      removed.push_back(j.name);
      continue;
    }
    kept.push_back(j);
  }
  l.joints = kept;
  return l;
}
// every joint name (and parent name) with `from` replaced by `to`
inline FixtureLayout renamed(FixtureLayout l, const std::string& from, const std::string& to) {
  const auto swap = [&](std::string& s) {
    const size_t at = s.find(from);
    if (at != std::string::npos) s.replace(at, from.size(), to);
  };
  for (FixtureJoint& j : l.joints) {
    swap(j.name);
    swap(j.parent);
  }
  return l;
}

}  // namespace kw::test

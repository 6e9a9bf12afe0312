// What a BVH joint's name says about it: the body part it names and its side, read from the many
// spellings motion-capture tools use ("LeftUpLeg", "mixamorig:LeftArm", "Character1_LeftHand",
// "thigh_l", "upper_arm.L", "Bip01 L Calf", "KneeLeft", "LHipJoint", ...).
//
// A name is split into lower-case words at separators, case changes and digits; tool prefixes
// (`mixamorig:`, `Character1_`, `Bip01`, ...) are dropped; a first or last word left/l/right/r
// gives the side; the remaining words, joined, are looked up among synonyms. The kind is only a
// guess: the skeleton map (bvh_skeleton_map.h) checks it against the hierarchy.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace kw {

enum class JointSide { kNone, kLeft, kRight };

enum class JointKind {
  kUnknown,
  kHips,      // hips, pelvis, root
  kSpine,     // spine, back, chest, abdomen, torso, waist
  kNeck,      // neck
  kHead,      // head, skull
  kClavicle,  // clavicle, collar
  kShoulder,  // shoulder: a clavicle in CMU and Mixamo files, the upper arm in Poser's and Kinect's
  kUpperArm,  // arm, upper arm, humerus
  kForearm,   // forearm, lower arm, elbow
  kHand,      // hand, wrist
  kThigh,     // up leg, upper leg, thigh, hip (with a side), femur
  kShin,      // leg, lower leg, knee, shin, calf, tibia
  kFoot,      // foot, ankle
  kToe,       // toe, toe base, ball
  kFinger,    // thumb, index, middle, ring, pinky, finger
  kTwist,     // twist and roll bones
  kEnd,       // end, top, tip, nub, site: a joint that only marks where a bone ends
};

struct JointName {
  std::vector<std::string> words;  // lower case, prefixes and the side word removed
  JointSide side = JointSide::kNone;
  JointKind kind = JointKind::kUnknown;
};

// Splits and classifies one name.
JointName read_joint_name(std::string_view name);

// "hips", "upper arm", ... for messages; "left", "right" or "" for a side
const char* joint_kind_name(JointKind kind);
const char* joint_side_name(JointSide side);

}  // namespace kw

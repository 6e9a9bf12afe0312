// Which joints of a BVH file play the character's body parts (docs/design.md §4), found from the
// file's own names and hierarchy rather than from fixed tables.
//
// Names give each joint a guessed kind and side (joint_names.h); the hierarchy then decides: a
// foot, the nearest knee above it and the nearest thigh above that make a leg; the joint where
// the two legs meet is the pelvis; a hand (or a forearm ending in an End Site), its forearm and
// upper arm make an arm; the joint where the two arms meet is the chest, the joints from the
// pelvis up to it the spine, and a head above it. A guess that does not fit that shape (a leg
// missing, two left feet, sides without names, the arms off a leg) is refused with an error that
// names the character's bodies not found and the file's joints not placed. Every other joint
// (fingers, toes, twist bones, clavicles, extra spine and neck joints, end joints) is folded into
// the body it belongs to: the body follows the last joint of its segment.
#pragma once

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "bvh/bvh.h"
#include "bvh/bvh_name_table.h"

namespace kw {

// One arm or leg: joint indices into the clip, -1 where absent.
struct BvhLimb {
  int upper = -1;          // the thigh / upper arm joint: where the limb's first bone starts
  int middle = -1;         // the knee / elbow joint
  int end = -1;            // the ankle / wrist joint; an arm without a hand: -1 (see end_site)
  int upper_driver = -1;   // the joint whose orientation is the upper bone's (the last of its
                           // segment: a twist bone between upper and middle, else upper)
  int middle_driver = -1;  // likewise for the middle bone
  int tip = -1;            // a toe, or a hand's first non-thumb finger; -1 if none
  int thumb = -1;          // arms: the first thumb joint below the hand; -1 if none
};

struct BvhSkeletonMap {
  // "kw" (this project's own skeleton: joint names are body names), "auto" (recognised), or
  // "map" (a user's name table was applied)
  std::string layout;
  int pelvis = -1;              // where the legs meet
  int abdomen = -1;             // the first spine joint above the pelvis
  int chest = -1;               // where the arms meet (the last spine joint)
  std::vector<int> spine;       // the pelvis (exclusive) up to the chest (inclusive)
  int neck = -1;                // the first joint above the chest towards the head (or the head)
  int head = -1;                // the head joint
  int head_driver = -1;         // the joint whose orientation is the head's: the last neck joint
  std::array<BvhLimb, 2> legs;  // left, right
  std::array<BvhLimb, 2> arms;  // left, right
  std::vector<int> ignored;     // every joint not one of the character's 14 bodies, file order

  // the character's 14 body names, each with the file's joint that it maps to (for limbs the
  // joint where the bone starts)
  std::vector<std::pair<std::string, int>> mapped() const;
};

// Maps a clip (any units and up axis: only names and the hierarchy are used, and the rest pose to
// tell left from right where the feet show which way is forward). `table` (may be null) names
// joints for roles first. Throws InputError naming `source` when the skeleton cannot be mapped.
BvhSkeletonMap map_bvh_skeleton(const BvhClip& clip, const std::string& source,
                                const BvhNameTable* table = nullptr);

}  // namespace kw

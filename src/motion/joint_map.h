// Retargeting bindings (docs/design.md §4): which joint of a BVH skeleton drives each of the
// character's bodies, and how the rest poses are aligned. Built from the file itself
// (bvh_skeleton_map.h): names and shape, not fixed tables.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "bvh/bvh.h"
#include "bvh/bvh_skeleton_map.h"
#include "character/skeleton.h"

namespace kw {

struct JointMapEntry {
  std::string body;    // the character's body
  std::string source;  // the source joint whose global orientation drives it (the last joint of
                       // the body's segment, so twist bones in between are folded in)
  // the joints that start and end the body's bone: the rest-pose bone directions of source and
  // character are aligned (their rest poses differ, e.g. T-pose arms). An empty end: align the
  // frames (trunk, head, feet: upright and flat in every rest pose). An empty start: `source`.
  std::string source_bone_start;
  std::string source_bone_end;
  bool bone_end_site = false;  // the bone ends at source_bone_end's End Site (a handless forearm)
};

struct JointMap {
  std::string layout;  // "kw" (this project's own skeleton), "auto" or "map" (a name table)
  std::vector<JointMapEntry> entries;
  std::string left_hip, right_hip;  // source joints whose midpoint is the character's root
  bool direct = false;              // the source is this project's own skeleton: copy rotations
  std::vector<std::pair<std::string, std::string>> mapped;  // body -> the joint it maps to
  std::vector<std::string> ignored;  // the file's joints folded into a body, file order

  // the entry of a character body; throws std::invalid_argument if the table has none
  const JointMapEntry& entry(const std::string& body) const;
};

// The character's own layout (BVH files this project writes): joint names are body names.
JointMap kw_joint_map(const Skeleton& skeleton);

// The bindings for a mapped clip; the kw layout (if its hierarchy is the character's) is direct.
JointMap make_joint_map(const Skeleton& skeleton, const BvhClip& clip, const BvhSkeletonMap& map);

// Maps the clip (map_bvh_skeleton) and binds it; throws InputError naming `source` if it cannot.
JointMap detect_joint_map(const Skeleton& skeleton, const BvhClip& clip, const std::string& source,
                          const BvhNameTable* table = nullptr);

}  // namespace kw

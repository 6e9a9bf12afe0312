// A user's own name table for a BVH skeleton (`--map FILE.json`): which of the file's joints plays
// which role, for names the automatic recogniser (bvh_skeleton_map.h) does not know. Roles not
// named are found as usual, and the skeleton's shape is checked all the same.
//
//   {"format": "kinectwalker-bvh-map", "version": 1,
//    "joints": {"thigh_l": "LThigh", "shin_l": "LKnee", "foot_l": "LAnkle", ...}}
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace kw {

struct BvhNameTable {
  std::string source;                                      // the table's file, for messages
  std::vector<std::pair<std::string, std::string>> roles;  // role -> the file's joint name
};

// The roles a table may give: the character's body names, plus the hands, toes and neck:
// "pelvis", "abdomen", "chest", "neck", "head", "upper_arm_l", "forearm_l", "hand_l", ...,
// "thigh_l", "shin_l", "foot_l", "toe_l", ... (left, then right).
const std::vector<std::string>& bvh_table_roles();

// Reads a table; throws InputError naming the file for anything else (a wrong format or version,
// an unknown role, a name that is not a string, one joint given two roles).
BvhNameTable parse_bvh_name_table(const std::string& text, const std::string& source);
BvhNameTable read_bvh_name_table(const std::string& path);

}  // namespace kw

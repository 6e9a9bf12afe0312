#include "motion/joint_map.h"

#include <stdexcept>

#include "core/error.h"

namespace kw {
namespace {

// the character's own skeleton, joint for body, parent for parent
bool same_hierarchy(const Skeleton& skeleton, const BvhClip& clip) {
  if (static_cast<int>(clip.joints.size()) != skeleton.size()) return false;
  for (int b = 0; b < skeleton.size(); ++b) {
    const int j = clip.find(skeleton[b].name);
    if (j < 0) return false;
    const int p = skeleton[b].parent;
    const int jp = clip.joints[j].parent;
    if ((p < 0) != (jp < 0)) return false;
    if (p >= 0 && clip.joints[jp].name != skeleton[p].name) return false;
  }
  return true;
}

}  // namespace

const JointMapEntry& JointMap::entry(const std::string& body) const {
  for (const JointMapEntry& e : entries)
    if (e.body == body) return e;
  throw std::invalid_argument("joint map '" + layout + "' has no entry for '" + body + "'");
}

JointMap kw_joint_map(const Skeleton& skeleton) {
  JointMap map;
  map.layout = "kw";
  map.direct = true;
  for (const Body& b : skeleton.bodies) {
    map.entries.push_back({b.name, b.name, "", "", false});
    map.mapped.emplace_back(b.name, b.name);
  }
  map.left_hip = "thigh_l";
  map.right_hip = "thigh_r";
  return map;
}

JointMap make_joint_map(const Skeleton& skeleton, const BvhClip& clip, const BvhSkeletonMap& m) {
  if (m.layout == "kw" && same_hierarchy(skeleton, clip)) return kw_joint_map(skeleton);
  const auto name = [&](int j) { return j < 0 ? std::string() : clip.joints[j].name; };
  JointMap map;
  map.layout = m.layout == "kw" ? "auto" : m.layout;
  // trunk, head and feet: frames aligned
  map.entries = {
      {"pelvis", name(m.pelvis), "", "", false},
      {"abdomen", name(m.abdomen), "", "", false},
      {"chest", name(m.chest), "", "", false},
      {"head", name(m.head_driver), "", "", false},
  };
  // limbs: bones aligned, each driven by the last joint of its segment
  const char* suffix[2] = {"_l", "_r"};
  for (int s = 0; s < 2; ++s) {
    const BvhLimb& a = m.arms[s];
    map.entries.push_back({std::string("upper_arm") + suffix[s], name(a.upper_driver),
                           name(a.upper), name(a.middle), false});
    map.entries.push_back({std::string("forearm") + suffix[s], name(a.middle_driver),
                           name(a.middle), name(a.end >= 0 ? a.end : a.middle), a.end < 0});
  }
  for (int s = 0; s < 2; ++s) {
    const BvhLimb& l = m.legs[s];
    map.entries.push_back({std::string("thigh") + suffix[s], name(l.upper_driver), name(l.upper),
                           name(l.middle), false});
    map.entries.push_back({std::string("shin") + suffix[s], name(l.middle_driver), name(l.middle),
                           name(l.end), false});
    map.entries.push_back({std::string("foot") + suffix[s], name(l.end), "", "", false});
  }
  map.left_hip = name(m.legs[0].upper);
  map.right_hip = name(m.legs[1].upper);
  for (const auto& [body, joint] : m.mapped()) map.mapped.emplace_back(body, name(joint));
  for (int j : m.ignored) map.ignored.push_back(name(j));
  return map;
}

JointMap detect_joint_map(const Skeleton& skeleton, const BvhClip& clip, const std::string& source,
                          const BvhNameTable* table) {
  return make_joint_map(skeleton, clip, map_bvh_skeleton(clip, source, table));
}

}  // namespace kw

#include "bvh/bvh_skeleton_map.h"

#include <algorithm>
#include <optional>

#include "bvh/bvh_name_table.h"
#include "bvh/joint_names.h"
#include "core/error.h"

namespace kw {
namespace {

constexpr int kL = 0, kR = 1;  // limb indices: left, right
constexpr std::array<JointSide, 2> kSides = {JointSide::kLeft, JointSide::kRight};
constexpr std::array<const char*, 2> kSuffix = {"_l", "_r"};
// how many names an error lists before "..."
constexpr size_t kMaxNamesInMessage = 12;

std::string quoted(const std::string& s) {
  return "'" + s + "'";
}

// A role a name table can give, as the kind and side the name reader would have found.
struct RoleKind {
  const char* role;
  JointKind kind;
  JointSide side;
};
const std::vector<RoleKind>& role_kinds() {
  static const std::vector<RoleKind> roles = {
      {"pelvis", JointKind::kHips, JointSide::kNone},
      {"abdomen", JointKind::kSpine, JointSide::kNone},
      {"chest", JointKind::kSpine, JointSide::kNone},
      {"neck", JointKind::kNeck, JointSide::kNone},
      {"head", JointKind::kHead, JointSide::kNone},
      {"upper_arm_l", JointKind::kUpperArm, JointSide::kLeft},
      {"forearm_l", JointKind::kForearm, JointSide::kLeft},
      {"hand_l", JointKind::kHand, JointSide::kLeft},
      {"upper_arm_r", JointKind::kUpperArm, JointSide::kRight},
      {"forearm_r", JointKind::kForearm, JointSide::kRight},
      {"hand_r", JointKind::kHand, JointSide::kRight},
      {"thigh_l", JointKind::kThigh, JointSide::kLeft},
      {"shin_l", JointKind::kShin, JointSide::kLeft},
      {"foot_l", JointKind::kFoot, JointSide::kLeft},
      {"toe_l", JointKind::kToe, JointSide::kLeft},
      {"thigh_r", JointKind::kThigh, JointSide::kRight},
      {"shin_r", JointKind::kShin, JointSide::kRight},
      {"foot_r", JointKind::kFoot, JointSide::kRight},
      {"toe_r", JointKind::kToe, JointSide::kRight},
  };
  return roles;
}

// what to look for, said in an error
std::string wanted(const std::string& body) {
  static const std::vector<std::pair<std::string, std::string>> kWords = {
      {"pelvis", "hips/pelvis where the legs meet"},
      {"abdomen", "a spine joint above the hips"},
      {"chest", "a spine joint the arms branch from"},
      {"head", "head"},
      {"upper_arm", "arm/upper arm/shoulder"},
      {"forearm", "forearm/lower arm/elbow"},
      {"thigh", "up leg/thigh/hip"},
      {"shin", "leg/knee/shin/calf"},
      {"foot", "foot/ankle"},
  };
  std::string base = body, side;
  if (body.size() > 2 && (body.ends_with("_l") || body.ends_with("_r"))) {
    side = body.ends_with("_l") ? "left " : "right ";
    base = body.substr(0, body.size() - 2);
  }
  for (const auto& [name, words] : kWords)
    if (name == base) return body + " (" + side + words + ")";
  return body;
}

class Mapper {
 public:
  Mapper(const BvhClip& clip, const std::string& source, const BvhNameTable* table)
      : clip_(clip), source_(source), n_(static_cast<int>(clip.joints.size())) {
    names_.reserve(n_);
    depth_.assign(n_, 0);
    forced_.assign(n_, false);
    for (int j = 0; j < n_; ++j) {
      names_.push_back(read_joint_name(clip.joints[j].name));
      const int p = clip.joints[j].parent;
      depth_[j] = p >= 0 && p < j ? depth_[p] + 1 : 0;
    }
    if (table) apply_table(*table);
  }

  BvhSkeletonMap run() {
    for (int s : {kL, kR}) map_leg(s);
    for (int s : {kL, kR}) map_arm(s);
    map_trunk();
    if (!missing_.empty() || !ambiguous_.empty()) fail();
    check_shape();
    check_sides();
    finish();
    return map_;
  }

 private:
  // --- the hierarchy ---
  int parent(int j) const { return clip_.joints[j].parent; }
  bool is_ancestor(int a, int j) const {  // a is j or above it
    for (int k = j; k >= 0; k = parent(k))
      if (k == a) return true;
    return false;
  }
  int common_ancestor(int a, int b) const {
    for (int k = a; k >= 0; k = parent(k))
      if (is_ancestor(k, b)) return k;
    return -1;
  }
  const std::string& name(int j) const { return clip_.joints[j].name; }

  // a name table's roles fix those joints' kind and side, and no other joint takes the role
  void apply_table(const BvhNameTable& table) {
    map_.layout = "map";
    for (const auto& [role, joint] : table.roles) {
      const int j = clip_.find(joint);
      if (j < 0) {
        throw InputError(table.source, 0,
                         "role " + quoted(role) + " names joint " + quoted(joint) + ", which " +
                             source_ + " does not have");
      }
      for (const RoleKind& r : role_kinds()) {
        if (role != r.role) continue;
        // a role found by kind (a limb's, the head's) now belongs to this joint alone
        const bool by_kind = r.side != JointSide::kNone || r.kind == JointKind::kHead;
        for (int k = 0; by_kind && k < n_; ++k)
          if (!forced_[k] && names_[k].kind == r.kind && names_[k].side == r.side)
            names_[k].kind = JointKind::kUnknown;
        names_[j].kind = r.kind;
        names_[j].side = r.side;
        forced_[j] = true;
        forced_roles_.emplace_back(role, j);
      }
    }
  }
  int forced(const std::string& role) const {
    for (const auto& [r, j] : forced_roles_)
      if (r == role) return j;
    return -1;
  }

  // the shallowest joint of a kind and side; two at that depth are ambiguous
  int find(JointKind kind, JointSide side, const std::string& role) {
    std::vector<int> found;
    for (int j = 0; j < n_; ++j)
      if (names_[j].kind == kind && names_[j].side == side) found.push_back(j);
    if (found.empty()) return -1;
    std::stable_sort(found.begin(), found.end(),
                     [&](int a, int b) { return depth_[a] < depth_[b]; });
    if (found.size() > 1 && depth_[found[0]] == depth_[found[1]] &&
        !is_ancestor(found[0], found[1])) {
      ambiguous_.push_back("two joints could be " + role + ": " + quoted(name(found[0])) + " and " +
                           quoted(name(found[1])));
    }
    return found[0];
  }
  // the nearest joint above j of one of the kinds, on j's side or naming none
  int above(int j, std::initializer_list<JointKind> kinds, JointSide side) const {
    for (int k = parent(j); k >= 0; k = parent(k)) {
      const bool kind = std::find(kinds.begin(), kinds.end(), names_[k].kind) != kinds.end();
      if (kind && (names_[k].side == side || names_[k].side == JointSide::kNone)) return k;
    }
    return -1;
  }
  // the first joint below j (file order) of a kind
  int below(int j, JointKind kind) const {
    for (int k = j + 1; k < n_; ++k)
      if (names_[k].kind == kind && is_ancestor(j, k)) return k;
    return -1;
  }
  // the joint below `upper` on the way to `lower` whose child is `lower`: the segment's last
  int last_before(int lower) const { return parent(lower); }

  void need(int joint, const std::string& body) {
    if (joint < 0) missing_.push_back(body);
  }

  void map_leg(int s) {
    const std::string sx = kSuffix[s];
    const JointSide side = kSides[s];
    BvhLimb& leg = map_.legs[s];
    leg.end = find(JointKind::kFoot, side, "foot" + sx);
    leg.middle = leg.end >= 0 ? above(leg.end, {JointKind::kShin}, side)
                              : find(JointKind::kShin, side, "shin" + sx);
    leg.upper = leg.middle >= 0 ? above(leg.middle, {JointKind::kThigh}, side)
                                : find(JointKind::kThigh, side, "thigh" + sx);
    need(leg.upper, "thigh" + sx);
    need(leg.middle, "shin" + sx);
    need(leg.end, "foot" + sx);
    if (leg.end >= 0) leg.tip = below(leg.end, JointKind::kToe);
  }

  void map_arm(int s) {
    const std::string sx = kSuffix[s];
    const JointSide side = kSides[s];
    BvhLimb& arm = map_.arms[s];
    arm.end = find(JointKind::kHand, side, "hand" + sx);
    arm.middle = arm.end >= 0 ? above(arm.end, {JointKind::kForearm}, side)
                              : find(JointKind::kForearm, side, "forearm" + sx);
    // without a hand the forearm's bone ends at its End Site
    if (arm.end < 0 && arm.middle >= 0 && !clip_.joints[arm.middle].has_end_site)
      need(-1, "hand" + sx);
    arm.upper = arm.middle >= 0
                    ? above(arm.middle, {JointKind::kUpperArm, JointKind::kShoulder}, side)
                    : find(JointKind::kUpperArm, side, "upper_arm" + sx);
    need(arm.upper, "upper_arm" + sx);
    need(arm.middle, "forearm" + sx);
    if (arm.end >= 0) {
      // the first thumb joint, and the first finger that is not the thumb
      for (int k = arm.end + 1; k < n_; ++k) {
        if (!is_ancestor(arm.end, k) || names_[k].kind != JointKind::kFinger) continue;
        const bool thumb = std::find(names_[k].words.begin(), names_[k].words.end(), "thumb") !=
                           names_[k].words.end();
        if (thumb && arm.thumb < 0) arm.thumb = k;
        if (!thumb && arm.tip < 0) arm.tip = k;
      }
    }
  }

  void map_trunk() {
    const BvhLimb &ll = map_.legs[kL], &rl = map_.legs[kR];
    const BvhLimb &la = map_.arms[kL], &ra = map_.arms[kR];
    if (ll.upper >= 0 && rl.upper >= 0) {
      map_.pelvis = forced("pelvis") >= 0 ? forced("pelvis") : common_ancestor(ll.upper, rl.upper);
      need(map_.pelvis, "pelvis");  // legs under two roots meet nowhere
    }
    if (la.upper >= 0 && ra.upper >= 0) {
      map_.chest = forced("chest") >= 0 ? forced("chest") : common_ancestor(la.upper, ra.upper);
      need(map_.chest, "chest");
    }
    if (map_.pelvis >= 0 && map_.chest >= 0 && map_.chest != map_.pelvis &&
        is_ancestor(map_.pelvis, map_.chest)) {
      for (int k = map_.chest; k != map_.pelvis; k = parent(k)) map_.spine.push_back(k);
      std::reverse(map_.spine.begin(), map_.spine.end());
      map_.abdomen = forced("abdomen") >= 0 ? forced("abdomen") : map_.spine.front();
    }
    // the head: below the chest (or named by the table anywhere)
    map_.head = forced("head");
    if (map_.head < 0 && map_.chest >= 0) {
      for (int k = map_.chest + 1; k < n_ && map_.head < 0; ++k)
        if (names_[k].kind == JointKind::kHead && is_ancestor(map_.chest, k)) map_.head = k;
    }
    // (without both arms there is no chest to look above; the arms are reported instead)
    if (map_.chest >= 0) need(map_.head, "head");
  }

  // the shape the character needs, beyond the names
  void check_shape() {
    const auto refuse = [&](const std::string& problem) {
      throw InputError(source_, 0, "cannot map this skeleton onto the character: " + problem);
    };
    const BvhLimb &ll = map_.legs[kL], &rl = map_.legs[kR];
    if (is_ancestor(ll.upper, rl.upper) || is_ancestor(rl.upper, ll.upper))
      refuse("the legs " + quoted(name(ll.upper)) + " and " + quoted(name(rl.upper)) +
             " are not two branches");
    for (int s : {kL, kR}) {
      const BvhLimb& leg = map_.legs[s];
      if (!is_ancestor(map_.pelvis, leg.upper) || leg.upper == map_.pelvis)
        refuse("the pelvis " + quoted(name(map_.pelvis)) + " is not above the thigh " +
               quoted(name(leg.upper)));
      const BvhLimb& arm = map_.arms[s];
      if (is_ancestor(map_.legs[kL].upper, arm.upper) ||
          is_ancestor(map_.legs[kR].upper, arm.upper))
        refuse("the arm " + quoted(name(arm.upper)) + " hangs off a leg");
    }
    if (map_.spine.empty())
      refuse("the arms do not branch from a spine above the pelvis " + quoted(name(map_.pelvis)) +
             " (they meet at " + quoted(name(map_.chest)) + ")");
    if (!is_ancestor(map_.abdomen, map_.chest))
      refuse("the abdomen " + quoted(name(map_.abdomen)) + " is not below the chest " +
             quoted(name(map_.chest)));
    for (int s : {kL, kR}) {
      const BvhLimb& arm = map_.arms[s];
      if (is_ancestor(arm.upper, map_.head))
        refuse("the head " + quoted(name(map_.head)) + " hangs off an arm");
    }
    // two or three bones of non-zero length per limb
    const std::vector<Vec3> rest = clip_.rest_positions();
    const auto bone = [&](int from, int to, const std::string& what) {
      const double length = (rest[to] - rest[from]).norm();
      if (!(length > 0)) refuse(what + " from " + quoted(name(from)) + " has no length");
    };
    for (int s : {kL, kR}) {
      bone(map_.legs[s].upper, map_.legs[s].middle, "the thigh");
      bone(map_.legs[s].middle, map_.legs[s].end, "the shin");
      bone(map_.arms[s].upper, map_.arms[s].middle, "the upper arm");
      const BvhLimb& arm = map_.arms[s];
      const Vec3 wrist =
          arm.end >= 0 ? rest[arm.end] : Vec3(rest[arm.middle] + clip_.joints[arm.middle].end_site);
      if (!((wrist - rest[arm.middle]).norm() > 0))
        refuse("the forearm from " + quoted(name(arm.middle)) + " has no length");
    }
  }

  // left/right from the rest pose where the feet show which way is forward: the left thigh and
  // upper arm must lie on the left (a swapped or mislabelled pair is refused, not used)
  void check_sides() {
    const std::vector<Vec3> rest = clip_.rest_positions();
    Vec3 forward = Vec3::Zero();
    for (int s : {kL, kR}) {
      const std::optional<Vec3> toe = toe_point(map_.legs[s], rest);
      if (!toe) return;
      forward += *toe - rest[map_.legs[s].end];
    }
    const Vec3 feet = 0.5 * (rest[map_.legs[kL].end] + rest[map_.legs[kR].end]);
    const Vec3 up = rest[map_.head] - feet;
    const Vec3 left = up.cross(forward);
    if (!(left.norm() > 1e-9 * up.norm() * forward.norm())) return;
    const auto check = [&](const BvhLimb& l, const BvhLimb& r, const char* what) {
      if ((rest[l.upper] - rest[r.upper]).dot(left) < 0) {
        throw InputError(source_, 0,
                         std::string("cannot map this skeleton onto the character: left/right "
                                     "ambiguous: the ") +
                             what + " named left, " + quoted(name(l.upper)) +
                             ", is on the right of " + quoted(name(r.upper)) +
                             " (judged from the toes' direction); name the sides with --map");
      }
    };
    check(map_.legs[kL], map_.legs[kR], "thigh");
    check(map_.arms[kL], map_.arms[kR], "upper arm");
  }
  std::optional<Vec3> toe_point(const BvhLimb& leg, const std::vector<Vec3>& rest) const {
    if (leg.tip >= 0) return rest[leg.tip];
    if (clip_.joints[leg.end].has_end_site) return rest[leg.end] + clip_.joints[leg.end].end_site;
    for (int k = leg.end + 1; k < n_; ++k)
      if (parent(k) == leg.end) return rest[k];
    return std::nullopt;
  }

  void finish() {
    for (BvhLimb& limb : map_.legs) {
      limb.upper_driver = last_before(limb.middle);
      limb.middle_driver = last_before(limb.end);
    }
    for (BvhLimb& limb : map_.arms) {
      limb.upper_driver = last_before(limb.middle);
      limb.middle_driver = limb.end >= 0 ? last_before(limb.end) : limb.middle;
    }
    // the head turns at the neck: the last neck joint below the head carries its orientation
    map_.head_driver = forced("neck");
    map_.neck = map_.head;
    if (map_.head_driver < 0) {
      map_.head_driver = map_.head;
      if (parent(map_.head) != map_.chest && is_ancestor(map_.chest, map_.head))
        map_.head_driver = parent(map_.head);
    }
    for (int k = map_.head; k >= 0 && parent(k) != map_.chest; k = parent(k)) map_.neck = parent(k);
    if (!is_ancestor(map_.chest, map_.head)) map_.neck = map_.head;

    std::vector<bool> used(n_, false);
    for (const auto& [body, joint] : map_.mapped()) used[joint] = true;
    for (int j = 0; j < n_; ++j)
      if (!used[j]) map_.ignored.push_back(j);
    if (map_.layout.empty()) map_.layout = is_own_layout() ? "kw" : "auto";
  }
  // this project's skeleton: exactly the 14 bodies, each joint named after its body
  bool is_own_layout() const {
    if (n_ != 14) return false;
    for (const auto& [body, joint] : map_.mapped())
      if (name(joint) != body) return false;
    return true;
  }

  [[noreturn]] void fail() const {
    std::string problem = "cannot map this skeleton onto the character:";
    if (!ambiguous_.empty()) {
      problem += " left/right ambiguous:";
      for (size_t i = 0; i < ambiguous_.size(); ++i) problem += (i ? "; " : " ") + ambiguous_[i];
      problem += ";";
    }
    std::vector<std::string> sideless;
    for (int j = 0; j < n_; ++j) {
      const JointKind k = names_[j].kind;
      const bool limb = k == JointKind::kThigh || k == JointKind::kShin || k == JointKind::kFoot ||
                        k == JointKind::kUpperArm || k == JointKind::kForearm ||
                        k == JointKind::kHand || k == JointKind::kShoulder;
      if (limb && names_[j].side == JointSide::kNone) sideless.push_back(quoted(name(j)));
    }
    if (!sideless.empty()) {
      problem +=
          " left/right ambiguous: " + join(sideless) + " name no side (Left/Right, L/R, _l/_r);";
    }
    if (!missing_.empty()) {
      std::vector<std::string> bodies;
      for (const std::string& b : missing_) bodies.push_back(wanted(b));
      problem += " not found: " + join(bodies) + ";";
    }
    std::vector<std::string> unplaced;
    for (int j = 0; j < n_; ++j)
      if (names_[j].kind == JointKind::kUnknown) unplaced.push_back(quoted(name(j)));
    problem += " joints not placed: " + (unplaced.empty() ? std::string("none") : join(unplaced)) +
               "; name them in a table with --map FILE.json (docs/foundation.md)";
    throw InputError(source_, 0, problem);
  }
  static std::string join(const std::vector<std::string>& items) {
    std::string out;
    for (size_t i = 0; i < items.size() && i < kMaxNamesInMessage; ++i)
      out += (i ? ", " : "") + items[i];
    if (items.size() > kMaxNamesInMessage)
      out += ", ... (" + std::to_string(items.size()) + " in all)";
    return out;
  }

  const BvhClip& clip_;
  const std::string& source_;
  const int n_;
  std::vector<JointName> names_;
  std::vector<int> depth_;
  std::vector<bool> forced_;
  std::vector<std::pair<std::string, int>> forced_roles_;
  std::vector<std::string> missing_, ambiguous_;
  BvhSkeletonMap map_;
};

}  // namespace

const std::vector<std::string>& bvh_table_roles() {
  static const std::vector<std::string> roles = [] {
    std::vector<std::string> r;
    for (const RoleKind& k : role_kinds()) r.push_back(k.role);
    return r;
  }();
  return roles;
}

std::vector<std::pair<std::string, int>> BvhSkeletonMap::mapped() const {
  std::vector<std::pair<std::string, int>> out = {
      {"pelvis", pelvis}, {"abdomen", abdomen}, {"chest", chest}, {"head", head_driver}};
  for (int s : {kL, kR}) {
    out.emplace_back(std::string("upper_arm") + kSuffix[s], arms[s].upper);
    out.emplace_back(std::string("forearm") + kSuffix[s], arms[s].middle);
  }
  for (int s : {kL, kR}) {
    out.emplace_back(std::string("thigh") + kSuffix[s], legs[s].upper);
    out.emplace_back(std::string("shin") + kSuffix[s], legs[s].middle);
    out.emplace_back(std::string("foot") + kSuffix[s], legs[s].end);
  }
  return out;
}

BvhSkeletonMap map_bvh_skeleton(const BvhClip& clip, const std::string& source,
                                const BvhNameTable* table) {
  if (clip.joints.empty()) throw InputError(source, 0, "no joints to map");
  // the hierarchy walks below need parents before children (as every read clip has)
  for (size_t j = 0; j < clip.joints.size(); ++j) {
    const int p = clip.joints[j].parent;
    if (p >= static_cast<int>(j) || p < -1)
      throw InputError(source, 0,
                       "joint " + quoted(clip.joints[j].name) + " has no earlier parent");
  }
  return Mapper(clip, source, table).run();
}

}  // namespace kw

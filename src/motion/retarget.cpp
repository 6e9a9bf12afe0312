#include "motion/retarget.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "character/character.h"
#include "core/error.h"
#include "kinematics/foot_geometry.h"
#include "kinematics/forward_kinematics.h"
#include "motion/ground_feet.h"

namespace kw {
namespace {

// global transforms of every source joint in frame f
struct SourceGlobals {
  std::vector<Vec3> positions;
  std::vector<Quat> orientations;
};

SourceGlobals source_fk(const BvhClip& clip, int frame) {
  SourceGlobals g;
  const int n = static_cast<int>(clip.joints.size());
  g.positions.resize(n);
  g.orientations.resize(n);
  for (int j = 0; j < n; ++j) {
    const Quat r = frame < 0 ? Quat::Identity() : clip.local_rotation(frame, j);
    const Vec3 t = frame < 0 ? clip.joints[j].offset : clip.local_translation(frame, j);
    const int p = clip.joints[j].parent;
    if (p < 0) {
      g.positions[j] = t;
      g.orientations[j] = r;
    } else {
      g.positions[j] = g.positions[p] + g.orientations[p] * t;
      g.orientations[j] = g.orientations[p] * r;
    }
  }
  return g;
}

// the character's rest-pose bone direction of a body: towards its (first) child joint
Vec3 rest_bone_direction(const Skeleton& skeleton, int body) {
  for (int c = 0; c < skeleton.size(); ++c)
    if (skeleton[c].parent == body) return skeleton[c].offset.normalized();
  return -Vec3::UnitZ();
}

// The rest pose's facing from its hip line (left hip minus right hip), to the nearest quarter turn
// about up: exactly the identity for a file facing +x (the character's rest), as CMU's do.
Quat rest_facing(const Vec3& left) {
  const double yaw = std::atan2(-left.x(), left.y());  // 0 when the left hip is at +y
  const int quarters = static_cast<int>(std::lround(yaw / (kPi / 2)));
  if (quarters % 4 == 0) return Quat::Identity();
  return Quat(Eigen::AngleAxisd(quarters * (kPi / 2), kUp));
}
bool is_identity(const Quat& q) {
  return q.w() == 1.0 && q.x() == 0.0 && q.y() == 0.0 && q.z() == 0.0;
}

Motion retarget_direct(const Skeleton& skeleton, const BvhClip& clip) {
  Motion m;
  m.fps = 1.0 / clip.frame_time;
  std::vector<int> src(skeleton.size());
  for (int b = 0; b < skeleton.size(); ++b) src[b] = clip.find(skeleton[b].name);
  for (int f = 0; f < static_cast<int>(clip.frames.size()); ++f) {
    Pose p = Pose::rest(skeleton, clip.local_translation(f, src[0]));
    for (int b = 0; b < skeleton.size(); ++b) p.rotations[b] = clip.local_rotation(f, src[b]);
    project_to_hinges(skeleton, p);
    m.frames.push_back(p);
  }
  return m;
}

// Many captures start with a calibration pose (the CMU BVH conversions: a T-pose in frame 0) from
// which the next frame jumps: no joint moves 0.1 m in one capture frame (12 m/s at 120 Hz).
void drop_calibration_pose(const Skeleton& skeleton, Motion& m) {
  if (m.size() < 3) return;
  const GlobalPose a = forward_kinematics(skeleton, m.frames[0]);
  const GlobalPose b = forward_kinematics(skeleton, m.frames[1]);
  for (int i = 0; i < skeleton.size(); ++i)
    if ((a.positions[i] - b.positions[i]).norm() > 0.1) {
      m.frames.erase(m.frames.begin());
      return;
    }
}

void align_to_x(Motion& m) {
  // walking direction: first-to-last root displacement; for clips that barely travel, the
  // pelvis's heading in the first frame
  const Vec3 d = horizontal(m.frames.back().root_position - m.frames.front().root_position);
  const Vec3 f = m.frames.front().rotations[0] * kForward;
  const double yaw = d.norm() > 0.5 ? std::atan2(d.y(), d.x()) : std::atan2(f.y(), f.x());
  const Quat turn(Eigen::AngleAxisd(-yaw, kUp));
  const Vec3 start = horizontal(m.frames.front().root_position);
  for (Pose& p : m.frames) {
    p.root_position = turn * (p.root_position - start);
    p.rotations[0] = turn * p.rotations[0];
  }
}

}  // namespace

Motion retarget(const Skeleton& skeleton, const BvhClip& clip, const JointMap& map,
                const RetargetOptions& options) {
  if (clip.frames.empty()) throw InputError("clip", 0, "no frames to retarget");
  if (map.direct) return retarget_direct(skeleton, clip);

  const SourceGlobals rest = source_fk(clip, -1);
  const auto joint = [&](const std::string& name) {
    const int j = clip.find(name);
    if (j < 0) throw std::invalid_argument("retarget: the clip has no joint '" + name + "'");
    return j;
  };
  const int lhip = joint(map.left_hip), rhip = joint(map.right_hip);
  // the way the file's rest pose faces (a quarter turn about up; most face +x, some -y)
  const Quat facing = rest_facing(rest.positions[lhip] - rest.positions[rhip]);
  const auto bone_start = [&](const JointMapEntry& e) {
    return rest.positions[joint(e.source_bone_start.empty() ? e.source : e.source_bone_start)];
  };
  const auto bone_end = [&](const JointMapEntry& e) {
    const int j = joint(e.source_bone_end);
    return e.bone_end_site ? Vec3(rest.positions[j] + clip.joints[j].end_site) : rest.positions[j];
  };
  // per body: source joint and the rest alignment A with G_body = G_source * A (docs/design.md §4)
  struct Binding {
    int body, source;
    Quat align;
  };
  std::vector<Binding> bindings;
  for (const JointMapEntry& e : map.entries) {
    Binding b{skeleton.index(e.body), joint(e.source), facing};
    if (!e.source_bone_end.empty()) {
      const Vec3 src_dir = bone_end(e) - bone_start(e);
      // A takes the character's rest bone, turned to the file's facing, onto the source's rest
      // bone, both in world axes: the smallest rotation, so T-pose, A-pose and CMU rest poses
      // give the same motion
      const Vec3 ours = rest_bone_direction(skeleton, b.body);
      const Vec3 our_dir = is_identity(facing) ? ours : Vec3(facing * ours);
      b.align = Quat::FromTwoVectors(our_dir, src_dir.normalized());
      if (!is_identity(facing)) b.align = b.align * facing;
    }
    bindings.push_back(b);
  }
  // leg length (hip to ankle along the rest-pose thigh and shank bones) sets the root's scale
  const auto bone = [&](const JointMapEntry& e) { return (bone_end(e) - bone_start(e)).norm(); };
  const double source_leg = bone(map.entry("thigh_l")) + bone(map.entry("shin_l"));
  const double our_leg = -(skeleton[kShinL].offset.z() + skeleton[kFootL].offset.z());
  const double scale = our_leg / source_leg;

  Motion m;
  m.fps = 1.0 / clip.frame_time;
  for (int f = 0; f < static_cast<int>(clip.frames.size()); ++f) {
    const SourceGlobals g = source_fk(clip, f);
    std::vector<Quat> global(skeleton.size(), Quat::Identity());
    for (const Binding& b : bindings)
      global[b.body] = (g.orientations[b.source] * b.align).normalized();
    Pose p = Pose::rest(skeleton, scale * 0.5 * (g.positions[lhip] + g.positions[rhip]));
    for (int b = 0; b < skeleton.size(); ++b) {
      const int parent = skeleton[b].parent;
      p.rotations[b] = parent < 0 ? global[b] : global[parent].conjugate() * global[b];
    }
    project_to_hinges(skeleton, p);
    m.frames.push_back(p);
  }
  if (options.drop_calibration_pose) drop_calibration_pose(skeleton, m);
  if (options.align_heading) align_to_x(m);
  if (options.ground_feet) ground_feet(skeleton, m);
  return m;
}

Motion resample(const Motion& motion, double fps) {
  Motion out;
  out.fps = fps;
  if (motion.frames.empty()) return out;
  const double duration = motion.duration();
  const int n = static_cast<int>(std::floor(duration * fps + 1e-9)) + 1;
  for (int k = 0; k < n; ++k) {
    const double s = k / fps * motion.fps;  // position in source frames
    const int i = std::min(static_cast<int>(s), motion.size() - 1);
    const int j = std::min(i + 1, motion.size() - 1);
    out.frames.push_back(interpolate(motion.frames[i], motion.frames[j], s - i));
  }
  return out;
}

MotionImport import_motion_bvh(const Skeleton& skeleton, const std::string& path,
                               const RetargetOptions& options,
                               const BvhImportOptions& import_options) {
  BvhImport in = read_bvh_import(path, import_options);
  MotionImport out;
  out.map = make_joint_map(skeleton, in.clip, in.map);
  const Motion m = retarget(skeleton, in.clip, out.map, options);
  out.motion = std::abs(m.fps - kPoseRateHz) < 1e-9 ? m : resample(m, kPoseRateHz);
  out.units = in.units;
  out.length_guessed = in.length_guessed;
  out.up_axis_guessed = in.up_axis_guessed;
  out.warnings = std::move(in.clip.warnings);
  return out;
}

Motion load_motion_bvh(const Skeleton& skeleton, const std::string& path,
                       const RetargetOptions& options, const BvhImportOptions& import_options) {
  return import_motion_bvh(skeleton, path, options, import_options).motion;
}

BvhClip motion_to_bvh(const Skeleton& skeleton, const Motion& motion) {
  BvhClip clip;
  clip.frame_time = motion.frame_time();
  for (int b = 0; b < skeleton.size(); ++b) {
    BvhJoint j;
    j.name = skeleton[b].name;
    j.parent = skeleton[b].parent;
    j.offset = skeleton[b].offset;
    if (j.parent < 0)
      j.channels = {BvhChannel::kXposition, BvhChannel::kYposition, BvhChannel::kZposition};
    j.channels.insert(j.channels.end(),
                      {BvhChannel::kZrotation, BvhChannel::kYrotation, BvhChannel::kXrotation});
    bool leaf = true;
    for (int c = 0; c < skeleton.size(); ++c) leaf = leaf && skeleton[c].parent != b;
    if (leaf) {
      j.has_end_site = true;
      j.end_site = skeleton[b].com_local() * 2.0;
    }
    clip.joints.push_back(j);
  }
  for (const Pose& p : motion.frames) {
    std::vector<double> values;
    for (int b = 0; b < skeleton.size(); ++b) {
      if (b == 0)
        values.insert(values.end(),
                      {p.root_position.x(), p.root_position.y(), p.root_position.z()});
      // R = Rz * Ry * Rx
      const Vec3 zyx = p.rotations[b].normalized().toRotationMatrix().eulerAngles(2, 1, 0);
      values.insert(values.end(), {zyx[0], zyx[1], zyx[2]});
    }
    clip.frames.push_back(std::move(values));
  }
  return clip;
}

void write_motion_bvh(const Skeleton& skeleton, const Motion& motion, const std::string& path) {
  write_bvh(path, motion_to_bvh(skeleton, motion));
}

}  // namespace kw

// BVH clip -> Kinect frames: forward kinematics over the clip's own hierarchy, then each Kinect
// joint from a point between two joints (or end sites) found by the skeleton map.
#include "input/bvh_performer.h"

#include <cmath>
#include <optional>
#include <vector>

#include "core/error.h"

namespace kw {

namespace {

// a point of the BVH skeleton: a joint, or its end site
struct BvhPoint {
  const char* joint = nullptr;
  bool end_site = false;
};

// a Kinect joint at from + t (to - from); t = 0 with no `to` for a joint of its own
struct JointSource {
  Joint joint;
  BvhPoint from;
  BvhPoint to;
  double t = 0.0;
  TrackingState state = TrackingState::kTracked;
};

struct Layout {
  const char* name;
  std::vector<JointSource> joints;
};

constexpr auto kTracked = TrackingState::kTracked;
constexpr auto kInferred = TrackingState::kInferred;

// the project's character (data/base_walk.bvh): no hands, so the hand points extend the forearm
// (hand 8 %, tip 20 % of its length beyond the wrist, the thumb with the hand)
const Layout& kw_layout() {
  static const Layout layout = {
      "kw",
      {
          {Joint::kSpineBase, {"pelvis"}, {}, 0.0, kTracked},
          {Joint::kSpineMid, {"abdomen"}, {}, 0.0, kTracked},
          {Joint::kNeck, {"head"}, {}, 0.0, kTracked},
          {Joint::kHead, {"head"}, {"head", true}, 0.5, kTracked},
          {Joint::kSpineShoulder, {"upper_arm_l"}, {"upper_arm_r"}, 0.5, kInferred},
          {Joint::kShoulderLeft, {"upper_arm_l"}, {}, 0.0, kTracked},
          {Joint::kElbowLeft, {"forearm_l"}, {}, 0.0, kTracked},
          {Joint::kWristLeft, {"forearm_l", true}, {}, 0.0, kTracked},
          {Joint::kHandLeft, {"forearm_l"}, {"forearm_l", true}, 1.08, kInferred},
          {Joint::kHandTipLeft, {"forearm_l"}, {"forearm_l", true}, 1.2, kInferred},
          {Joint::kThumbLeft, {"forearm_l"}, {"forearm_l", true}, 1.08, kInferred},
          {Joint::kShoulderRight, {"upper_arm_r"}, {}, 0.0, kTracked},
          {Joint::kElbowRight, {"forearm_r"}, {}, 0.0, kTracked},
          {Joint::kWristRight, {"forearm_r", true}, {}, 0.0, kTracked},
          {Joint::kHandRight, {"forearm_r"}, {"forearm_r", true}, 1.08, kInferred},
          {Joint::kHandTipRight, {"forearm_r"}, {"forearm_r", true}, 1.2, kInferred},
          {Joint::kThumbRight, {"forearm_r"}, {"forearm_r", true}, 1.08, kInferred},
          {Joint::kHipLeft, {"thigh_l"}, {}, 0.0, kTracked},
          {Joint::kKneeLeft, {"shin_l"}, {}, 0.0, kTracked},
          {Joint::kAnkleLeft, {"foot_l"}, {}, 0.0, kTracked},
          {Joint::kFootLeft, {"foot_l", true}, {}, 0.0, kTracked},
          {Joint::kHipRight, {"thigh_r"}, {}, 0.0, kTracked},
          {Joint::kKneeRight, {"shin_r"}, {}, 0.0, kTracked},
          {Joint::kAnkleRight, {"foot_r"}, {}, 0.0, kTracked},
          {Joint::kFootRight, {"foot_r", true}, {}, 0.0, kTracked},
      },
  };
  return layout;
}

// a table point resolved to a joint index of the clip
struct ResolvedPoint {
  int joint = -1;
  bool end_site = false;
};
struct ResolvedSource {
  ResolvedPoint from, to;
  bool has_to = false;
  double t = 0.0;
  TrackingState state = kTracked;
};

// the table's points in the clip, or nothing if a joint (or end site) is missing
std::optional<std::vector<ResolvedSource>> resolve(const Layout& layout, const BvhClip& clip) {
  const auto point = [&clip](const BvhPoint& p, ResolvedPoint& out) {
    out.joint = clip.find(p.joint);
    out.end_site = p.end_site;
    return out.joint >= 0 && (!p.end_site || clip.joints[out.joint].has_end_site);
  };
  std::vector<ResolvedSource> sources(kJointCount);
  for (const JointSource& s : layout.joints) {
    ResolvedSource& r = sources[static_cast<int>(s.joint)];
    if (!point(s.from, r.from)) return std::nullopt;
    r.has_to = s.to.joint != nullptr;
    if (r.has_to && !point(s.to, r.to)) return std::nullopt;
    r.t = s.t;
    r.state = s.state;
  }
  return sources;
}

// The Kinect joints from a mapped skeleton (bvh_skeleton_map.h). Where the file has no joint for
// one (no fingers, no neck), a point along the forearm or between the shoulders, kInferred.
std::vector<ResolvedSource> sources_from_map(const BvhClip& clip, const BvhSkeletonMap& map) {
  std::vector<ResolvedSource> sources(kJointCount);
  const auto first_child = [&clip](int j) {
    for (size_t k = j + 1; k < clip.joints.size(); ++k)
      if (clip.joints[k].parent == j) return static_cast<int>(k);
    return -1;
  };
  // a joint, or its End Site when it has one and `end_site` is asked for
  const auto at = [&clip](int j, bool end_site = false) {
    return ResolvedPoint{j, end_site && clip.joints[j].has_end_site};
  };
  // the end of the chain below j (first children): its End Site, else the last joint
  const auto chain_end = [&](int j) {
    for (int c = first_child(j); c >= 0; c = first_child(j)) j = c;
    return at(j, true);
  };
  const auto set = [&](Joint joint, ResolvedPoint from, TrackingState state = kTracked) {
    ResolvedSource& s = sources[static_cast<int>(joint)];
    s.from = from;
    s.state = state;
  };
  const auto between = [&](Joint joint, ResolvedPoint from, ResolvedPoint to, double t,
                           TrackingState state = kTracked) {
    ResolvedSource& s = sources[static_cast<int>(joint)];
    s = {from, to, true, t, state};
  };

  set(Joint::kSpineBase, at(map.pelvis));
  const size_t n = map.spine.size();
  if (n >= 2) {
    between(Joint::kSpineMid, at(map.spine[n - 2]), at(map.spine[n - 1]), 0.5);
  } else {
    between(Joint::kSpineMid, at(map.pelvis), at(map.chest), 0.5);
  }
  set(Joint::kNeck, at(map.head_driver));
  const int head_child = first_child(map.head);
  if (clip.joints[map.head].has_end_site) {
    between(Joint::kHead, at(map.head), at(map.head, true), 0.5);
  } else if (head_child >= 0) {
    between(Joint::kHead, at(map.head), at(head_child), 0.5);
  } else {
    set(Joint::kHead, at(map.head));
  }
  if (map.neck != map.head) {
    set(Joint::kSpineShoulder, at(map.neck));
  } else {
    between(Joint::kSpineShoulder, at(map.arms[0].upper), at(map.arms[1].upper), 0.5, kInferred);
  }
  struct ArmJoints {
    Joint shoulder, elbow, wrist, hand, tip, thumb;
  };
  const ArmJoints arm_joints[2] = {{Joint::kShoulderLeft, Joint::kElbowLeft, Joint::kWristLeft,
                                    Joint::kHandLeft, Joint::kHandTipLeft, Joint::kThumbLeft},
                                   {Joint::kShoulderRight, Joint::kElbowRight, Joint::kWristRight,
                                    Joint::kHandRight, Joint::kHandTipRight, Joint::kThumbRight}};
  for (int s = 0; s < 2; ++s) {
    const BvhLimb& arm = map.arms[s];
    const ArmJoints& k = arm_joints[s];
    set(k.shoulder, at(arm.upper));
    set(k.elbow, at(arm.middle));
    const ResolvedPoint wrist = arm.end >= 0 ? at(arm.end) : at(arm.middle, true);
    set(k.wrist, wrist);
    // no fingers: hand 8 %, tip 20 % of the forearm beyond the wrist, the thumb with the hand
    const ResolvedPoint elbow = at(arm.middle);
    if (arm.tip >= 0) {
      set(k.hand, at(arm.tip));
      set(k.tip, chain_end(arm.tip));
    } else {
      between(k.hand, elbow, wrist, 1.08, kInferred);
      between(k.tip, elbow, wrist, 1.2, kInferred);
    }
    if (arm.thumb >= 0) {
      set(k.thumb, chain_end(arm.thumb));
    } else {
      between(k.thumb, elbow, wrist, 1.08, kInferred);
    }
  }
  struct LegJoints {
    Joint hip, knee, ankle, foot;
  };
  const LegJoints leg_joints[2] = {
      {Joint::kHipLeft, Joint::kKneeLeft, Joint::kAnkleLeft, Joint::kFootLeft},
      {Joint::kHipRight, Joint::kKneeRight, Joint::kAnkleRight, Joint::kFootRight}};
  for (int s = 0; s < 2; ++s) {
    const BvhLimb& leg = map.legs[s];
    const LegJoints& k = leg_joints[s];
    set(k.hip, at(leg.upper));
    set(k.knee, at(leg.middle));
    set(k.ankle, at(leg.end));
    const int toe = leg.tip >= 0 ? leg.tip : first_child(leg.end);
    if (toe >= 0) {
      set(k.foot, at(toe));
    } else if (clip.joints[leg.end].has_end_site) {
      set(k.foot, at(leg.end, true));
    } else {
      set(k.foot, at(leg.end), kInferred);
    }
  }
  return sources;
}

// world positions (z up) of every joint and end site of one frame
void frame_positions(const BvhClip& clip, int frame, std::vector<Vec3>& joint_positions,
                     std::vector<Vec3>& end_sites) {
  const size_t n = clip.joints.size();
  std::vector<Quat> rotation(n);
  joint_positions.resize(n);
  end_sites.resize(n);
  for (size_t j = 0; j < n; ++j) {
    const int parent = clip.joints[j].parent;
    const Quat local = clip.local_rotation(frame, static_cast<int>(j));
    const Vec3 offset = clip.local_translation(frame, static_cast<int>(j));
    if (parent < 0) {
      joint_positions[j] = offset;
      rotation[j] = local;
    } else {
      joint_positions[j] = joint_positions[parent] + rotation[parent] * offset;
      rotation[j] = rotation[parent] * local;
    }
    end_sites[j] = joint_positions[j] + rotation[j] * clip.joints[j].end_site;
  }
}

}  // namespace

BvhPerformerOptions default_bvh_performer_options() {
  return {};
}

Performance bvh_performance(const BvhClip& clip, const std::string& source,
                            const BvhPerformerOptions& options) {
  return bvh_performance(clip, map_bvh_skeleton(clip, source), source, options);
}

Performance bvh_performance(const BvhClip& clip, const BvhSkeletonMap& map,
                            const std::string& source, const BvhPerformerOptions& options) {
  // this project's own skeleton has a table of its own (no hands, no neck); any other from the map
  std::optional<std::vector<ResolvedSource>> sources;
  if (map.layout == "kw") sources = resolve(kw_layout(), clip);
  if (!sources) sources = sources_from_map(clip, map);
  if (clip.frames.empty()) throw InputError(source, 0, "no frames");

  Performance performance;
  performance.format = "bvh";
  performance.source = source;
  performance.warnings = clip.warnings;

  std::vector<Vec3> joints, end_sites;
  const auto position = [&](const ResolvedPoint& p) {
    return p.end_site ? end_sites[p.joint] : joints[p.joint];
  };
  // the camera from the first frame: the performer's left along the hip line, facing the sensor
  std::vector<std::array<Vec3, kJointCount>> world(clip.frames.size());
  for (size_t f = 0; f < clip.frames.size(); ++f) {
    frame_positions(clip, static_cast<int>(f), joints, end_sites);
    for (int j = 0; j < kJointCount; ++j) {
      const ResolvedSource& s = (*sources)[j];
      const Vec3 from = position(s.from);
      world[f][j] = s.has_to ? from + s.t * (position(s.to) - from) : from;
    }
  }
  if (options.drop_calibration_pose && world.size() >= 3) {
    const double jump = options.calibration_jump_speed_mps * clip.frame_time;
    for (int j = 0; j < kJointCount; ++j) {
      if ((world[1][j] - world[0][j]).norm() > jump) {
        world.erase(world.begin());
        performance.warnings.push_back("dropped frame 1, a calibration pose (" +
                                       std::string(joint_name(j)) + " jumps from it)");
        break;
      }
    }
  }
  const auto& first = world.front();
  Vec3 left = first[static_cast<int>(Joint::kHipLeft)] - first[static_cast<int>(Joint::kHipRight)];
  left.z() = 0.0;
  if (left.norm() < 1e-6) throw InputError(source, 0, "the first frame's hips coincide");
  left.normalize();
  const Vec3 forward = left.cross(kUp);
  // performer (forward, left, up) -> camera (toward the sensor = -z, sensor's right = -x, up = y)
  Mat3 to_camera;
  to_camera.row(0) = -left.transpose();
  to_camera.row(1) = kUp.transpose();
  to_camera.row(2) = -forward.transpose();
  const Vec3 first_root = first[static_cast<int>(Joint::kSpineBase)];
  for (size_t f = 0; f < world.size(); ++f) {
    PersonFrame frame;
    frame.time_s = static_cast<double>(f) * clip.frame_time;
    Vec3 origin = first_root;
    if (options.in_place) {
      origin.head<2>() = world[f][static_cast<int>(Joint::kSpineBase)].head<2>();
    }
    origin.z() = 0.0;  // keep heights: the floor stays at z = 0
    for (int j = 0; j < kJointCount; ++j) {
      frame.positions[j] = to_camera * (world[f][j] - origin) +
                           Vec3(0.0, -options.sensor_height_m, options.distance_m);
      frame.tracking[j] = (*sources)[j].state;
    }
    performance.frames.push_back(frame);
  }
  return performance;
}

Performance read_bvh_performance(const std::string& path, const BvhPerformerOptions& options,
                                 const BvhImportOptions& import_options) {
  const BvhImport in = read_bvh_import(path, import_options);
  return bvh_performance(in.clip, in.map, path, options);
}

}  // namespace kw

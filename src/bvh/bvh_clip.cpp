// BvhClip queries and the length-unit guess.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "bvh/bvh.h"
#include "bvh/bvh_detail.h"

namespace kw {

namespace bvh_detail {

std::string_view channel_name(BvhChannel c) {
  static constexpr std::array<std::string_view, 6> kNames = {"Xposition", "Yposition", "Zposition",
                                                             "Xrotation", "Yrotation", "Zrotation"};
  return kNames[static_cast<int>(c)];
}

}  // namespace bvh_detail

namespace {

// index of joint j's first value in a frame
int first_channel(const BvhClip& clip, int joint) {
  int first = 0;
  for (int j = 0; j < joint; ++j) first += static_cast<int>(clip.joints[j].channels.size());
  return first;
}

}  // namespace

int BvhClip::channel_count() const {
  int count = 0;
  for (const BvhJoint& joint : joints) count += static_cast<int>(joint.channels.size());
  return count;
}

int BvhClip::find(const std::string& name) const {
  for (size_t j = 0; j < joints.size(); ++j) {
    if (joints[j].name == name) return static_cast<int>(j);
  }
  return -1;
}

Quat BvhClip::local_rotation(int frame, int joint) const {
  const BvhJoint& bvh_joint = joints.at(joint);
  const std::vector<double>& values = frames.at(frame);
  const int first = first_channel(*this, joint);
  // channels compose in the order listed: R = R_c1 * R_c2 * R_c3
  Quat rotation = Quat::Identity();
  for (size_t c = 0; c < bvh_joint.channels.size(); ++c) {
    const BvhChannel channel = bvh_joint.channels[c];
    if (bvh_detail::is_position(channel)) continue;
    const Vec3 axis = Vec3::Unit(bvh_detail::channel_axis(channel));
    rotation = rotation * Quat(Eigen::AngleAxisd(values.at(first + c), axis));
  }
  return rotation.normalized();
}

Vec3 BvhClip::local_translation(int frame, int joint) const {
  const BvhJoint& bvh_joint = joints.at(joint);
  const std::vector<double>& values = frames.at(frame);
  const int first = first_channel(*this, joint);
  // each position channel replaces its component of the offset (BVH root convention)
  Vec3 translation = bvh_joint.offset;
  for (size_t c = 0; c < bvh_joint.channels.size(); ++c) {
    const BvhChannel channel = bvh_joint.channels[c];
    if (bvh_detail::is_position(channel)) {
      translation[bvh_detail::channel_axis(channel)] = values.at(first + c);
    }
  }
  return translation;
}

std::vector<Vec3> BvhClip::rest_positions() const {
  std::vector<Vec3> rest(joints.size(), Vec3::Zero());
  for (size_t j = 0; j < joints.size(); ++j) {
    const int parent = joints[j].parent;
    const bool has_parent = parent >= 0 && static_cast<size_t>(parent) < j;
    rest[j] = (has_parent ? rest[parent] : Vec3::Zero()) + joints[j].offset;
  }
  return rest;
}

double guess_bvh_length_scale(const BvhClip& clip_in_file_units) {
  const std::vector<BvhJoint>& joints = clip_in_file_units.joints;
  if (joints.empty()) return 1.0;
  // rest pose (offsets only) in world axes, z up
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<Vec3> rest(joints.size());
  Vec3 low = Vec3::Constant(kInf), high = Vec3::Constant(-kInf);
  for (size_t j = 0; j < joints.size(); ++j) {
    const int parent = joints[j].parent;
    const bool has_parent = parent >= 0 && static_cast<size_t>(parent) < j;
    rest[j] = (has_parent ? rest[parent] : Vec3::Zero()) + joints[j].offset;
    low = low.cwiseMin(rest[j]);
    high = high.cwiseMax(rest[j]);
    if (joints[j].has_end_site) {
      low = low.cwiseMin(rest[j] + joints[j].end_site);
      high = high.cwiseMax(rest[j] + joints[j].end_site);
    }
  }
  // hip height: the root above the lowest point (legs hang down in a rest pose); for skeletons
  // whose rest pose is not upright, fall back to the overall size (hip height ~0.53 x stature)
  constexpr double kHipHeightPerStature = 0.53;
  const double hip_height = rest[0].z() - low.z();
  const double size_estimate = kHipHeightPerStature * (high - low).maxCoeff();
  const double estimate = std::max(hip_height, size_estimate);
  if (!(estimate > 0) || !std::isfinite(estimate)) return 1.0;  // a point: nothing to judge by

  // the candidate unit that brings the hip nearest a standing adult's, on a log scale
  constexpr double kAdultHipHeight = 0.9;  // m
  constexpr std::array<double, 5> kCandidates = {1.0, 0.056444, 0.0254, 0.01, 0.001};
  double best = kCandidates[0];
  double best_error = kInf;
  for (double scale : kCandidates) {
    const double error = std::abs(std::log(estimate * scale / kAdultHipHeight));
    if (error < best_error) {
      best_error = error;
      best = scale;
    }
  }
  return best;
}

}  // namespace kw

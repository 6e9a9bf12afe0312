// Internals shared by the BVH reader, writer and clip: channel names, the up-axis relabelling and
// the limits beyond which a file is refused as absurd. Not part of the module's public interface.
#pragma once

#include <string_view>

#include "bvh/bvh.h"

namespace kw::bvh_detail {

// limits beyond which an input is refused rather than allocated (fail at the edge,
// docs/design.md §2)
inline constexpr int kMaxJoints = 1000;
inline constexpr int kMaxDepth = 200;                // nesting of JOINT blocks
inline constexpr long long kMaxFrames = 1'000'000;   // ~2.3 h at 120 Hz
inline constexpr long long kMaxValues = 10'000'000;  // frames x channels
inline constexpr double kMaxAbsOffset = 1e6;         // file units
inline constexpr double kMaxAbsValue = 1e9;          // file units or degrees
inline constexpr double kMinFrameTime = 1e-6;        // s
inline constexpr double kMaxFrameTime = 10.0;        // s
inline constexpr int kMaxWordsPerHierarchyLine =
    64;  // a hierarchy line is a keyword and a few words

inline bool is_position(BvhChannel c) {
  return c <= BvhChannel::kZposition;
}
// 0, 1, 2 for X, Y, Z
inline int channel_axis(BvhChannel c) {
  return static_cast<int>(c) % 3;
}
inline BvhChannel make_channel(bool position, int axis) {
  return static_cast<BvhChannel>((position ? 0 : 3) + axis);
}

// the name a file uses, e.g. "Zrotation"
std::string_view channel_name(BvhChannel c);

// up-axis relabelling (a cyclic permutation, so a proper rotation and Euler channels stay exact):
// for a y-up file, file X -> world Y, file Y -> world Z, file Z -> world X; for z up, identity
inline int file_to_world_axis(int file_axis, char up_axis) {
  return up_axis == 'y' ? (file_axis + 1) % 3 : file_axis;
}
inline int world_to_file_axis(int world_axis, char up_axis) {
  return up_axis == 'y' ? (world_axis + 2) % 3 : world_axis;
}
inline Vec3 file_to_world(const Vec3& f, char up_axis) {
  Vec3 w;
  for (int a = 0; a < 3; ++a) w[file_to_world_axis(a, up_axis)] = f[a];
  return w;
}
inline Vec3 world_to_file(const Vec3& w, char up_axis) {
  Vec3 f;
  for (int a = 0; a < 3; ++a) f[world_to_file_axis(a, up_axis)] = w[a];
  return f;
}
inline BvhChannel file_to_world(BvhChannel c, char up_axis) {
  return make_channel(is_position(c), file_to_world_axis(channel_axis(c), up_axis));
}
inline BvhChannel world_to_file(BvhChannel c, char up_axis) {
  return make_channel(is_position(c), world_to_file_axis(channel_axis(c), up_axis));
}

// 'y' or 'z' for an accepted up axis (either case), 0 otherwise
inline char normalized_up_axis(char up_axis) {
  if (up_axis == 'y' || up_axis == 'Y') return 'y';
  if (up_axis == 'z' || up_axis == 'Z') return 'z';
  return 0;
}

}  // namespace kw::bvh_detail

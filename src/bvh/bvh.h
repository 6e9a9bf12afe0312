// BVH motion files (Biovision hierarchy): the clip as the file holds it, and reading/writing it.
//
// A clip keeps the file's own joint hierarchy and Euler channels; reading converts lengths to
// metres and the file's up axis to the world's z up (core/conventions.h) by relabelling axes, so
// rotations stay exact. Rotation channels compose in the order listed: "Zrotation Xrotation
// Yrotation" means R = Rz * Rx * Ry. Angles in the file are degrees; in a BvhClip they are radians.
#pragma once

#include <string>
#include <vector>

#include "core/conventions.h"

namespace kw {

enum class BvhChannel { kXposition, kYposition, kZposition, kXrotation, kYrotation, kZrotation };

struct BvhJoint {
  std::string name;
  int parent = -1;                   // -1 for the root
  Vec3 offset = Vec3::Zero();        // in the parent's frame, m, world axes
  std::vector<BvhChannel> channels;  // world axes (after the up-axis relabelling)
  Vec3 end_site = Vec3::Zero();      // the "End Site" offset, if has_end_site
  bool has_end_site = false;
};

struct BvhClip {
  std::vector<BvhJoint> joints;  // parents before children, in file order
  double frame_time = 1.0 / 30;  // s
  // frames[f] holds every channel value of frame f, joints in order, channels in order:
  // positions in metres, rotations in radians
  std::vector<std::vector<double>> frames;
  // things the reader tolerated and a user should hear about (e.g. a wrong "Frames:" count)
  std::vector<std::string> warnings;

  int channel_count() const;
  int find(const std::string& name) const;  // joint index, -1 if none
  // the rotation and translation of joint j in frame f (local to the parent; translation is the
  // offset unless the joint has position channels, which replace it)
  Quat local_rotation(int frame, int joint) const;
  Vec3 local_translation(int frame, int joint) const;
  // every joint's position in the rest pose (offsets only, no channels), world axes
  std::vector<Vec3> rest_positions() const;
};

struct BvhUnits {
  double length_scale = 1.0;  // metres per file length unit (CMU: 0.056444, cm: 0.01, inch: 0.0254)
  char up_axis = 'y';         // the file's up axis: 'y' (usual) or 'z'
};

// Guesses the length unit from the skeleton's size (a standing adult's hip height is ~0.9 m):
// returns 1, 0.056444 (CMU's units), 0.0254, 0.01 or 0.001 for a clip read with length_scale 1.
double guess_bvh_length_scale(const BvhClip& clip_in_file_units);

// Parses BVH text. `source` names the file in errors. Throws InputError (source, line, problem) for
// anything malformed, truncated, empty or absurd; never returns a partial clip. As read_bvh, with
// units.length_scale <= 0 the scale is guessed.
BvhClip parse_bvh(const std::string& text, const std::string& source, const BvhUnits& units);
// Reads a file; with units.length_scale <= 0 the scale is guessed (guess_bvh_length_scale).
BvhClip read_bvh(const std::string& path, BvhUnits units = {0.0, 'y'});

// Writes BVH text in the given file convention (inverse of parse_bvh), each number in the shortest
// form that reads back to the same double (at most 17 significant digits), so that
// parse(write(clip)) reproduces every value. Throws std::invalid_argument for a clip no BVH file
// can hold (no root at joint 0, a parent after its child, frames of the wrong size, ...).
std::string format_bvh(const BvhClip& clip, const BvhUnits& units = {1.0, 'y'});
void write_bvh(const std::string& path, const BvhClip& clip, const BvhUnits& units = {1.0, 'y'});

}  // namespace kw

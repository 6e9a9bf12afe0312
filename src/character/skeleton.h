// The character's one skeleton definition (docs/design.md §3). Kinematics, the MuJoCo model
// (mjcf.h), the viewer's shapes and the retargeting tables (joint_map.h) are all derived from it.
//
// Rest pose: standing upright facing +x, arms hanging at the sides, every body frame aligned with
// the world. A body's frame sits at its joint; its offset is the joint's position in the parent's
// frame. A pose stores each body's rotation relative to its parent (the root's relative to the
// world), so global rotation R_b = R_parent(b) * q_b and position p_b = p_parent + R_parent *
// offset.
#pragma once

#include <string>
#include <vector>

#include "core/conventions.h"

namespace kw {

enum class JointType { kFree, kBall, kHinge };
enum class Side { kCenter, kLeft, kRight };
enum class Shape { kCapsule, kBox, kSphere };

// A collision and mass shape in its body's frame.
struct Geom {
  Shape shape = Shape::kCapsule;
  Vec3 from = Vec3::Zero();  // capsule: segment end points; box, sphere: `from` is the centre
  Vec3 to = Vec3::Zero();
  double radius = 0.05;           // capsule, sphere
  Vec3 half_size = Vec3::Zero();  // box

  Vec3 center() const { return shape == Shape::kCapsule ? Vec3(0.5 * (from + to)) : from; }
};

struct Body {
  std::string name;
  int parent = -1;                     // index of the parent body, -1 for the root
  Vec3 offset = Vec3::Zero();          // joint position in the parent's frame, m
  JointType joint = JointType::kBall;  // the joint that connects it to the parent
  Vec3 hinge_axis = Vec3::UnitY();     // kHinge: axis in the body frame; positive angle = flexion
  double range_min = 0.0;              // kHinge: joint limits, rad
  double range_max = 0.0;
  double mass = 1.0;  // kg
  Geom geom;          // one shape per body; its centre is the body's CM
  Side side = Side::kCenter;
  int mirror = -1;          // the same body on the other side (itself when central)
  bool upper_body = false;  // every body above the pelvis (docs/design.md §3)

  Vec3 com_local() const { return geom.center(); }
};

// Immutable once built; bodies are ordered so that a parent comes before its children.
struct Skeleton {
  std::vector<Body> bodies;

  int size() const { return static_cast<int>(bodies.size()); }
  const Body& operator[](int i) const { return bodies[i]; }
  // body index by name, -1 if there is none
  int find(const std::string& name) const;
  // like find(), but throws std::invalid_argument naming the body
  int index(const std::string& name) const;
  double total_mass() const;
  // degrees of freedom: 6 (free root) + 3 per ball joint + 1 per hinge
  int dof_count() const;
  // true if `body` is `ancestor` or lies in its subtree
  bool in_subtree(int body, int ancestor) const;
};

}  // namespace kw

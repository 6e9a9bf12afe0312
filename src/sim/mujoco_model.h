// Loading the generated MJCF (mjcf.h) into MuJoCo, and moving poses between the skeleton's
// representation (kinematics/pose.h) and MuJoCo's generalised coordinates.
//
// qpos layout per joint, always found through jnt_qposadr (never assumed contiguous,
// docs/design.md §6):
//   free root: world position (x, y, z), then world orientation (w, x, y, z);
//   ball: rotation relative to the parent (w, x, y, z);
//   hinge: angle about the hinge axis, rad.
// Because every body frame is aligned with its parent's in the rest pose, these are exactly the
// pose's root position and per-body rotations.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

#include "character/skeleton.h"
#include "kinematics/pose.h"

namespace kw {

// RAII ownership of MuJoCo's model and data.
struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, MjModelDeleter>;
using DataPtr = std::unique_ptr<mjData, MjDataDeleter>;

// Compiles MJCF text from memory (through a MuJoCo virtual file system, no temporary file).
// Throws std::runtime_error with MuJoCo's message if it does not compile. If `warning` is given it
// receives the compiler's warning text (empty when there is none).
ModelPtr load_model(const std::string& mjcf_xml, std::string* warning = nullptr);

// A fresh mjData for `model`, in the model's reference configuration (qpos0).
DataPtr make_data(const mjModel* model);

// A DoF's name for logs: its joint's, with the component in brackets for a ball or free joint
// ("foot_l_joint[1]"); "" for -1 or a DoF the model does not have.
std::string dof_name(const mjModel* model, int dof);

// Where each skeleton body lives in a model compiled from make_mjcf(skeleton, ...), indexed by
// skeleton body. Build it once per model; the model may hold other bodies too (extra_bodies_xml).
struct BodyMap {
  std::vector<int> body;      // MuJoCo body id
  std::vector<int> joint;     // id of the joint connecting the body to its parent
  std::vector<int> qpos_adr;  // jnt_qposadr of that joint: its first qpos entry
  std::vector<int> dof_adr;   // jnt_dofadr of that joint: its first qvel / qfrc entry
  std::vector<int> geom;      // the body's geom
};

// Looks every skeleton body, joint and geom up by name (mjcf.h names) and checks that the model
// matches the skeleton: same parents, one joint per body of the skeleton's type. Throws
// std::invalid_argument naming the first mismatch.
BodyMap make_body_map(const Skeleton& skeleton, const mjModel* model);

// Writes the character's entries of qpos (nq long) from a pose; entries of other joints are left
// as they are. Hinges take the pose rotation's twist about the hinge axis (kw::hinge_angle),
// wrapped to (-pi, pi]; quaternions are normalised.
void pose_to_qpos(const Skeleton& skeleton, const BodyMap& map, const Pose& pose, double* qpos);
// The pose that the character's entries of qpos describe.
Pose qpos_to_pose(const Skeleton& skeleton, const BodyMap& map, const double* qpos);

// The same, looking the map up on each call (convenient outside hot loops).
void pose_to_qpos(const Skeleton& skeleton, const mjModel* model, const Pose& pose, double* qpos);
Pose qpos_to_pose(const Skeleton& skeleton, const mjModel* model, const double* qpos);

}  // namespace kw

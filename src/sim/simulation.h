// One simulated world: a shared, constant MuJoCo model and this simulation's own mutable state
// (docs/design.md §6, STYLE "model vs state").
//
// The model (`const mjModel*`) and the skeleton are never modified, so any number of Simulations,
// in any number of threads, may share one of each; each Simulation owns its mjData. A Simulation
// is copyable (a full copy of its mjData) and its dynamic state can be saved and restored cheaply
// (SimState), so the optimiser can branch a rollout.
//
// Timing of derived quantities: as after any mj_step, the position-dependent quantities MuJoCo
// keeps (body poses xpos/xquat, subtree centres of mass, the contact list and contact forces)
// belong to the configuration at the start of the last step, one timestep (1/900 s) behind
// qpos/qvel. After reset() and restore() they belong to the current configuration.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <vector>

#include <Eigen/Core>

#include "kinematics/pose.h"
#include "sim/mujoco_model.h"

namespace kw {

// Everything that determines how a simulation continues: restoring a SimState and stepping gives
// bit for bit the steps the saved simulation would have taken.
struct SimState {
  double time = 0.0;                    // s
  std::vector<double> qpos;             // nq
  std::vector<double> qvel;             // nv
  std::vector<double> act;              // na
  std::vector<double> qacc_warmstart;   // nv: the constraint solver's starting point
  std::vector<double> qfrc_constraint;  // nv: last forward contact force, the hybrid dynamics'
                                        // first guess (hybrid_dynamics.h)
  std::array<mjWarningStat, mjNWARNING> warnings{};  // MuJoCo's warning counts since reset
};

// One contact of the last contact solve: the two MuJoCo geoms that touch.
struct GeomContact {
  int geom1 = -1;
  int geom2 = -1;
};

// A foot's contact with the floor.
struct FootContact {
  bool touching = false;      // at least one contact between the foot's geom and the floor
  double normal_force = 0.0;  // N, summed over those contacts (the floor pushing the foot up)
};

class Simulation {
 public:
  // `skeleton` and `model` (compiled from make_mjcf(skeleton, ...)) must outlive the simulation
  // and are never modified. Throws std::invalid_argument if the model is not the skeleton's
  // (make_body_map) or has no bodies named "foot_l" and "foot_r". The state starts at the model's
  // qpos0 (the rest pose at the origin); call reset().
  Simulation(const Skeleton& skeleton, const mjModel* model);
  Simulation(const Simulation& other);
  Simulation& operator=(const Simulation& other);
  Simulation(Simulation&&) noexcept = default;
  Simulation& operator=(Simulation&&) noexcept = default;

  // Starts over at `pose` (time 0, MuJoCo's warnings cleared, no applied forces). With `next`, the
  // velocities are the finite difference (next - pose) / dt in MuJoCo's conventions
  // (mj_differentiatePos): root linear velocity in the world frame, root angular velocity in the
  // root's frame, ball joints' angular velocity in the child frame, hinge rates; without it they
  // are zero. Then runs mj_forward, so every derived quantity belongs to `pose`.
  void reset(const Pose& pose, const Pose* next = nullptr, double dt = 1.0 / kPoseRateHz);
  // The same with central-difference velocities about `pose`, from the poses `dt` before and
  // after it: the mean of (pose − before) / dt and (after − pose) / dt.
  void reset(const Pose& pose, const Pose& before, const Pose& after, double dt);

  // The whole dynamic state, and going back to one saved from a simulation of the same model.
  SimState save() const;
  void restore(const SimState& state);

  const Skeleton& skeleton() const { return *skeleton_; }
  const mjModel* model() const { return model_; }
  // MuJoCo's state and results; steppers (hybrid_dynamics.h) write it, everything else reads it
  // or uses the named calls below
  mjData* data() { return data_.get(); }
  const mjData* data() const { return data_.get(); }
  const BodyMap& body_map() const { return map_; }

  double time() const { return data_->time; }               // s
  double timestep() const { return model_->opt.timestep; }  // s
  Eigen::Map<const Eigen::VectorXd> qpos() const { return {data_->qpos, model_->nq}; }
  Eigen::Map<const Eigen::VectorXd> qvel() const { return {data_->qvel, model_->nv}; }

  // the character's current configuration (from qpos, so never stale)
  Pose pose() const;
  // world position of the root (pelvis) frame's origin, from qpos, m
  Vec3 root_position() const;
  // world linear velocity of the root frame's origin (the free joint's qvel), m/s
  Vec3 root_linear_velocity() const;

  // a skeleton body's frame origin and orientation in the world (xpos, xquat; see the timing note
  // above)
  Vec3 body_position(int body) const;
  Quat body_orientation(int body) const;
  // the character's whole-body centre of mass (subtree_com of the root), m
  Vec3 center_of_mass() const;

  // contact of a foot (Side::kLeft or kRight) with the floor, from the last contact solve
  FootContact foot_contact(Side side) const;
  // whether the foot touches the floor (foot_contact's `touching`, without summing the forces)
  bool foot_touches(Side side) const;
  // height of a foot's lowest sole corner above the floor plane, m (negative: inside it)
  double sole_height(Side side) const;
  // whether any character geom other than the feet touches the floor (a fall, fall_detector.h);
  // if so and `body` is given, it receives the first such skeleton body
  bool non_foot_floor_contact(int* body = nullptr) const;

  // The bodies that are not the character's: each its own kinematic tree on a free joint (a game's
  // stones, boxes and bullets, game_model.h). MuJoCo body ids. The character itself only moves by
  // its joint torques, so these throw std::invalid_argument for one of its bodies or a body
  // without its own free joint.
  // Puts free body `body` at `position` (m) with `orientation`, moving at `velocity` (m/s, world)
  // and spinning at `spin` (rad/s, the body's own frame: MuJoCo's free-joint convention). Only
  // qpos and qvel change: the derived quantities follow at the next step.
  void place_free_body(int body, const Vec3& position, const Quat& orientation,
                       const Vec3& velocity, const Vec3& spin = Vec3::Zero());
  // a free body's position (m), orientation and linear velocity (m/s, world), from qpos / qvel
  Vec3 free_body_position(int body) const;
  Quat free_body_orientation(int body) const;
  Vec3 free_body_velocity(int body) const;

  // Any MuJoCo body's or geom's world frame (xpos/xmat, geom_xpos/geom_xmat; see the timing note
  // above), by MuJoCo id (body_position takes a skeleton body).
  Vec3 model_body_position(int body) const;
  Mat3 model_body_rotation(int body) const;
  Vec3 geom_position(int geom) const;
  Quat geom_orientation(int geom) const;

  // the contacts of the last contact solve: how many, and the geoms of contact i < contact_count()
  int contact_count() const { return data_->ncon; }
  GeomContact contact(int i) const { return {data_->contact[i].geom1, data_->contact[i].geom2}; }

  // Fault injection (./kw soak): every velocity NaN, as a simulation that blew up; the fall
  // check must catch it (fall_detector.h).
  void inject_nan_velocities();

  // MuJoCo ids: the floor geom (-1 if the model has none) and a foot's geom
  int floor_geom() const { return floor_geom_; }
  int foot_geom(Side side) const { return map_.geom[foot_body(side)]; }
  // the skeleton body of a foot (named "foot_l" / "foot_r")
  int foot_body(Side side) const { return foot_body_[side == Side::kLeft ? 0 : 1]; }
  // the DoFs of the character's internal (non-root) joints, ascending; the root's are the six from
  // body_map().dof_adr[0]
  const std::vector<int>& internal_dofs() const { return internal_dofs_; }

 private:
  const Skeleton* skeleton_;
  const mjModel* model_;
  DataPtr data_;
  BodyMap map_;
  int floor_geom_ = -1;
  // whether contact `c` of the last collision is between `foot_geom` and the floor
  bool foot_floor_pair(int c, int foot_geom) const;
  int foot_body_[2] = {-1, -1};  // skeleton bodies foot_l, foot_r
  std::vector<int> geom_body_;   // per MuJoCo geom: its skeleton body, -1 if not the character's
  std::vector<int> internal_dofs_;

  // the free joint of a body that is not the character's (place_free_body); throws otherwise
  int free_joint_of(int body) const;
};

// Plain forward step with joint torques `tau` (nv entries, N m for hinges and ball joints' three
// components): writes them to qfrc_applied, except the free root's six entries and any DoF that is
// not the character's, which are set to zero (no force on the root, docs/design.md §3), then
// mj_step.
void step_with_torques(Simulation& sim, const Eigen::VectorXd& tau);

}  // namespace kw

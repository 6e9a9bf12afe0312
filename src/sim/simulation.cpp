#include "sim/simulation.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "character/mjcf.h"

namespace kw {
namespace {

Vec3 vec3(const double* v) {
  return {v[0], v[1], v[2]};
}

// DoFs a joint of this type has in qvel
int dof_count(JointType t) {
  switch (t) {
    case JointType::kFree:
      return 6;
    case JointType::kBall:
      return 3;
    case JointType::kHinge:
      return 1;
  }
  return 0;
}

template <typename T>
std::vector<T> copy_of(const T* p, int n) {
  return std::vector<T>(p, p + n);
}

void copy_into(double* dst, const std::vector<double>& src, int n, const char* what) {
  if (static_cast<int>(src.size()) != n)
    throw std::invalid_argument(std::string("Simulation::restore: ") + what +
                                " has the wrong size for this model");
  std::copy(src.begin(), src.end(), dst);
}

}  // namespace

Simulation::Simulation(const Skeleton& skeleton, const mjModel* model)
    : skeleton_(&skeleton),
      model_(model),
      data_(make_data(model)),
      map_(make_body_map(skeleton, model)) {
  floor_geom_ = mj_name2id(model, mjOBJ_GEOM, kFloorGeomName);
  foot_body_[0] = skeleton.index("foot_l");
  foot_body_[1] = skeleton.index("foot_r");
  geom_body_.assign(model->ngeom, -1);
  for (int b = 0; b < skeleton.size(); ++b) {
    geom_body_[map_.geom[b]] = b;
    if (b == 0) continue;
    for (int k = 0; k < dof_count(skeleton[b].joint); ++k)
      internal_dofs_.push_back(map_.dof_adr[b] + k);
  }
  std::sort(internal_dofs_.begin(), internal_dofs_.end());
  mj_forward(model_, data_.get());
}

Simulation::Simulation(const Simulation& other)
    : skeleton_(other.skeleton_),
      model_(other.model_),
      data_(make_data(other.model_)),
      map_(other.map_),
      floor_geom_(other.floor_geom_),
      foot_body_{other.foot_body_[0], other.foot_body_[1]},
      geom_body_(other.geom_body_),
      internal_dofs_(other.internal_dofs_) {
  mj_copyData(data_.get(), model_, other.data_.get());
}

Simulation& Simulation::operator=(const Simulation& other) {
  if (this != &other) *this = Simulation(other);
  return *this;
}

void Simulation::reset(const Pose& pose, const Pose* next, double dt) {
  const mjModel* m = model_;
  mjData* d = data_.get();
  // time 0, zero velocities and applied forces, warnings cleared
  mj_resetData(m, d);
  pose_to_qpos(*skeleton_, map_, pose, d->qpos);
  if (next) {
    // mj_differentiatePos uses qvel's conventions: free linear world-frame, angular in the
    // body (child) frame from the quaternion difference, hinges the angle rate (docs/design.md §6)
    std::vector<double> qpos_next = copy_of(d->qpos, m->nq);
    pose_to_qpos(*skeleton_, map_, *next, qpos_next.data());
    mj_differentiatePos(m, d->qvel, dt, d->qpos, qpos_next.data());
  }
  mj_forward(m, d);
}

void Simulation::reset(const Pose& pose, const Pose& before, const Pose& after, double dt) {
  const mjModel* m = model_;
  mjData* d = data_.get();
  mj_resetData(m, d);
  std::vector<double> qpos_before = copy_of(d->qpos, m->nq);
  std::vector<double> qpos_after = qpos_before;
  pose_to_qpos(*skeleton_, map_, pose, d->qpos);
  pose_to_qpos(*skeleton_, map_, before, qpos_before.data());
  pose_to_qpos(*skeleton_, map_, after, qpos_after.data());
  // both differences in qvel's conventions (see above); each ball joint's in the earlier
  // pose's frame, which differs from `pose`'s by one frame's rotation (second order)
  std::vector<double> v_before(m->nv), v_after(m->nv);
  mj_differentiatePos(m, v_before.data(), dt, qpos_before.data(), d->qpos);
  mj_differentiatePos(m, v_after.data(), dt, d->qpos, qpos_after.data());
  for (int i = 0; i < m->nv; ++i) d->qvel[i] = 0.5 * (v_before[i] + v_after[i]);
  mj_forward(m, d);
}

SimState Simulation::save() const {
  const mjModel* m = model_;
  const mjData* d = data_.get();
  SimState s;
  s.time = d->time;
  s.qpos = copy_of(d->qpos, m->nq);
  s.qvel = copy_of(d->qvel, m->nv);
  s.act = copy_of(d->act, m->na);
  s.qacc_warmstart = copy_of(d->qacc_warmstart, m->nv);
  s.qfrc_constraint = copy_of(d->qfrc_constraint, m->nv);
  std::copy(d->warning, d->warning + mjNWARNING, s.warnings.begin());
  return s;
}

void Simulation::restore(const SimState& s) {
  const mjModel* m = model_;
  mjData* d = data_.get();
  const auto write_state = [&] {
    copy_into(d->qpos, s.qpos, m->nq, "qpos");
    copy_into(d->qvel, s.qvel, m->nv, "qvel");
    copy_into(d->act, s.act, m->na, "act");
    copy_into(d->qacc_warmstart, s.qacc_warmstart, m->nv, "qacc_warmstart");
    copy_into(d->qfrc_constraint, s.qfrc_constraint, m->nv, "qfrc_constraint");
    d->time = s.time;
  };
  mj_resetData(m, d);
  write_state();
  // derived quantities for the restored configuration
  mj_forward(m, d);
  // mj_forward normalises qpos's quaternions in place (changing last bits) and overwrites the
  // warm start and the constraint force: write the state again so the next step is bit for bit
  // the one the saved simulation would have taken
  write_state();
  std::copy(s.warnings.begin(), s.warnings.end(), d->warning);
}

Pose Simulation::pose() const {
  return qpos_to_pose(*skeleton_, map_, data_->qpos);
}

Vec3 Simulation::root_position() const {
  return vec3(data_->qpos + map_.qpos_adr[0]);
}

Vec3 Simulation::root_linear_velocity() const {
  return vec3(data_->qvel + map_.dof_adr[0]);
}

Vec3 Simulation::body_position(int body) const {
  return vec3(data_->xpos + 3 * map_.body[body]);
}

Quat Simulation::body_orientation(int body) const {
  const double* q = data_->xquat + 4 * map_.body[body];
  return Quat(q[0], q[1], q[2], q[3]);
}

Vec3 Simulation::center_of_mass() const {
  return vec3(data_->subtree_com + 3 * map_.body[0]);
}

int Simulation::free_joint_of(int body) const {
  const mjModel* m = model_;
  if (body <= 0 || body >= m->nbody)
    throw std::invalid_argument("Simulation: no body " + std::to_string(body));
  if (m->body_rootid[body] == m->body_rootid[map_.body[0]])
    throw std::invalid_argument("Simulation: body " + std::to_string(body) +
                                " is the character's; it moves by its joint torques only");
  const int joint = m->body_jntadr[body];
  if (m->body_jntnum[body] != 1 || m->jnt_type[joint] != mjJNT_FREE)
    throw std::invalid_argument("Simulation: body " + std::to_string(body) +
                                " has no free joint of its own");
  return joint;
}

void Simulation::place_free_body(int body, const Vec3& position, const Quat& orientation,
                                 const Vec3& velocity, const Vec3& spin) {
  const int joint = free_joint_of(body);
  // free joint: qpos position, quaternion (w, x, y, z); qvel linear (world), angular (body)
  double* x = data_->qpos + model_->jnt_qposadr[joint];
  double* u = data_->qvel + model_->jnt_dofadr[joint];
  const Quat q = orientation.normalized();
  const double values[7] = {position.x(), position.y(), position.z(), q.w(), q.x(), q.y(), q.z()};
  std::copy(values, values + 7, x);
  for (int k = 0; k < 3; ++k) {
    u[k] = velocity[k];
    u[3 + k] = spin[k];
  }
}

Vec3 Simulation::free_body_position(int body) const {
  return vec3(data_->qpos + model_->jnt_qposadr[free_joint_of(body)]);
}

Quat Simulation::free_body_orientation(int body) const {
  const double* x = data_->qpos + model_->jnt_qposadr[free_joint_of(body)] + 3;
  return Quat(x[0], x[1], x[2], x[3]);
}

Vec3 Simulation::free_body_velocity(int body) const {
  return vec3(data_->qvel + model_->jnt_dofadr[free_joint_of(body)]);
}

Vec3 Simulation::model_body_position(int body) const {
  return vec3(data_->xpos + 3 * body);
}

Mat3 Simulation::model_body_rotation(int body) const {
  // xmat is row-major
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(data_->xmat + 9 * body);
}

Vec3 Simulation::geom_position(int geom) const {
  return vec3(data_->geom_xpos + 3 * geom);
}

Quat Simulation::geom_orientation(int geom) const {
  double q[4];
  mju_mat2Quat(q, data_->geom_xmat + 9 * geom);
  return Quat(q[0], q[1], q[2], q[3]);
}

void Simulation::inject_nan_velocities() {
  std::fill(data_->qvel, data_->qvel + model_->nv, std::numeric_limits<double>::quiet_NaN());
}

bool Simulation::foot_floor_pair(int c, int foot) const {
  const mjContact& con = data_->contact[c];
  return (con.geom1 == foot && con.geom2 == floor_geom_) ||
         (con.geom2 == foot && con.geom1 == floor_geom_);
}

bool Simulation::foot_touches(Side side) const {
  if (floor_geom_ < 0) return false;
  const int foot = foot_geom(side);
  for (int c = 0; c < data_->ncon; ++c)
    if (foot_floor_pair(c, foot)) return true;
  return false;
}

FootContact Simulation::foot_contact(Side side) const {
  FootContact fc;
  if (floor_geom_ < 0) return fc;
  const int foot = foot_geom(side);
  const mjData* d = data_.get();
  for (int c = 0; c < d->ncon; ++c) {
    if (!foot_floor_pair(c, foot)) continue;
    fc.touching = true;
    // contacts left out of the solve (efc_address < 0) carry no force
    if (d->contact[c].efc_address < 0) continue;
    double f[6];
    mj_contactForce(model_, d, c, f);
    // f[0] is the normal force, non-negative whichever geom comes first
    fc.normal_force += f[0];
  }
  return fc;
}

double Simulation::sole_height(Side side) const {
  const int g = foot_geom(side);
  const mjData* d = data_.get();
  const double* size = model_->geom_size + 3 * g;
  const double* r = d->geom_xmat + 9 * g;  // row-major: row 2 is the world z of each box axis
  // the lowest of a box's corners lies |z-extent| of each half-axis below its centre
  const double reach =
      std::abs(r[6]) * size[0] + std::abs(r[7]) * size[1] + std::abs(r[8]) * size[2];
  const double floor = floor_geom_ < 0 ? 0.0 : d->geom_xpos[3 * floor_geom_ + 2];
  return d->geom_xpos[3 * g + 2] - reach - floor;
}

bool Simulation::non_foot_floor_contact(int* body) const {
  if (floor_geom_ < 0) return false;
  const mjData* d = data_.get();
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    int other;
    if (con.geom1 == floor_geom_)
      other = con.geom2;
    else if (con.geom2 == floor_geom_)
      other = con.geom1;
    else
      continue;
    const int b = geom_body_[other];
    if (b < 0 || b == foot_body_[0] || b == foot_body_[1]) continue;
    if (body) *body = b;
    return true;
  }
  return false;
}

void step_with_torques(Simulation& sim, const Eigen::VectorXd& tau) {
  const mjModel* m = sim.model();
  mjData* d = sim.data();
  assert(tau.size() == m->nv);
  // qfrc_applied persists between steps: rewrite all of it, the root's rows zero
  // (docs/design.md §3)
  std::fill(d->qfrc_applied, d->qfrc_applied + m->nv, 0.0);
  for (int i : sim.internal_dofs()) d->qfrc_applied[i] = tau[i];
  mj_step(m, d);
}

}  // namespace kw

#include "games/object_pool.h"

#include <stdexcept>

namespace kw {
namespace {

int id_of(const mjModel* m, mjtObj type, const std::string& name) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw std::invalid_argument("ObjectPool: the model has no '" + name + "'");
  return id;
}

}  // namespace

ObjectPool::ObjectPool(const mjModel* m, const GameModel& game) : slots_(game.slots) {
  const int n = size();
  in_play_.assign(n, false);
  slot_of_geom_.assign(m->ngeom, -1);
  for (int i = 0; i < n; ++i) {
    const std::string& name = slots_[i].name;
    body_.push_back(id_of(m, mjOBJ_BODY, name));
    const int joint = id_of(m, mjOBJ_JOINT, name + "_joint");
    if (m->jnt_type[joint] != mjJNT_FREE || m->jnt_bodyid[joint] != body_.back())
      throw std::invalid_argument("ObjectPool: '" + name + "' needs its own free joint");
    qpos_adr_.push_back(m->jnt_qposadr[joint]);
    dof_adr_.push_back(m->jnt_dofadr[joint]);
    geom_.push_back(id_of(m, mjOBJ_GEOM, name + "_geom"));
    slot_of_geom_[geom_.back()] = i;
  }
}

int ObjectPool::count_in_play(ObjectKind kind) const {
  int n = 0;
  for (int i = 0; i < size(); ++i) n += in_play_[i] && slots_[i].kind == kind;
  return n;
}

std::vector<int> ObjectPool::parked(ObjectKind kind) const {
  std::vector<int> out;
  for (int i = 0; i < size(); ++i)
    if (!in_play_[i] && slots_[i].kind == kind) out.push_back(i);
  return out;
}

void ObjectPool::place(mjData* d, int i, const Vec3& p, const Quat& q, const Vec3& v,
                       const Vec3& w) const {
  // free joint: qpos position, quaternion (w, x, y, z); qvel linear (world), angular (body)
  double* x = d->qpos + qpos_adr_[i];
  double* u = d->qvel + dof_adr_[i];
  const Quat qn = q.normalized();
  const double values[7] = {p.x(), p.y(), p.z(), qn.w(), qn.x(), qn.y(), qn.z()};
  for (int k = 0; k < 7; ++k) x[k] = values[k];
  for (int k = 0; k < 3; ++k) {
    u[k] = v[k];
    u[3 + k] = w[k];
  }
}

void ObjectPool::launch(mjData* d, int i, const Vec3& p, const Quat& q, const Vec3& v,
                        const Vec3& w) {
  place(d, i, p, q, v, w);
  in_play_[i] = true;
}

void ObjectPool::park(mjData* d, int i) {
  place(d, i, slots_[i].park, Quat::Identity(), Vec3::Zero(), Vec3::Zero());
  in_play_[i] = false;
}

void ObjectPool::mark_all_parked() {
  in_play_.assign(size(), false);
}

void ObjectPool::hold_parked(mjData* d) const {
  for (int i = 0; i < size(); ++i)
    if (!in_play_[i]) place(d, i, slots_[i].park, Quat::Identity(), Vec3::Zero(), Vec3::Zero());
}

Vec3 ObjectPool::position(const mjData* d, int i) const {
  const double* x = d->qpos + qpos_adr_[i];
  return {x[0], x[1], x[2]};
}

Quat ObjectPool::orientation(const mjData* d, int i) const {
  const double* x = d->qpos + qpos_adr_[i] + 3;
  return Quat(x[0], x[1], x[2], x[3]);
}

Vec3 ObjectPool::velocity(const mjData* d, int i) const {
  const double* u = d->qvel + dof_adr_[i];
  return {u[0], u[1], u[2]};
}

}  // namespace kw

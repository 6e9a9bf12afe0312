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

void ObjectPool::launch(Simulation& sim, int i, const Vec3& p, const Quat& q, const Vec3& v,
                        const Vec3& w) {
  sim.place_free_body(body_[i], p, q, v, w);
  in_play_[i] = true;
}

void ObjectPool::park(Simulation& sim, int i) {
  sim.place_free_body(body_[i], slots_[i].park, Quat::Identity(), Vec3::Zero());
  in_play_[i] = false;
}

void ObjectPool::mark_all_parked() {
  in_play_.assign(size(), false);
}

void ObjectPool::hold_parked(Simulation& sim) const {
  for (int i = 0; i < size(); ++i)
    if (!in_play_[i]) sim.place_free_body(body_[i], slots_[i].park, Quat::Identity(), Vec3::Zero());
}

}  // namespace kw

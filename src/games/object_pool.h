// The game objects of a model made by make_game_model (game_model.h) at run time: which are in
// play, launching one, parking it again (recycling), and where each is.
//
// The pool never grows: launching takes a parked slot (or reports that none is free), parking
// gives it back. A parked object is held at its parking spot at rest (hold_parked, once a
// frame: in 1/30 s it falls 5 mm), so it can touch nothing.
#pragma once

#include <mujoco/mujoco.h>

#include <vector>

#include "games/game_model.h"
#include "sim/simulation.h"

namespace kw {

class ObjectPool {
 public:
  // Looks every slot's body, joint and geom up in `model`; throws std::invalid_argument if one is
  // missing. All slots start parked.
  ObjectPool(const mjModel* model, const GameModel& game);

  int size() const { return static_cast<int>(slots_.size()); }
  const PoolSlot& slot(int i) const { return slots_[i]; }
  bool in_play(int i) const { return in_play_[i]; }
  // slots of `kind` in play now
  int count_in_play(ObjectKind kind) const;
  // the parked slots of `kind`, ascending
  std::vector<int> parked(ObjectKind kind) const;

  // puts slot i in play at `position` (m) and `orientation`, moving at `velocity` (m/s, world)
  // and spinning at `spin` (rad/s, in the object's own frame, MuJoCo's free-joint convention)
  void launch(Simulation& sim, int i, const Vec3& position, const Quat& orientation,
              const Vec3& velocity, const Vec3& spin = Vec3::Zero());
  // slot i back to its parking spot, at rest, out of play
  void park(Simulation& sim, int i);
  // every slot out of play; their state as Simulation::reset left it (at the parking spots)
  void mark_all_parked();
  // every parked slot back to its spot at rest (call once a frame)
  void hold_parked(Simulation& sim) const;

  // an object's state from qpos / qvel (never stale)
  Vec3 position(const Simulation& sim, int i) const { return sim.free_body_position(body_[i]); }
  Quat orientation(const Simulation& sim, int i) const {
    return sim.free_body_orientation(body_[i]);
  }
  Vec3 velocity(const Simulation& sim, int i) const { return sim.free_body_velocity(body_[i]); }

  int body(int i) const { return body_[i]; }
  int geom(int i) const { return geom_[i]; }
  // the slot whose geom this is, -1 if none
  int slot_of_geom(int geom) const {
    return geom >= 0 && geom < static_cast<int>(slot_of_geom_.size()) ? slot_of_geom_[geom] : -1;
  }

 private:
  std::vector<PoolSlot> slots_;
  std::vector<bool> in_play_;
  std::vector<int> body_, geom_;
  std::vector<int> slot_of_geom_;
};

}  // namespace kw

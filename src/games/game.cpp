#include "games/game.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "character/character.h"
#include "kinematics/heading.h"

namespace kw {

Game::Game(const GameModel& game, const mjModel* m, GameOptions options)
    : game_(game),
      options_(options),
      pool_(m, game),
      thrown_kind_(game.game == GameKind::kStones ? ObjectKind::kStone : ObjectKind::kBox),
      rng_(options.seed),
      flights_(pool_.size()),
      geom_role_(m->ngeom, GeomRole::kNone) {
  if (!(options.throw_interval_min_s > 0.0 &&
        options.throw_interval_min_s <= options.throw_interval_max_s) ||
      options.max_in_play < 0 || !(options.object_lifetime_s > 0.0))
    throw std::invalid_argument("Game: bad throw settings");
  // which geoms are the floor, the character's body and the held objects
  const int floor = mj_name2id(m, mjOBJ_GEOM, kFloorGeomName);
  const int pelvis = mj_name2id(m, mjOBJ_BODY, "pelvis");
  if (pelvis < 0) throw std::invalid_argument("Game: the model has no pelvis");
  for (int g = 0; g < m->ngeom; ++g)
    if (g == floor)
      geom_role_[g] = GeomRole::kFloor;
    else if (m->body_rootid[m->geom_bodyid[g]] == m->body_rootid[pelvis])
      geom_role_[g] = GeomRole::kCharacter;
  for (const HeldObject& h : game.held) {
    const int body = mj_name2id(m, mjOBJ_BODY, h.body.c_str());
    const int geom = mj_name2id(m, mjOBJ_GEOM, (h.body + "_geom").c_str());
    if (body < 0 || geom < 0) throw std::invalid_argument("Game: the model has no " + h.body);
    held_body_.push_back(body);
    geom_role_[geom] = GeomRole::kHeld;
    triggers_.emplace_back(h.side, options.trigger);
  }
  next_throw_s_ = options.first_throw_s;
}

double Game::uniform(double lo, double hi) {
  // from the generator's bits, the same on every platform
  return lo + (hi - lo) * (static_cast<double>(rng_() >> 11) * 0x1.0p-53);
}

void Game::fire(Side hand) {
  for (size_t h = 0; h < game_.held.size(); ++h)
    if (game_.held[h].side == hand) triggers_[h].fire();
}

void Game::launch_towards(Simulation& sim, int slot, const Vec3& target,
                          const Vec3& target_velocity, double speed, double flight_s,
                          const Vec3& from_direction, double height) {
  // the ballistic path that is at the target's future place after flight_s: the vertical speed
  // follows from the drop and the time, the horizontal from the speed
  const double g = 9.81;
  const Vec3 arrive = target + flight_s * horizontal(target_velocity);
  const double vz = (arrive.z() - height) / flight_s + 0.5 * g * flight_s;
  // too slow to make it in that time: keep a flat enough path, a little faster
  const double vh = std::sqrt(std::max(speed * speed - vz * vz, 0.09 * speed * speed));
  const Vec3 dir = horizontal(from_direction).normalized();
  Vec3 start = arrive + vh * flight_s * dir;
  start.z() = height;
  const Vec3 velocity = -vh * dir + vz * kUp;
  // boxes tumble a little; stones start without spin
  Quat q = Quat::Identity();
  Vec3 spin = Vec3::Zero();
  if (pool_.slot(slot).kind == ObjectKind::kBox) {
    q = Quat(Eigen::AngleAxisd(uniform(-kPi, kPi), kUp));
    spin = Vec3(uniform(-3, 3), uniform(-3, 3), uniform(-3, 3));
  }
  pool_.launch(sim, slot, start, q, velocity, spin);
  flights_[slot] = Flight{};
  flights_[slot].thrown_s = clock_s_;
  ++score_.spawned;
}

void Game::throw_next(Simulation& sim, const Vec3& walk_velocity) {
  const std::vector<int> free = pool_.parked(thrown_kind_);
  if (free.empty()) return;
  const int slot = free[std::min<size_t>(free.size() - 1, uniform(0, free.size()))];
  const bool stone = thrown_kind_ == ObjectKind::kStone;
  // from ahead of the character, within ±throw_angle of its heading
  const Vec3 f = heading_frame(sim.root_position(), sim.body_orientation(kPelvis)).forward();
  const double yaw = std::atan2(f.y(), f.x()) + deg(uniform(-1, 1) * options_.throw_angle_deg);
  const Vec3 dir(std::cos(yaw), std::sin(yaw), 0.0);
  const Vec3 across(-dir.y(), dir.x(), 0.0);
  const int chest_geom = sim.body_map().geom[kChest];
  const Vec3 chest = sim.geom_position(chest_geom);
  const Vec3 aim = chest + uniform(-1, 1) * options_.aim_lateral_m * across +
                   uniform(-options_.aim_low_m, options_.aim_high_m) * kUp;
  const double speed = stone ? uniform(options_.stone_speed_min, options_.stone_speed_max)
                             : uniform(options_.box_speed_min, options_.box_speed_max);
  const double flight = stone ? uniform(options_.stone_flight_min_s, options_.stone_flight_max_s)
                              : uniform(options_.box_flight_min_s, options_.box_flight_max_s);
  const double height = uniform(options_.throw_height_min_m, options_.throw_height_max_m);
  launch_towards(sim, slot, aim, walk_velocity, speed, flight, dir, height);
}

bool Game::throw_at(Simulation& sim, const Vec3& aim, double speed, double flight_s,
                    const Vec3& from_direction) {
  const std::vector<int> free = pool_.parked(thrown_kind_);
  if (free.empty()) return false;
  launch_towards(sim, free.front(), aim, Vec3::Zero(), speed, flight_s, from_direction,
                 aim.z() + 0.2);
  return true;
}

bool Game::shoot(Simulation& sim, Side hand) {
  for (size_t h = 0; h < game_.held.size(); ++h) {
    const HeldObject& held = game_.held[h];
    if (held.kind != ObjectKind::kGun || held.side != hand) continue;
    // a free bullet, or the one longest in flight
    std::vector<int> free = pool_.parked(ObjectKind::kBullet);
    int slot = free.empty() ? -1 : free.front();
    if (slot < 0) {
      for (int i = 0; i < pool_.size(); ++i)
        if (pool_.slot(i).kind == ObjectKind::kBullet &&
            (slot < 0 || flights_[i].thrown_s < flights_[slot].thrown_s))
          slot = i;
      if (slot < 0) return false;  // a pool without bullets
      pool_.park(sim, slot);
    }
    // the gun's frame is the forearm's: the barrel points along its −z
    const int body = held_body_[h];
    const Mat3 r = sim.model_body_rotation(body);
    const Vec3 origin = sim.model_body_position(body);
    const Vec3 dir = -r.col(2);
    const Vec3 muzzle = origin + r * held.muzzle;
    const double clearance = pool_.slot(slot).size.x() + 0.01;
    pool_.launch(sim, slot, muzzle + clearance * dir, Quat::Identity(),
                 options_.bullet_speed * dir);
    flights_[slot] = Flight{};
    flights_[slot].thrown_s = clock_s_;
    ++score_.shots;
    return true;
  }
  return false;
}

void Game::observe(const Simulation& sim) {
  const auto touch = [&](int geom, int other) {
    const int slot = pool_.slot_of_geom(geom);
    if (slot < 0 || !pool_.in_play(slot)) return;
    Flight& f = flights_[slot];
    switch (geom_role_[other]) {
      case GeomRole::kFloor:
        if (!f.on_floor) f.floor_s = clock_s_;
        f.on_floor = true;
        break;
      case GeomRole::kCharacter:
        if (!f.touched_held && !f.touched_body) f.body_first = true;
        f.touched_body = true;
        break;
      case GeomRole::kHeld:
        if (!f.touched_held && !f.touched_body) f.held_first = true;
        f.touched_held = true;
        break;
      case GeomRole::kNone: {
        const int hit_by = pool_.slot_of_geom(other);
        if (hit_by >= 0 && pool_.slot(hit_by).kind == ObjectKind::kBullet) f.shot = true;
        break;
      }
    }
  };
  for (int c = 0; c < sim.contact_count(); ++c) {
    const GeomContact contact = sim.contact(c);
    touch(contact.geom1, contact.geom2);
    touch(contact.geom2, contact.geom1);
  }
}

void Game::resolve(int slot) {
  const Flight& f = flights_[slot];
  switch (pool_.slot(slot).kind) {
    case ObjectKind::kStone:
      ++(f.body_first ? score_.hits : f.held_first ? score_.blocked : score_.dodged);
      break;
    case ObjectKind::kBox:
      ++(f.touched_body ? score_.hits : f.shot ? score_.stopped : score_.dodged);
      break;
    default:
      break;
  }
}

void Game::recycle(Simulation& sim) {
  const Vec3 pelvis = sim.root_position();
  for (int i = 0; i < pool_.size(); ++i) {
    if (!pool_.in_play(i)) continue;
    const Flight& f = flights_[i];
    const double age = clock_s_ - f.thrown_s;
    const bool bullet = pool_.slot(i).kind == ObjectKind::kBullet;
    const bool done = age > (bullet ? options_.bullet_lifetime_s : options_.object_lifetime_s) ||
                      (f.on_floor && clock_s_ - f.floor_s >= options_.floor_rest_s) ||
                      !(pool_.position(sim, i) - pelvis).allFinite() ||
                      (pool_.position(sim, i) - pelvis).norm() > 40.0;
    if (!done) continue;
    resolve(i);
    pool_.park(sim, i);
  }
}

void Game::tick(PlaySession& session, const PersonFrame* input,
                const std::function<void()>& mid_frame) {
  Walker& walker = session.walker();
  if (observed_ != &walker) {
    walker.set_step_observer([this](const Simulation& s) { observe(s); });
    observed_ = &walker;
  }
  Simulation& sim = walker.simulation();
  const double dt = 1.0 / kPoseRateHz;
  // a reset from outside (the viewer's) parked every object
  if (sim.time() < last_sim_time_) {
    for (int i = 0; i < pool_.size(); ++i)
      if (pool_.in_play(i)) resolve(i);
    pool_.mark_all_parked();
  }
  pool_.hold_parked(sim);

  // shots: one per closing of a hand holding a gun
  for (size_t h = 0; h < triggers_.size(); ++h)
    if (triggers_[h].update(input) && game_.held[h].kind == ObjectKind::kGun)
      shoot(sim, game_.held[h].side);
  // throws on their schedule, a few in the air at most
  if (clock_s_ >= next_throw_s_ - 1e-9 &&
      pool_.count_in_play(thrown_kind_) < options_.max_in_play) {
    throw_next(sim, sim.root_linear_velocity());
    next_throw_s_ =
        clock_s_ + uniform(options_.throw_interval_min_s, options_.throw_interval_max_s);
  }

  session.tick(input, mid_frame);
  clock_s_ += dt;
  since_fall_s_ += dt;
  if (session.stats().falls > falls_seen_) {
    // the session reset the character upright, which parked every object
    score_.falls += session.stats().falls - falls_seen_;
    falls_seen_ = session.stats().falls;
    for (int i = 0; i < pool_.size(); ++i)
      if (pool_.in_play(i)) resolve(i);
    pool_.mark_all_parked();
    since_fall_s_ = 0.0;
  }
  recycle(sim);
  last_sim_time_ = sim.time();
  score_.seconds = clock_s_;
  score_.survival_s = std::max(score_.survival_s, since_fall_s_);
}

void Game::objects(const Simulation& sim, std::vector<GameObjectState>& out) const {
  const mjModel* m = sim.model();
  out.clear();
  const auto add = [&](ObjectKind kind, int geom) {
    GameObjectState s;
    s.kind = kind;
    s.position = sim.geom_position(geom);
    s.orientation = sim.geom_orientation(geom);
    const double* size = m->geom_size + 3 * geom;
    s.size = Vec3(size[0], size[1], size[2]);
    out.push_back(s);
  };
  for (size_t h = 0; h < game_.held.size(); ++h)
    add(game_.held[h].kind, m->body_geomadr[held_body_[h]]);
  for (int i = 0; i < pool_.size(); ++i)
    if (pool_.in_play(i)) add(pool_.slot(i).kind, pool_.geom(i));
}

std::vector<std::string> Game::notes() const {
  if (kind() != GameKind::kBoxes || score_.shots > 0 || score_.spawned == 0) return {};
  bool hand_states = false;
  for (const HandTrigger& t : triggers_) hand_states |= t.uses_hand_state();
  return {
      hand_states
          ? "no shot was fired: the input tracks the hands but never closed one "
            "(Kinect hand state 'closed') nor sent a fire key, so no box could be stopped"
          : "no shot was fired: the input has no hand states and never pointed a gun "
            "(an arm held straight out: src/games/trigger.h) nor sent a fire key, so no box could "
            "be stopped"};
}

std::vector<std::pair<std::string, double>> score_fields(GameKind game, const GameScore& s) {
  std::vector<std::pair<std::string, double>> out = {{"spawned", s.spawned}};
  if (game == GameKind::kStones)
    out.emplace_back("blocked", s.blocked);
  else
    out.emplace_back("stopped", s.stopped);
  out.emplace_back("dodged", s.dodged);
  out.emplace_back("hits", s.hits);
  out.emplace_back("falls", s.falls);
  if (game == GameKind::kBoxes) out.emplace_back("shots", s.shots);
  out.emplace_back("seconds", s.seconds);
  out.emplace_back("survival_s", s.survival_s);
  return out;
}

std::vector<StateObject> state_objects(const Game& game, const Simulation& sim) {
  std::vector<GameObjectState> objects;
  game.objects(sim, objects);
  std::vector<StateObject> out;
  for (const GameObjectState& o : objects)
    out.push_back({object_kind_name(o.kind), o.position, o.orientation, o.size});
  return out;
}

}  // namespace kw

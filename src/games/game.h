// The two demo games' rules (docs/design.md §11; Lee & Kwon 2017 §7), one 30 Hz frame at a time on
// top of the live loop (PlaySession): things are thrown at the walking character, and the person's
// movements decide what happens to them in the physics.
//
// Game 1, rolling stones: stones (pool slots of radius 5-30 cm, mass ∝ volume) are thrown at the
// character at 5-10 m/s; it holds a stick in each hand. Each stone ends as *blocked* (it touched a
// stick before the body), a *hit* (it touched the body first) or *dodged* (neither).
// Game 2, boxes and guns: boxes of 1-20 kg are thrown at it; it holds a gun in each hand, and
// each closing of a hand (trigger.h) fires one bullet at 20 m/s from that gun's muzzle along the
// forearm. Each box ends as a *hit* (it touched the character), *stopped* (a bullet hit it and it
// never touched the character) or *dodged* (neither).
//
// Throws: every throw_interval (seeded), from a point throw_distance-ish ahead of the character
// within ±throw_angle of its heading, at a random aim point about its chest, on the ballistic path
// that reaches the point where the character will be (walking at its current velocity) after a
// random flight time, at the drawn speed exactly. Recycling: an object leaves play
// floor_rest_s after it first touches the floor, or object_lifetime_s after its throw, and its
// pool slot is reused (the pools never grow). A fall: PlaySession resets the character upright
// (which parks every object), the round counts it and play goes on.
//
// Everything an object does to the character is a real contact in MuJoCo's solve (the hybrid
// dynamics gives the character only joint torques, hybrid_dynamics.h). The one thing that is not
// physics: a bullet appears at the muzzle with its speed, and the gun feels no recoil.
// Deterministic: the same seed, model and inputs give the same score.
#pragma once

#include <functional>

#include <random>
#include <vector>

#include "games/object_pool.h"
#include "games/trigger.h"
#include "live/play_session.h"
#include "net/state_message.h"

namespace kw {

struct GameOptions {
  unsigned seed = 1;                  // throws: when, from where, how fast, aimed where
  double first_throw_s = 2.5;         // s after the start: calibration (~1.5 s) and a first step
  double throw_interval_min_s = 1.0;  // s between throws, uniform in [min, max]
  double throw_interval_max_s = 2.0;
  int max_in_play = 3;              // thrown objects in the air at once, at most
  double throw_angle_deg = 40.0;    // throws come from within ± this of the character's heading
  double throw_height_min_m = 0.8;  // m above the floor where a throw starts
  double throw_height_max_m = 1.6;
  double stone_speed_min = 5.0;  // m/s (docs/design.md §11)
  double stone_speed_max = 10.0;
  double stone_flight_min_s = 0.45;  // s from the throw to the aim point
  double stone_flight_max_s = 0.75;
  double box_speed_min = 6.0;  // m/s
  double box_speed_max = 9.0;
  double box_flight_min_s = 0.6;  // s; boxes come slower and from further: time to shoot
  double box_flight_max_s = 0.9;
  // the aim point: the chest's centre moved up to aim_lateral_m to either side (across the
  // throw), aim_low_m down or aim_high_m up, uniformly; some throws miss on their own
  double aim_lateral_m = 0.35;
  double aim_low_m = 0.45;
  double aim_high_m = 0.35;
  double object_lifetime_s = 4.0;  // s in play at most
  double floor_rest_s = 0.3;       // s after an object first touches the floor it is parked
  double bullet_speed = 20.0;      // m/s (docs/design.md §11)
  double bullet_lifetime_s = 1.5;  // s
  TriggerOptions trigger;
};

inline GameOptions default_game_options() {
  return {};
}

struct GameScore {
  long spawned = 0;         // objects thrown
  long blocked = 0;         // stones: touched a stick before the body
  long stopped = 0;         // boxes: hit by a bullet, never touched the character
  long dodged = 0;          // touched neither the character nor (stones) a stick
  long hits = 0;            // touched the character (stones: before any stick)
  long falls = 0;           // falls during the round (each reset the character and play went on)
  long shots = 0;           // bullets fired (boxes)
  double seconds = 0.0;     // played, s
  double survival_s = 0.0;  // the longest stretch without a fall, s
};

// An object for viewers (docs/protocol.md, "objects"): its geom's pose and MuJoCo size.
struct GameObjectState {
  ObjectKind kind = ObjectKind::kStone;
  Vec3 position = Vec3::Zero();  // m, world
  Quat orientation = Quat::Identity();
  // MuJoCo geom size: stone, bullet: radius; box, gun: half sizes; stick: radius and half length
  // of a capsule along its local z
  Vec3 size = Vec3::Zero();
};

class Game {
 public:
  // `game` must be the model's (make_game_model) and outlive the game.
  Game(const GameModel& game, const mjModel* model, GameOptions options = default_game_options());

  // One 30 Hz frame: throws and shots, session.tick(input), then what the objects did (and a
  // fall, if the session had one). Always tick the same session.
  void tick(PlaySession& session, const PersonFrame* input,
            const std::function<void()>& mid_frame = {});
  // a key press (the viewer's "fire" control): one bullet from that hand's gun at the next frame
  void fire(Side hand);

  const GameScore& score() const { return score_; }
  // what the score alone would not say: a boxes game in which no gun was ever fired, and why
  // (the input's hands never closed, or it has no hand states and never pointed)
  std::vector<std::string> notes() const;
  GameKind kind() const { return game_.game; }
  const ObjectPool& pool() const { return pool_; }
  // the objects in play and the held ones, for viewers (refills `out`)
  void objects(const Simulation& sim, std::vector<GameObjectState>& out) const;

  // What one physics step's contacts did to the objects in play (Walker's step observer; tick
  // installs it).
  void observe(const Simulation& sim);
  // Throws one object of the game's kind now, aimed at `aim` (world, m) at `speed` with
  // `flight_s` to get there, the character at rest; false if no slot is free. For tests.
  bool throw_at(Simulation& sim, const Vec3& aim, double speed, double flight_s,
                const Vec3& from_direction);
  // Fires `hand`'s gun now (boxes); false in the stones game. For tests.
  bool shoot(Simulation& sim, Side hand);

 private:
  // what happened to one object since its throw
  struct Flight {
    double thrown_s = 0.0;
    bool touched_body = false, touched_held = false, shot = false, on_floor = false;
    bool held_first = false, body_first = false;
    double floor_s = 0.0;
  };
  enum class GeomRole { kNone, kFloor, kCharacter, kHeld };

  double uniform(double lo, double hi);
  void throw_next(Simulation& sim, const Vec3& walk_velocity);
  void launch_towards(Simulation& sim, int slot, const Vec3& target, const Vec3& target_velocity,
                      double speed, double flight_s, const Vec3& from_direction, double height);
  void resolve(int slot);
  void recycle(Simulation& sim);

  const GameModel& game_;
  GameOptions options_;
  ObjectPool pool_;
  ObjectKind thrown_kind_;
  std::mt19937_64 rng_;
  std::vector<Flight> flights_;
  std::vector<GeomRole> geom_role_;
  std::vector<int> held_body_;         // MuJoCo body of each held object (game_.held order)
  std::vector<HandTrigger> triggers_;  // per held object (guns only fire)
  const Walker* observed_ = nullptr;
  double clock_s_ = 0.0;  // game time, s (the simulation's restarts at a reset)
  double next_throw_s_ = 0.0;
  double since_fall_s_ = 0.0;
  long falls_seen_ = 0;
  double last_sim_time_ = 0.0;
  GameScore score_;
};

// The game's score as (name, value) pairs in the order of the JSON result and the viewer state
// (docs/protocol.md, "game"): spawned, blocked or stopped, dodged, hits, falls, shots (boxes),
// seconds, survival_s.
std::vector<std::pair<std::string, double>> score_fields(GameKind game, const GameScore& score);
// The game's objects for the viewer state (StateMessage::objects).
std::vector<StateObject> state_objects(const Game& game, const Simulation& sim);

}  // namespace kw

// The two demo games' worlds (docs/design.md §11; Lee & Kwon 2017 §7): the character's MuJoCo model
// with pools of game objects, and sticks or guns held in its hands.
//
// MuJoCo 2.2.2 cannot add bodies at run time, so every stone, box and bullet a game may ever
// have in play at once is a free body of the generated model, its own kinematic tree. A pooled
// object not in play is *parked*: at its own spot of a parking lot far to the side and high up
// (its place in qpos0, so Simulation::reset parks every object), held there at rest each frame
// (object_pool.h), too far from anything to touch it.
//
// Held objects are jointless child bodies of the forearms (MjcfOptions::body_attachments_xml):
// MuJoCo welds them to the forearm, so their mass and inertia are part of the character's
// dynamics and the controller's torques carry them.
//
// Collision bits (mjcf.h: a contact when (contype1 & conaffinity2) || (contype2 & conaffinity1)):
//   floor        contype 1, conaffinity 3        character  contype 2, conaffinity 1
//   stick, gun   contype 0, conaffinity 4        stone, box contype 5, conaffinity 9
//   bullet       contype 8, conaffinity 1
// so stones and boxes hit the floor, the character, the sticks and guns, and one another;
// bullets hit the floor and the boxes only (never the character or the guns, nor each other);
// sticks and guns touch nothing but the objects.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "character/mjcf.h"

namespace kw {

enum class GameKind { kStones, kBoxes };
// "stones", "boxes"
const char* game_name(GameKind game);
// the inverse of game_name; throws std::invalid_argument for any other name
GameKind parse_game(std::string_view name);

enum class ObjectKind { kStone, kBox, kBullet, kStick, kGun };
// "stone", "box", "bullet", "stick", "gun" (the viewer protocol's words, docs/protocol.md)
const char* object_kind_name(ObjectKind kind);

struct GameModelOptions {
  // game 1: stones, radius 5-30 cm, mass in proportion to volume (docs/design.md §11)
  int stones = 10;                 // in the pool: at most this many in play at once
  double stone_radius_min = 0.05;  // m
  double stone_radius_max = 0.30;  // m
  // kg at the largest radius; 4 kg at 30 cm is 0.0185 kg at 5 cm (a light, foam-like stone)
  double stone_mass_at_max = 4.0;
  // game 2: boxes 1-20 kg, cubes whose size follows from a density
  int boxes = 6;
  double box_mass_min = 1.0;   // kg
  double box_mass_max = 20.0;  // kg
  // kg/m³: a 1 kg box is 19 cm on a side, a 20 kg box 51 cm
  double box_density = 150.0;
  int bullets = 12;
  double bullet_radius = 0.04;  // m
  // kg; at 20 m/s a bullet carries 10 N s, a tenth of a 20 kg box thrown at 5 m/s
  double bullet_mass = 0.5;
  // held objects
  double stick_length = 0.8;   // m (docs/design.md §11)
  double stick_radius = 0.02;  // m
  double stick_mass = 0.1;     // kg (docs/design.md §11)
  // m behind the grip; the rest of the stick points ahead of the fist
  double stick_behind_grip = 0.1;
  double gun_length = 0.22;       // m; the barrel, along the forearm from the grip to the muzzle
  double gun_half_width = 0.025;  // m
  // kg, a light toy gun: the baseline θ walks 10 s with 0.2 kg in each hand but falls within
  // 10 s with 0.3 kg or more (measured, tests/games: AParkedPoolDoesNotChangeTheWalk)
  double gun_mass = 0.2;
  // s; the contact time constant of game objects, stiffer than the character's 0.02 s so that a
  // fast stone or bullet does not sink far into what it hits; solmix weighs it in a pair
  double object_solref_timeconst = 0.005;
  double object_solmix = 10.0;
  // the parking lot: first spot, and the distance between spots along +y, m
  Vec3 parking = Vec3(0.0, 300.0, 100.0);
  double parking_spacing = 1.5;
  // seeds the pool's stone sizes and box masses (spread evenly over their ranges, jittered)
  unsigned seed = 1;
  // room for the objects' contacts in mjData (MjcfOptions::max_contacts, max_constraint_rows)
  int max_contacts = 300;
  int max_constraint_rows = 2000;
};

inline GameModelOptions default_game_model_options() {
  return {};
}

// One pooled object of the model.
struct PoolSlot {
  ObjectKind kind = ObjectKind::kStone;
  std::string name;  // MuJoCo body name; its free joint is name + "_joint", its geom name + "_geom"
  // MuJoCo geom size: a sphere's radius (x), a box's half sizes
  Vec3 size = Vec3::Zero();
  double mass = 0.0;         // kg
  Vec3 park = Vec3::Zero();  // its parking spot (and qpos0), m
};

// A held object, one per hand.
struct HeldObject {
  ObjectKind kind = ObjectKind::kStick;
  Side side = Side::kLeft;
  std::string body;  // MuJoCo body name (a child of the forearm); its geom is body + "_geom"
  // the forearm-frame points: where the hand grips it, and a gun's muzzle (m); a gun fires along
  // the forearm's −z, from the grip towards the muzzle
  Vec3 grip = Vec3::Zero();
  Vec3 muzzle = Vec3::Zero();
};

struct GameModel {
  GameKind game = GameKind::kStones;
  GameModelOptions options;
  std::vector<PoolSlot> slots;
  std::vector<HeldObject> held;
  MjcfOptions mjcf;  // the character's world with the pools and held objects
};

// The world of `game` on top of `base`: pools (stones for kStones; boxes and bullets for kBoxes)
// and a stick (kStones) or gun (kBoxes) in each hand. Throws std::invalid_argument for bad
// options (a negative pool size, an empty range).
GameModel make_game_model(const Skeleton& skeleton, GameKind game,
                          const GameModelOptions& options = default_game_model_options(),
                          const MjcfOptions& base = default_mjcf_options());

}  // namespace kw

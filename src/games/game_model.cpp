#include "games/game_model.h"

#include <cmath>
#include <random>
#include <stdexcept>

#include "character/character.h"
#include "character/mjcf.h"

namespace kw {
namespace {

// a uniform number in [0, 1) from the generator's bits (the same on every platform)
double unit(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

// n values spread evenly over [lo, hi], each jittered within its stratum
std::vector<double> spread(int n, double lo, double hi, std::mt19937_64& rng) {
  std::vector<double> v(n);
  for (int i = 0; i < n; ++i) v[i] = lo + (hi - lo) * (i + unit(rng)) / n;
  return v;
}

const char* kObjectColour[] = {"0.45 0.43 0.40 1", "0.72 0.55 0.32 1", "0.95 0.80 0.15 1",
                               "0.35 0.22 0.12 1", "0.15 0.15 0.17 1"};

std::string colour(ObjectKind k) {
  return kObjectColour[static_cast<int>(k)];
}

// one pooled free body at its parking spot
std::string slot_xml(const PoolSlot& s, const GameModelOptions& o) {
  const bool bullet = s.kind == ObjectKind::kBullet;
  const std::string type = s.kind == ObjectKind::kBox ? "box" : "sphere";
  const std::string size = s.kind == ObjectKind::kBox ? mjcf_vec(s.size) : mjcf_number(s.size.x());
  return "    <body name=\"" + s.name + "\" pos=\"" + mjcf_vec(s.park) + "\">\n" +
         "      <freejoint name=\"" + s.name + "_joint\"/>\n" + "      <geom name=\"" + s.name +
         "_geom\" type=\"" + type + "\" size=\"" + size + "\" mass=\"" + mjcf_number(s.mass) +
         "\" contype=\"" + (bullet ? "8" : "5") + "\" conaffinity=\"" + (bullet ? "1" : "9") +
         "\" solref=\"" + mjcf_number(o.object_solref_timeconst) + " 1\" solmix=\"" +
         mjcf_number(o.object_solmix) + "\" rgba=\"" + colour(s.kind) + "\"/>\n" + "    </body>";
}

}  // namespace

const char* game_name(GameKind g) {
  return g == GameKind::kStones ? "stones" : "boxes";
}

GameKind parse_game(std::string_view name) {
  if (name == "stones") return GameKind::kStones;
  if (name == "boxes") return GameKind::kBoxes;
  throw std::invalid_argument("unknown game '" + std::string(name) + "' (stones or boxes)");
}

const char* object_kind_name(ObjectKind k) {
  switch (k) {
    case ObjectKind::kStone:
      return "stone";
    case ObjectKind::kBox:
      return "box";
    case ObjectKind::kBullet:
      return "bullet";
    case ObjectKind::kStick:
      return "stick";
    case ObjectKind::kGun:
      return "gun";
  }
  return "unknown";
}

GameModel make_game_model(const Skeleton& sk, GameKind game, const GameModelOptions& o,
                          const MjcfOptions& base) {
  if (o.stones < 0 || o.boxes < 0 || o.bullets < 0)
    throw std::invalid_argument("make_game_model: negative pool size");
  if (!(0.0 < o.stone_radius_min && o.stone_radius_min <= o.stone_radius_max) ||
      !(0.0 < o.box_mass_min && o.box_mass_min <= o.box_mass_max) || !(o.box_density > 0.0) ||
      !(o.bullet_radius > 0.0 && o.bullet_mass > 0.0 && o.stone_mass_at_max > 0.0))
    throw std::invalid_argument("make_game_model: bad object sizes or masses");
  GameModel gm;
  gm.game = game;
  gm.options = o;
  gm.mjcf = base;
  gm.mjcf.max_contacts = std::max(base.max_contacts, o.max_contacts);
  gm.mjcf.max_constraint_rows = std::max(base.max_constraint_rows, o.max_constraint_rows);
  std::mt19937_64 rng(o.seed);

  // the pools, each object at its own parking spot
  const auto add = [&](ObjectKind kind, const std::string& name, const Vec3& size, double mass) {
    PoolSlot s;
    s.kind = kind;
    s.name = name;
    s.size = size;
    s.mass = mass;
    s.park = o.parking + static_cast<double>(gm.slots.size()) * o.parking_spacing * kLeft;
    gm.slots.push_back(s);
  };
  if (game == GameKind::kStones) {
    const std::vector<double> radii = spread(o.stones, o.stone_radius_min, o.stone_radius_max, rng);
    for (int i = 0; i < o.stones; ++i) {
      const double r = radii[i];
      add(ObjectKind::kStone, "stone_" + std::to_string(i), Vec3::Constant(r),
          o.stone_mass_at_max * std::pow(r / o.stone_radius_max, 3));
    }
  } else {
    const std::vector<double> masses = spread(o.boxes, o.box_mass_min, o.box_mass_max, rng);
    for (int i = 0; i < o.boxes; ++i) {
      const double half = 0.5 * std::cbrt(masses[i] / o.box_density);
      add(ObjectKind::kBox, "box_" + std::to_string(i), Vec3::Constant(half), masses[i]);
    }
    for (int i = 0; i < o.bullets; ++i)
      add(ObjectKind::kBullet, "bullet_" + std::to_string(i), Vec3::Constant(o.bullet_radius),
          o.bullet_mass);
  }
  for (const PoolSlot& s : gm.slots) gm.mjcf.extra_bodies_xml += slot_xml(s, o) + "\n";

  // a stick or gun welded to each forearm, gripped at the hand (the end of the forearm's capsule)
  for (const Side side : {Side::kLeft, Side::kRight}) {
    const Body& forearm = sk[side == Side::kLeft ? kForearmL : kForearmR];
    HeldObject h;
    h.side = side;
    h.grip = forearm.geom.to;
    const std::string suffix = side == Side::kLeft ? "_l" : "_r";
    std::string geom;
    if (game == GameKind::kStones) {
      // across the fist, pointing forward when the arm hangs (a sword's grip)
      h.kind = ObjectKind::kStick;
      const Vec3 from = h.grip - o.stick_behind_grip * kForward;
      const Vec3 to = from + o.stick_length * kForward;
      h.muzzle = to;
      geom = "type=\"capsule\" fromto=\"" + mjcf_vec(from) + " " + mjcf_vec(to) + "\" size=\"" +
             mjcf_number(o.stick_radius) + "\" mass=\"" + mjcf_number(o.stick_mass) + "\"";
    } else {
      // the barrel along the forearm, from the grip to the muzzle
      h.kind = ObjectKind::kGun;
      h.muzzle = h.grip - o.gun_length * kUp;
      geom = "type=\"box\" pos=\"" + mjcf_vec(0.5 * (h.grip + h.muzzle)) + "\" size=\"" +
             mjcf_vec(Vec3(o.gun_half_width, o.gun_half_width, 0.5 * o.gun_length)) + "\" mass=\"" +
             mjcf_number(o.gun_mass) + "\"";
    }
    h.body = std::string(object_kind_name(h.kind)) + suffix;
    gm.mjcf.body_attachments_xml.emplace_back(
        forearm.name, "        <body name=\"" + h.body + "\">\n          <geom name=\"" + h.body +
                          "_geom\" " + geom + " contype=\"0\" conaffinity=\"4\" rgba=\"" +
                          colour(h.kind) + "\"/>\n        </body>");
    gm.held.push_back(h);
  }
  return gm;
}

}  // namespace kw

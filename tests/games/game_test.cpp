#include "games/game.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <memory>

#include "character/character.h"
#include "character/mjcf.h"
#include "games/game_player.h"
#include "motion/retarget.h"
#include "params/theta_file.h"
#include "sim/mujoco_model.h"
#include "support/test_data.h"

namespace kw {
namespace {

struct World {
  Skeleton sk = make_character();
  // the games play the shipped default: its base walk, θ and controller block
  std::shared_ptr<const ReferenceMotion> walk = std::make_shared<const ReferenceMotion>(
      sk, load_motion_bvh(sk, test::project_data("base_walk.bvh")));
  ThetaFile shipped = read_theta_file(test::project_data("theta/default.json"));
  PlayOptions options() const {
    PlayOptions o;
    apply_controller_block(shipped.controller, o.rollout);
    return o;
  }
};

World& world() {
  static World w;
  return w;
}

// one game's model, session and rules
struct Play {
  GameModel gm;
  ModelPtr model;
  std::unique_ptr<PlaySession> session;
  std::unique_ptr<Game> game;

  Play(GameKind kind, GameModelOptions gmo = {}, GameOptions go = {}) {
    gm = make_game_model(world().sk, kind, gmo);
    std::string warning;
    model = load_model(make_mjcf(world().sk, gm.mjcf), &warning);
    EXPECT_EQ(warning, "");
    session = std::make_unique<PlaySession>(world().sk, model.get(), world().walk,
                                            ThetaSource(world().shipped.theta), world().options());
    game = std::make_unique<Game>(gm, model.get(), go);
  }
  Simulation& sim() { return session->walker().simulation(); }
  void tick(const PersonFrame* f = nullptr) { game->tick(*session, f); }
};

GameOptions no_throws() {
  GameOptions o;
  o.first_throw_s = 1e9;
  return o;
}

Vec3 body_point(const Simulation& sim, const char* body, const Vec3& local) {
  const int b = mj_name2id(sim.model(), mjOBJ_BODY, body);
  return sim.model_body_position(b) + sim.model_body_rotation(b) * local;
}

// a stone of radius 12 cm thrown from the character's left across the middle of its left stick,
// aimed halfway to its midline: the stick crosses its path (unless `stick_length` is tiny)
struct StoneAtHipResult {
  GameScore score;
  double lateral_speed_before = 0.0, lateral_speed_after = 0.0;  // m/s towards the character
};

StoneAtHipResult throw_stone_at_hip(double stick_length) {
  GameModelOptions gmo;
  gmo.stones = 1;
  gmo.stone_radius_min = gmo.stone_radius_max = 0.12;
  gmo.stick_length = stick_length;
  gmo.stick_behind_grip = std::min(0.1, stick_length / 2);
  Play p(GameKind::kStones, gmo, no_throws());
  for (int k = 0; k < 45; ++k) p.tick();
  const Simulation& sim = p.sim();
  const double flight = 0.15;
  const Vec3 v = horizontal(sim.root_linear_velocity());
  // the left stick's middle (the base walk swings the forearms forward, so it points up and
  // ahead), and beyond it halfway to the body's midline
  const Vec3 grip = p.gm.held[0].grip;
  const Vec3 middle = body_point(sim, "stick_l", grip + 0.3 * kForward);
  const Vec3 pelvis = sim.root_position();
  Vec3 aim = middle + flight * v;
  aim.y() = 0.5 * (middle.y() + pelvis.y());
  EXPECT_TRUE(p.game->throw_at(p.sim(), aim, 6.0, flight, kLeft));
  StoneAtHipResult r;
  r.lateral_speed_before = -p.game->pool().velocity(sim, 0).y();
  for (int k = 0; k < 8; ++k) p.tick();
  r.lateral_speed_after = -p.game->pool().velocity(sim, 0).y();
  for (int k = 0; k < 150 && p.game->pool().in_play(0); ++k) p.tick();
  EXPECT_FALSE(p.game->pool().in_play(0));
  r.score = p.game->score();
  return r;
}

TEST(Game, StoneAimedAtAStickIsDeflectedAndDoesNotReachTheBody) {
  const StoneAtHipResult blocked = throw_stone_at_hip(0.8);
  std::printf("stone towards the body at %.2f m/s, after the stick %.2f m/s\n",
              blocked.lateral_speed_before, blocked.lateral_speed_after);
  EXPECT_EQ(blocked.score.spawned, 1);
  EXPECT_EQ(blocked.score.blocked, 1);
  EXPECT_EQ(blocked.score.hits, 0);
  // the stick turned it back or stopped it
  EXPECT_GT(blocked.lateral_speed_before, 5.0);
  EXPECT_LT(blocked.lateral_speed_after, 0.5 * blocked.lateral_speed_before);
  // the same throw with (almost) no stick goes on unblocked
  const StoneAtHipResult unblocked = throw_stone_at_hip(0.02);
  EXPECT_EQ(unblocked.score.blocked, 0);
  EXPECT_GT(unblocked.lateral_speed_after, 0.8 * unblocked.lateral_speed_before);
}

// the character's whole-body CM displacement along +x over `frames` after a big stone thrown
// from ahead at its chest (or no throw)
double chest_throw_displacement(bool throw_stone, double* impulse = nullptr) {
  GameModelOptions gmo;
  gmo.stones = 1;
  gmo.stone_radius_min = gmo.stone_radius_max = 0.3;  // 4 kg
  Play p(GameKind::kStones, gmo, no_throws());
  for (int k = 0; k < 45; ++k) p.tick();
  const Simulation& sim = p.sim();
  const double flight = 0.2;
  const Vec3 v = horizontal(sim.root_linear_velocity());
  const int chest = sim.body_map().geom[kChest];
  const Vec3 aim = sim.geom_position(chest) + flight * v;
  const double x0 = sim.center_of_mass().x();
  Vec3 v_before = Vec3::Zero();
  if (throw_stone) {
    EXPECT_TRUE(p.game->throw_at(p.sim(), aim, 8.0, flight, kForward));
    v_before = p.game->pool().velocity(sim, 0);
  }
  for (int k = 0; k < 6; ++k) p.tick();  // 0.2 s of flight, then 0.1 s of contact
  if (impulse && throw_stone) {
    // the stone's momentum lost along −x (gravity acts along z only)
    const Vec3 v_after = p.game->pool().velocity(sim, 0);
    *impulse = 4.0 * (v_after.x() - v_before.x());
  }
  return sim.center_of_mass().x() - x0;
}

TEST(Game, StoneAimedAtTheTrunkPushesTheCharacter) {
  double impulse = 0.0;
  const double pushed = chest_throw_displacement(true, &impulse);
  const double free = chest_throw_displacement(false);
  std::printf("stone impulse on the character %.2f N s, CM %.4f m behind\n", impulse,
              free - pushed);
  // the 4 kg stone at 8 m/s gives most of its 32 N s to the character
  EXPECT_GT(impulse, 10.0);
  // and the character's CM is pushed back against its walk
  EXPECT_GT(free - pushed, 0.005);
}

// the boxes player with open hands (no shots of its own), ticked to `seconds`
std::vector<PersonFrame> open_hand_player(double seconds) {
  std::vector<PersonFrame> frames = game_player_frames(world().sk, GameKind::kBoxes, seconds);
  for (PersonFrame& f : frames) f.hand_left = f.hand_right = HandState::kOpen;
  return frames;
}

// a box at rest 1 m ahead of the right gun's muzzle; with `shoot` the gun fires at it
Vec3 box_velocity_change(bool shoot, Vec3* direction) {
  GameModelOptions gmo;
  gmo.boxes = 1;
  gmo.box_mass_min = gmo.box_mass_max = 5.0;
  Play p(GameKind::kBoxes, gmo, no_throws());
  const std::vector<PersonFrame> frames = open_hand_player(4.0);
  for (int k = 0; k < 105; ++k) p.tick(&frames[k]);
  Simulation& sim = p.sim();
  const HeldObject& gun = p.gm.held[1];
  EXPECT_EQ(gun.side, Side::kRight);
  const Vec3 muzzle = body_point(sim, "gun_r", gun.muzzle);
  const Vec3 dir = (muzzle - body_point(sim, "gun_r", gun.grip)).normalized();
  *direction = dir;
  int box = -1;
  for (int i = 0; i < p.game->pool().size(); ++i)
    if (p.game->pool().slot(i).kind == ObjectKind::kBox) box = i;
  const_cast<ObjectPool&>(p.game->pool())
      .launch(sim, box, muzzle + 1.0 * dir, Quat::Identity(), Vec3::Zero());
  const Vec3 v0 = p.game->pool().velocity(sim, box);
  if (shoot) EXPECT_TRUE(p.game->shoot(sim, Side::kRight));
  for (int k = 105; k < 108; ++k) p.tick(&frames[k]);  // 0.1 s: the bullet needs 0.05 s
  EXPECT_EQ(p.game->score().shots, shoot ? 1 : 0);
  return p.game->pool().velocity(sim, box) - v0;
}

TEST(Game, ABulletChangesABoxsVelocityAlongItsPath) {
  Vec3 dir;
  const Vec3 shot = box_velocity_change(true, &dir);
  const Vec3 still = box_velocity_change(false, &dir);
  std::printf("box Δv along the bullet %.3f m/s (unshot %.3f)\n", shot.dot(dir), still.dot(dir));
  // the gun points ahead (the player points forward), and a 0.5 kg bullet at 20 m/s moves a
  // 5 kg box by up to 1.8 m/s
  EXPECT_GT(dir.x(), 0.7);
  EXPECT_GT(shot.dot(dir), 0.5);
  EXPECT_LT(std::abs(horizontal(still).norm()), 0.05);
}

// a boxes game whose player never closes a hand says so in its notes, not by a silent zero
TEST(Game, ABoxesGameWithoutAShotSaysWhy) {
  Play p(GameKind::kBoxes);
  const std::vector<PersonFrame> frames = open_hand_player(4.0);
  for (const PersonFrame& f : frames) p.tick(&f);
  ASSERT_GT(p.game->score().spawned, 0);
  ASSERT_EQ(p.game->notes().size(), 1u);
  EXPECT_THAT(p.game->notes()[0], ::testing::HasSubstr("never closed"));
  EXPECT_TRUE(p.game->shoot(p.sim(), Side::kRight));
  EXPECT_TRUE(p.game->notes().empty());
}

TEST(HandTrigger, FiresOncePerClosing) {
  HandTrigger t(Side::kRight);
  PersonFrame f;
  const HandState seq[] = {HandState::kOpen,    HandState::kClosed,     HandState::kClosed,
                           HandState::kClosed,  HandState::kOpen,       HandState::kClosed,
                           HandState::kUnknown, HandState::kNotTracked, HandState::kClosed,
                           HandState::kLasso,   HandState::kClosed};
  std::vector<int> fired;
  for (int i = 0; i < static_cast<int>(std::size(seq)); ++i) {
    f.hand_right = seq[i];
    f.hand_left = HandState::kClosed;  // the other hand does not matter
    if (t.update(&f)) fired.push_back(i);
    if (i == 2) EXPECT_FALSE(t.update(nullptr));  // a missing frame keeps the state
  }
  EXPECT_EQ(fired, (std::vector<int>{1, 5, 10}));
  t.fire();
  EXPECT_TRUE(t.update(&f));  // a key, though the hand stays closed
  EXPECT_FALSE(t.update(&f));
}

TEST(HandTrigger, PointingGestureWithoutHandStates) {
  // the boxes player points both arms forward from 1.5 s; no hand states at all
  std::vector<PersonFrame> frames = game_player_frames(world().sk, GameKind::kBoxes, 4.0);
  HandTrigger t(Side::kRight);
  int shots = 0;
  for (PersonFrame& f : frames) {
    f.hand_left = f.hand_right = HandState::kUnknown;
    shots += t.update(&f);
  }
  EXPECT_EQ(shots, 1);  // one pointing, one shot
  EXPECT_FALSE(t.uses_hand_state());
}

TEST(Game, AClosedHandFiresExactlyOneBulletPerClosing) {
  Play p(GameKind::kBoxes, {}, no_throws());
  std::vector<PersonFrame> frames = open_hand_player(6.0);
  // the right hand closes three times, for 6 frames each; the left stays open
  int closings = 0;
  for (size_t k = 90; k + 6 < frames.size() && closings < 3; k += 30, ++closings)
    for (size_t j = k; j < k + 6; ++j) frames[j].hand_right = HandState::kClosed;
  for (const PersonFrame& f : frames) p.tick(&f);
  EXPECT_EQ(closings, 3);
  EXPECT_EQ(p.game->score().shots, 3);
  // a key fires too
  p.game->fire(Side::kLeft);
  p.tick(&frames.back());
  EXPECT_EQ(p.game->score().shots, 4);
}

TEST(Game, PoolsRecycleWithoutGrowthOverALongRun) {
  for (GameKind kind : {GameKind::kStones, GameKind::kBoxes}) {
    Play p(kind);
    const int pool = p.game->pool().size();
    const int nbody = p.model->nbody;
    const std::vector<PersonFrame> frames = game_player_frames(world().sk, kind, 60.0);
    int most_in_play = 0;
    for (const PersonFrame& f : frames) {
      p.tick(&f);
      int in_play = 0;
      for (int i = 0; i < pool; ++i) in_play += p.game->pool().in_play(i);
      most_in_play = std::max(most_in_play, in_play);
    }
    const GameScore& s = p.game->score();
    std::printf(
        "%s 60 s: spawned %ld, blocked %ld, stopped %ld, dodged %ld, hits %ld, falls %ld, "
        "shots %ld, most in play %d of %d\n",
        game_name(kind), s.spawned, s.blocked, s.stopped, s.dodged, s.hits, s.falls, s.shots,
        most_in_play, pool);
    EXPECT_EQ(p.game->pool().size(), pool);
    EXPECT_EQ(p.model->nbody, nbody);
    // every slot reused several times
    const int thrown_pool = kind == GameKind::kStones ? p.gm.options.stones : p.gm.options.boxes;
    EXPECT_GT(s.spawned, 2 * thrown_pool);
    EXPECT_LE(most_in_play, pool);
    // every throw ended in exactly one outcome, or is still in play
    const ObjectKind thrown = kind == GameKind::kStones ? ObjectKind::kStone : ObjectKind::kBox;
    EXPECT_EQ(s.spawned,
              s.blocked + s.stopped + s.dodged + s.hits + p.game->pool().count_in_play(thrown));
    if (kind == GameKind::kBoxes) EXPECT_GT(s.shots, 50);
  }
}

TEST(Game, TheSameSeedGivesTheSameScore) {
  const auto run = [](unsigned seed, std::vector<double>* qpos) {
    GameOptions go;
    go.seed = seed;
    Play p(GameKind::kBoxes, {}, go);
    const std::vector<PersonFrame> frames = game_player_frames(world().sk, GameKind::kBoxes, 12.0);
    for (const PersonFrame& f : frames) p.tick(&f);
    const Eigen::VectorXd q = p.sim().qpos();
    qpos->assign(q.data(), q.data() + q.size());
    return score_fields(GameKind::kBoxes, p.game->score());
  };
  std::vector<double> a, b, c;
  EXPECT_EQ(run(3, &a), run(3, &b));
  EXPECT_EQ(a, b);  // bit for bit
  run(4, &c);
  EXPECT_NE(a, c);
}

TEST(GameModel, HeldObjectsAddTheirMassToTheForearms) {
  const Skeleton& sk = world().sk;
  const GameModel stones = make_game_model(sk, GameKind::kStones);
  const GameModel boxes = make_game_model(sk, GameKind::kBoxes);
  ModelPtr base = load_model(make_mjcf(sk));
  ModelPtr ms = load_model(make_mjcf(sk, stones.mjcf));
  ModelPtr mb = load_model(make_mjcf(sk, boxes.mjcf));
  const int pelvis = mj_name2id(ms.get(), mjOBJ_BODY, "pelvis");
  // the character's tree: the skeleton's mass plus two sticks (0.1 kg) or guns (0.2 kg)
  EXPECT_NEAR(ms->body_subtreemass[pelvis] - base->body_subtreemass[0], 0.2, 1e-9);
  EXPECT_NEAR(
      mb->body_subtreemass[mj_name2id(mb.get(), mjOBJ_BODY, "pelvis")] - base->body_subtreemass[0],
      0.4, 1e-9);
  // stones 5-30 cm, mass in proportion to volume
  for (const PoolSlot& s : stones.slots) {
    EXPECT_GE(s.size.x(), 0.05);
    EXPECT_LE(s.size.x(), 0.30);
    EXPECT_NEAR(s.mass / std::pow(s.size.x(), 3), 4.0 / std::pow(0.3, 3), 1e-9);
  }
  for (const PoolSlot& s : boxes.slots)
    if (s.kind == ObjectKind::kBox) {
      EXPECT_GE(s.mass, 1.0);
      EXPECT_LE(s.mass, 20.0);
    }
  EXPECT_THROW(parse_game("golf"), std::invalid_argument);
}

// the walk with a full parked pool against the same model without one
TEST(GameModel, AParkedPoolDoesNotChangeTheWalk) {
  for (GameKind kind : {GameKind::kStones, GameKind::kBoxes}) {
    GameModelOptions empty;
    if (const char* g = std::getenv("KW_GUN_MASS")) empty.gun_mass = std::atof(g);
    empty.stones = empty.boxes = empty.bullets = 0;
    const GameModel without = make_game_model(world().sk, kind, empty);
    GameModelOptions full;
    full.gun_mass = empty.gun_mass;
    const GameModel with = make_game_model(world().sk, kind, full);
    ModelPtr m0 = load_model(make_mjcf(world().sk, without.mjcf));
    ModelPtr m1 = load_model(make_mjcf(world().sk, with.mjcf));
    // the shipped default on its base walk: a walk that walks the 10 s
    const ThetaFile shipped = read_theta_file(test::project_data("theta/default.json"));
    RolloutOptions o;
    apply_controller_block(shipped.controller, o);
    const auto base = std::make_shared<const ReferenceMotion>(
        world().sk, load_motion_bvh(world().sk, test::project_data("base_walk.bvh")));
    Walker w0(world().sk, m0.get(), base, o), w1(world().sk, m1.get(), base, o);
    ObjectPool pool(m1.get(), with);
    bool fell0 = false, fell1 = false;
    for (int k = 0; k < 300; ++k) {
      pool.hold_parked(w1.simulation());
      fell0 |= w0.step(shipped.theta).fell;
      fell1 |= w1.step(shipped.theta).fell;
    }
    const double diff = (w0.simulation().root_position() - w1.simulation().root_position()).norm();
    std::printf(
        "%s: 10 s walk, pelvis %.3e m apart with and without the parked pool (falls %d %d)\n",
        game_name(kind), diff, fell0, fell1);
    EXPECT_FALSE(fell0);
    EXPECT_FALSE(fell1);
    EXPECT_LT(diff, 1e-6);
  }
}

}  // namespace
}  // namespace kw

#include "games/game_world.h"

#include <gtest/gtest.h>

#include "games/game_player.h"
#include "live/play_loop.h"
#include "support/play_character.h"

namespace kw {
namespace {

using test::play_character;

TEST(GameWorld, NoneIsThePlainPlayWorld) {
  const test::PlayCharacter& s = play_character();
  const auto w = make_game_world(s.sk, s.walk, ThetaSource(), "none", 1);
  EXPECT_EQ(w->rules, nullptr);
  EXPECT_EQ(game_of(*w), nullptr);
  const auto plain = make_play_world(s.sk, s.walk, ThetaSource());
  EXPECT_EQ(w->model->nbody, plain->model->nbody);
  EXPECT_THROW(make_game_world(s.sk, s.walk, ThetaSource(), "darts", 1), std::invalid_argument);
  EXPECT_EQ(game_choices(), (std::vector<std::string>{"none", "stones", "boxes"}));
}

TEST(GameWorld, AGameAddsItsObjectsAndRules) {
  const test::PlayCharacter& s = play_character();
  const auto w = make_game_world(s.sk, s.walk, ThetaSource(), "boxes", 3);
  ASSERT_NE(w->rules, nullptr);
  ASSERT_NE(game_of(*w), nullptr);
  EXPECT_EQ(w->rules->name(), "boxes");
  EXPECT_EQ(game_of(*w)->kind(), GameKind::kBoxes);
  EXPECT_GT(w->model->nbody, make_play_world(s.sk, s.walk, ThetaSource())->model->nbody);
  // the score as the viewer and the result show it; the two guns held from the start
  EXPECT_EQ(w->rules->score().front().first, "spawned");
  EXPECT_EQ(w->rules->objects(w->session->walker().simulation()).size(), 2u);
}

// the game through the play loop, as ./kw play --game runs it: the scripted player's frames, the
// throws on their schedule (the first at 2.5 s)
TEST(GameWorld, AGamePlaysThroughThePlayLoop) {
  const test::PlayCharacter& s = play_character();
  class Frames : public PoseSource {
   public:
    explicit Frames(std::vector<PersonFrame> f) : frames_(std::move(f)) {}
    const PersonFrame* next() override { return k_ < frames_.size() ? &frames_[k_++] : nullptr; }
    bool ended() const override { return k_ >= frames_.size(); }
    std::string name() const override { return "player"; }

   private:
    std::vector<PersonFrame> frames_;
    size_t k_ = 0;
  };
  PlayLoopOptions o;
  o.pace.paced = false;
  const auto make_world = [&](const std::string& game) {
    return make_game_world(s.sk, s.walk, ThetaSource(), game, 1);
  };
  PlayLoop loop(s.sk, make_world, "stones",
                std::make_unique<Frames>(game_player_frames(s.sk, GameKind::kStones, 4.0)), nullptr,
                o);
  loop.run();
  const GameScore& score = game_of(loop.world())->score();
  EXPECT_GE(score.spawned, 1);
  EXPECT_NEAR(score.seconds, loop.stats().ticks / kPoseRateHz, 1e-9);
}

// kw render --game's picture: the scripted player through the game, the frame with the most
// objects near the walker (a stone is thrown at 2.5 s, so by 4 s one is in play near it)
TEST(GameWorld, PlayToBusiestFramePicksAFrameWithObjectsNear) {
  const test::PlayCharacter& s = play_character();
  const auto w = make_game_world(s.sk, s.walk, ThetaSource(), "stones", 1);
  const BusiestFrame best =
      play_to_busiest_frame(*w, game_player_frames(s.sk, GameKind::kStones, 4.0));
  EXPECT_EQ(static_cast<int>(best.qpos.size()), w->model->nq);
  EXPECT_GE(best.objects_near, 1);
  // nothing near when the radius is zero: the last frame, none near
  const auto again = make_game_world(s.sk, s.walk, ThetaSource(), "stones", 1);
  EXPECT_EQ(play_to_busiest_frame(*again, game_player_frames(s.sk, GameKind::kStones, 1.0), 0.0)
                .objects_near,
            0);
}

}  // namespace
}  // namespace kw

// A play world with a game (docs/design.md §11): the plain play world (live/play_world.h) with
// the game's pools and held objects added to the model and its rules attached. `kw play`
// (--game, the viewer's game chooser) and `kw render --game` build it the same way.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "games/game.h"
#include "games/game_model.h"
#include "live/play_world.h"

namespace kw {

// A game as the play loop's rules: the game's model description and its rules, together.
class GameRules : public PlayRules {
 public:
  GameRules(std::unique_ptr<GameModel> game_model, const mjModel* model, GameOptions options);

  void tick(PlaySession& session, const PersonFrame* input,
            const std::function<void()>& mid_frame) override {
    game_.tick(session, input, mid_frame);
  }
  void fire(Side hand) override { game_.fire(hand); }
  std::string name() const override { return game_name(game_.kind()); }
  std::vector<std::pair<std::string, double>> score() const override {
    return score_fields(game_.kind(), game_.score());
  }
  std::vector<StateObject> objects(const Simulation& sim) const override {
    return state_objects(game_, sim);
  }
  std::vector<std::string> notes() const override { return game_.notes(); }

  Game& game() { return game_; }
  const Game& game() const { return game_; }

 private:
  std::unique_ptr<GameModel> game_model_;
  Game game_;
};

// the games the viewer's chooser offers, "none" (no game) first
std::vector<std::string> game_choices();

// `game`: "none" (the plain play world) or a game's name (std::invalid_argument otherwise);
// `seed` places the pools' throws and the game's schedule.
std::unique_ptr<PlayWorld> make_game_world(const Skeleton& skeleton,
                                           std::shared_ptr<const ReferenceMotion> walk,
                                           const ThetaSource& theta, const std::string& game,
                                           unsigned seed, const PlayOptions& options = {});

// the game of a world make_game_world built; null without one
const Game* game_of(const PlayWorld& world);

// The frame of a played game with the most objects in play near the walker: its qpos and how many
// were within the radius.
struct BusiestFrame {
  std::vector<double> qpos;
  int objects_near = -1;
};

// `frames` (the scripted player's, games/game_player.h) through the game of `world`, one tick
// each; the frame with the most thrown objects (and bullets) within `radius_m` of the pelvis, the
// last such one. `world` must have a game (make_game_world with one).
BusiestFrame play_to_busiest_frame(PlayWorld& world, const std::vector<PersonFrame>& frames,
                                   double radius_m = 2.5);

}  // namespace kw

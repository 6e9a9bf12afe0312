// Everything a play needs for one game (or none): the model with the game's pools, the live
// session on it and the game's rules. `kw play` (--game, the viewer's game chooser) and
// `kw render --game` build it the same way.
#pragma once

#include <memory>
#include <string>

#include "games/game.h"
#include "games/game_model.h"
#include "live/play_session.h"
#include "sim/mujoco_model.h"

namespace kw {

struct GameWorld {
  std::unique_ptr<GameModel> game_model;  // null without a game
  ModelPtr model;
  std::unique_ptr<PlaySession> session;
  std::unique_ptr<Game> game;  // null without a game
};

// `game`: "none", "stones" or "boxes" (std::invalid_argument otherwise); `seed` places the
// pools' throws and the game's schedule.
GameWorld make_game_world(const Skeleton& skeleton, std::shared_ptr<const ReferenceMotion> walk,
                          const ThetaSource& theta, const std::string& game, unsigned seed,
                          const PlayOptions& options = {});

}  // namespace kw

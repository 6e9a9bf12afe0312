#include "games/game_world.h"

#include "character/mjcf.h"

namespace kw {

GameWorld make_game_world(const Skeleton& skeleton, std::shared_ptr<const ReferenceMotion> walk,
                          const ThetaSource& theta, const std::string& game, unsigned seed,
                          const PlayOptions& options) {
  GameWorld w;
  if (game == "none") {
    w.model = load_model(make_mjcf(skeleton));
  } else {
    GameModelOptions gmo;
    gmo.seed = seed;
    w.game_model = std::make_unique<GameModel>(make_game_model(skeleton, parse_game(game), gmo));
    w.model = load_model(make_mjcf(skeleton, w.game_model->mjcf));
  }
  w.session =
      std::make_unique<PlaySession>(skeleton, w.model.get(), std::move(walk), theta, options);
  if (w.game_model) {
    GameOptions go;
    go.seed = seed;
    w.game = std::make_unique<Game>(*w.game_model, w.model.get(), go);
  }
  return w;
}

}  // namespace kw

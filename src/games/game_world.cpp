#include "games/game_world.h"

#include <utility>

namespace kw {

GameRules::GameRules(std::unique_ptr<GameModel> game_model, const mjModel* model,
                     GameOptions options)
    : game_model_(std::move(game_model)), game_(*game_model_, model, options) {}

std::vector<std::string> game_choices() {
  return {"none", game_name(GameKind::kStones), game_name(GameKind::kBoxes)};
}

std::unique_ptr<PlayWorld> make_game_world(const Skeleton& skeleton,
                                           std::shared_ptr<const ReferenceMotion> walk,
                                           const ThetaSource& theta, const std::string& game,
                                           unsigned seed, const PlayOptions& options) {
  if (game == "none") return make_play_world(skeleton, std::move(walk), theta, options);
  GameModelOptions gmo;
  gmo.seed = seed;
  auto game_model = std::make_unique<GameModel>(make_game_model(skeleton, parse_game(game), gmo));
  std::unique_ptr<PlayWorld> w =
      make_play_world(skeleton, std::move(walk), theta, options, game_model->mjcf);
  GameOptions go;
  go.seed = seed;
  w->rules = std::make_unique<GameRules>(std::move(game_model), w->model.get(), go);
  return w;
}

const Game* game_of(const PlayWorld& world) {
  const auto* rules = dynamic_cast<const GameRules*>(world.rules.get());
  return rules ? &rules->game() : nullptr;
}

BusiestFrame play_to_busiest_frame(PlayWorld& world, const std::vector<PersonFrame>& frames,
                                   double radius_m) {
  PlaySession& session = *world.session;
  const Game& game = *game_of(world);
  const int nq = world.model->nq;
  BusiestFrame best;
  for (const PersonFrame& f : frames) {
    world.rules->tick(session, &f, {});
    const Simulation& sim = session.walker().simulation();
    int near = 0;
    for (int i = 0; i < game.pool().size(); ++i)
      if (game.pool().in_play(i) &&
          (game.pool().position(sim, i) - sim.root_position()).norm() < radius_m)
        ++near;
    if (near >= best.objects_near) {
      best.objects_near = near;
      best.qpos.assign(sim.qpos().data(), sim.qpos().data() + nq);
    }
  }
  return best;
}

}  // namespace kw

#include "live/play_world.h"

namespace kw {

std::unique_ptr<PlayWorld> make_play_world(const Skeleton& skeleton,
                                           std::shared_ptr<const ReferenceMotion> walk,
                                           const ThetaSource& theta, const PlayOptions& options,
                                           const MjcfOptions& mjcf) {
  auto w = std::make_unique<PlayWorld>();
  w->model = load_model(make_mjcf(skeleton, mjcf));
  w->session =
      std::make_unique<PlaySession>(skeleton, w->model.get(), std::move(walk), theta, options);
  return w;
}

}  // namespace kw

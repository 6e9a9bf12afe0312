#include "optimize/grid_world.h"

#include "character/mjcf.h"
#include "params/table_base_walk.h"

namespace kw {

GridWorld make_grid_world(const Skeleton& skeleton, Motion base_walk,
                          const std::string& base_walk_name, double half_seconds,
                          const ControllerBlock& controller) {
  GridWorld g;
  apply_controller_block(controller, g.problem.objective.rollout);
  g.problem.skeleton = skeleton;
  std::string warning;
  g.problem.model = load_model(make_mjcf(g.problem.skeleton), &warning);
  g.problem.base_walk = std::move(base_walk);
  g.problem.objective.half_seconds = half_seconds;
  g.identity = make_table_identity(skeleton, base_walk_name, motion_bytes(g.problem.base_walk));
  return g;
}

}  // namespace kw

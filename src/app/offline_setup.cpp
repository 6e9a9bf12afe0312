#include "app/offline_setup.h"

#include <memory>

#include "app/cli_util.h"
#include "character/character.h"

namespace kw::app {

SuiteWorld make_suite_world(WalkSetup& w, const WalkArgs& a) {
  SuiteWorld world;
  world.skeleton = w.skeleton;
  world.world = w.world;
  world.model = std::move(w.model);
  world.reference = w.reference;
  world.p = w.p;
  world.mirror = a.mirror;
  world.theta = w.theta;
  world.rollout = w.rollout;
  if (!a.params.empty() && !a.zero_feedback)
    world.table =
        std::make_shared<const ParamTable>(read_param_table_for(a.params, world.skeleton));
  // the suite's modulated references come from the walk the table was optimised on
  world.base_walk = world.table ? load_base_walk_for(world.skeleton, *world.table, a.reference)
                                : load_base_walk(world.skeleton, a.reference);
  return world;
}

GridWorld make_grid_world(const std::string& reference, double half_seconds,
                          const ControllerBlock& controller) {
  const Skeleton skeleton = make_character();
  return kw::make_grid_world(skeleton, load_base_walk(skeleton, reference),
                             reference.empty() ? "data/base_walk.bvh" : reference, half_seconds,
                             controller);
}

GridWorld make_table_grid_world(const ParamTable& table, const std::string& reference,
                                double half_seconds, const ControllerBlock& controller) {
  if (!reference.empty()) return make_grid_world(reference, half_seconds, controller);
  const Skeleton skeleton = make_character();
  return kw::make_grid_world(skeleton, load_base_walk_for(skeleton, table),
                             table.identity.base_walk, half_seconds, controller);
}

}  // namespace kw::app

// Tests for the grid world (optimize/grid_world.h): the base walk's hash is the one the shipped
// tables record, and the controller block reaches the objective's rollout.
#include "optimize/grid_world.h"

#include <gtest/gtest.h>

#include "character/character.h"
#include "motion/retarget.h"
#include "params/param_table.h"

namespace kw {
namespace {

TEST(GridWorld, HashesTheShippedBaseWalkAsTheShippedTablesRecord) {
  const Skeleton skeleton = make_character();
  const std::string data = KW_DATA_DIR;
  const GridWorld g = make_grid_world(
      skeleton, load_motion_bvh(skeleton, data + "/base_walk_surging.bvh"),
      "data/base_walk_surging.bvh", 1.0, ControllerBlock{.kt = 400.0, .heading_gain = 0.1});
  const ParamTable table = read_param_table(data + "/params/paper_grid_robust.json");
  EXPECT_EQ(g.identity, table.identity);
  EXPECT_EQ(g.problem.objective.half_seconds, 1.0);
  EXPECT_EQ(g.problem.objective.rollout.gains.kt, 400.0);
  EXPECT_EQ(g.problem.objective.rollout.controller.heading_gain, 0.1);
  ASSERT_TRUE(g.problem.model != nullptr);
}

}  // namespace
}  // namespace kw

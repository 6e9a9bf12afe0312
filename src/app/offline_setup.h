// What the offline commands (tune, robustness, optimize, refine, compare) build from the walk
// options beyond app/walk_setup.h: the robustness suite's world and the grid optimisation's. Only
// kinectwalker-offline links it, with the optimiser (kw_optimize) and the suite (kw_robustness).
#pragma once

#include <string>

#include "app/walk_setup.h"
#include "optimize/grid_world.h"
#include "params/controller_block.h"
#include "robustness/case_runner.h"

namespace kw::app {

// The robustness suite's world for the walk and controller of `args` (its model moves out of
// `w`); with --params, the table's blend at each case's P, unless --zero-feedback.
SuiteWorld make_suite_world(WalkSetup& w, const WalkArgs& args);

// The grid world (optimize/grid_world.h) of the base walk at `reference` (empty: the shipped
// one, named data/base_walk.bvh in the table).
GridWorld make_grid_world(const std::string& reference, double half_seconds,
                          const ControllerBlock& controller = {});
// The grid world of the walk `table` was optimised on: `reference` if given, else the table's own
// base walk (params/table_base_walk.h), named as its identity names it.
GridWorld make_table_grid_world(const ParamTable& table, const std::string& reference,
                                double half_seconds, const ControllerBlock& controller = {});

}  // namespace kw::app

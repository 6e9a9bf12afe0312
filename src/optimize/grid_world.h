// What the grid optimisation (kw optimize, kw refine) and the comparison (kw compare) simulate:
// character, model, base walk and objective under a controller, and the identity the parameter
// table records (params/param_table.h, TableIdentity).
#pragma once

#include <string>

#include "optimize/generation_evaluator.h"
#include "params/controller_block.h"
#include "params/param_table.h"

namespace kw {

struct GridWorld {
  ObjectiveProblem problem;
  TableIdentity identity;
};

// The world of `base_walk` (named `base_walk_name` in the table) for `skeleton`: 2 × half_seconds
// evaluations under `controller`, the base walk hashed into the identity.
GridWorld make_grid_world(const Skeleton& skeleton, Motion base_walk,
                          const std::string& base_walk_name, double half_seconds,
                          const ControllerBlock& controller = {});

}  // namespace kw

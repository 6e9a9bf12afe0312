// The run-time blend θ(P) (Lee & Kwon 2017 §6; docs/design.md §9): the θ* of the k2 = 4 nearest
// successful table points, weighted by inverse distance (Shepard), so θ varies continuously with
// the person's pose and equals θ* at a grid point.
#pragma once

#include "params/param_table.h"

namespace kw {

struct IdwOptions {
  int neighbours = 4;  // k2: how many nearest successful points are blended (paper §6: 4)
  double power = 2.0;  // weight = 1 / distance^power (Shepard's usual choice)
  // a query this close to a point (m) is an exact hit and returns that point's θ unblended
  double exact_hit_m = 1e-9;
};

inline IdwOptions default_idw_options() {
  return {};
}

// The P the blend uses for a query: P_x → |P_x| (the mirrored lean uses the same θ, the optimiser
// evaluated each θ on the motion and its mirror), then clamped to the grid's box.
ModulationParams blend_query(const ParamTable& table, const ModulationParams& p);

// θ(P) from the successful points of `table` (distances to their effective P). Throws
// std::invalid_argument if the table has no successful point (the readers refuse such tables at
// the edge; this is a precondition).
Theta blend_theta(const ParamTable& table, const ModulationParams& p,
                  const IdwOptions& options = default_idw_options());

}  // namespace kw

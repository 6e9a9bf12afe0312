// A small parameter table for the params tests: the paper grid's points with θ set from P, so
// blends and round trips have known answers.
#pragma once

#include "params/param_table.h"

namespace kw::test {

// θ_i = base_i + (i + 1)·(P_x + 2 P_y + 3 P_z): every gain differs between points
inline Theta theta_for(const ModulationParams& p) {
  auto v = baseline_theta().to_array();
  for (int i = 0; i < Theta::kSize; ++i) v[i] += (i + 1) * (p.x + 2 * p.y + 3 * p.z) + 1.0;
  return Theta::from_array(v);
}

inline ParamTable make_test_table() {
  ParamTable t;
  t.identity = {"data/base_walk.bvh", "0123456789abcdef", 15, 41, 73.0};
  t.grid = {"paper", {0.0, 0.1, 0.2}, {-0.2, -0.1, 0.0}, {-0.2, -0.1, 0.0, 0.1, 0.2}};
  t.settings = {{"seed", 1}};
  for (int i = 0; i < t.grid.size(); ++i) {
    TablePoint p;
    p.grid_index = i;
    p.requested_P = p.effective_P = t.grid.point(i);
    p.theta = theta_for(p.effective_P);
    p.E = 1000.0 + i + 0.125;
    p.success = true;
    p.iterations = 3 + i;
    p.evaluations = 24 * p.iterations + 1;
    p.seconds = 0.5 * i;
    p.attempts.push_back({0, p.effective_P, p.E, true, p.iterations, p.evaluations, p.seconds});
    t.points.push_back(p);
  }
  return t;
}

}  // namespace kw::test

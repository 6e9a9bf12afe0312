// The robustness pass over a finished parameter table (not in the paper; docs/optimization.md,
// "The robustness pass"). The paper scores θ on one rollout of one reference per grid point, and
// the optimum found that way walks that reference but falls on references a few millimetres
// away, or when a person's arms move the upper body (docs/walking.md). Here each chosen point's
// θ* is re-optimised by CMA-ES, starting from θ*, on the sum of E over its effective P and
// P + small offsets (as `kw tune --also` does for one θ); the new θ replaces θ* only if that sum
// is lower and it still walks P itself.
//
// Points go nearest the origin first (the live poses of a standing person are there), one CMA-ES
// run each; the table is written after every point, so a killed pass resumes at the point it was
// in. Each point's run is seeded from (seed, grid index): the result does not depend on resumes.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

#include <nlohmann/json.hpp>

#include "optimize/generation_evaluator.h"
#include "params/param_table.h"

namespace kw {

struct RobustnessSettings {
  // the references besides P: P + each offset, m (5 mm along each axis, toward the grid's inside)
  std::vector<ModulationParams> offsets = {
      {0.0, -0.005, 0.0}, {0.0, 0.0, 0.005}, {0.005, 0.0, 0.0}};
  int lambda = 24;  // CMA-ES population (as the grid's)
  // half the grid's 0.1: the sums are flat far from θ* (0.2 sampled only falls for 25
  // generations at P = 0; 0.05 found a θ walking all four references within 7)
  double sigma0 = 0.05;
  int iterations = 25;                                        // CMA-ES generations per point
  double radius_m = std::numeric_limits<double>::infinity();  // points with |P_eff| ≤ this
  double theta_lower = 0.0, theta_upper = 3.0;
  double failure_E = 3000.0;  // a new θ must keep E(P) at or below this (paper §5)
  std::uint64_t seed = 1;
};

nlohmann::json to_json(const RobustnessSettings& settings);

// What the pass did at one point.
struct RefinedPoint {
  int grid_index = 0;
  double E_robust_before = 0.0;  // Σ E over P and the offsets, of θ*
  double E_robust_after = 0.0;   // the same of the θ kept
  bool replaced = false;         // the new θ replaced θ*
  int iterations = 0;
  long evaluations = 0;  // objective evaluations (20 s rollout pairs), all references
  double seconds = 0.0;
};

nlohmann::json to_json(const RefinedPoint& point);
RefinedPoint refined_point_from_json(const nlohmann::json& j, const std::string& source,
                                     const std::string& path);

// Σ_r E(θ) over the references P and P + offsets, for each candidate (same order).
std::vector<double> robust_scores(GenerationEvaluator& evaluator, const ModulationParams& p,
                                  const std::vector<ModulationParams>& offsets,
                                  const std::vector<Theta>& candidates);

// Indices into table.points of the successful points with |effective P| ≤ radius, nearest the
// origin first (ties in table order).
std::vector<int> robustness_order(const ParamTable& table, double radius_m);

// One generation's outcome, for progress lines.
struct RobustnessProgress {
  int grid_index = 0;
  int iteration = 0;
  double best = 0.0;     // best Σ E of the point so far
  double start = 0.0;    // Σ E of θ*
  double seconds = 0.0;  // this generation's wall time
  int evaluations = 0;   // this generation's candidates
};

// Re-optimises `point` in place (θ and E) and says what it did.
RefinedPoint refine_point(TablePoint& point, GenerationEvaluator& evaluator,
                          const RobustnessSettings& settings,
                          const std::function<void(const RobustnessProgress&)>& progress = {});

}  // namespace kw

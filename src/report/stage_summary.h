// The paper's Table 1 for a parameter table (Lee & Kwon 2017 §7): per stage of the scaling search
// (stage s optimises P·0.8^s), how many points succeeded of how many tried, the wall time and the
// mean number of CMA-ES iterations; and the run's totals.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "params/param_table.h"

namespace kw {

struct StageRow {
  int stage = 0;       // 0: the requested P
  int points = 0;      // points optimised at this stage
  int successes = 0;   // of which succeeded (best E ≤ 3000)
  double hours = 0.0;  // wall time of those CMA-ES runs
  double mean_iterations = 0.0;
  long evaluations = 0;  // rollouts
};

struct RunSummary {
  int grid_points = 0;        // the grid's size
  int points_done = 0;        // points in the table
  int successes = 0;          // points whose last stage succeeded
  int initial_successes = 0;  // points that succeeded at the requested P
  long evaluations = 0;
  double hours = 0.0;
  std::vector<StageRow> stages;  // stage 0, 1, … up to the last one any point reached
};

// From every point's attempts (one per stage it went through).
RunSummary summarise_run(const ParamTable& table);

// Table 1 as a Markdown table: "| stage | successes / points | hours | mean CMA iterations |
// evaluations |", one row per stage, the first named "initial points", the others "scaled by
// 0.8^s".
std::string stage_table_markdown(const RunSummary& summary);

nlohmann::json to_json(const RunSummary& summary);

}  // namespace kw

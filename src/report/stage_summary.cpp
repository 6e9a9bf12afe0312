#include "report/stage_summary.h"

#include <cstdio>

namespace kw {

RunSummary summarise_run(const ParamTable& table) {
  RunSummary s;
  s.grid_points = table.grid.size();
  s.points_done = static_cast<int>(table.points.size());
  std::vector<long> iterations;
  for (const TablePoint& p : table.points) {
    s.successes += p.success ? 1 : 0;
    s.evaluations += p.evaluations;
    s.hours += p.seconds / 3600.0;
    for (const PointAttempt& a : p.attempts) {
      if (a.robustness_pass) continue;  // not a stage of the grid search
      if (a.stage >= static_cast<int>(s.stages.size())) {
        s.stages.resize(a.stage + 1);
        iterations.resize(a.stage + 1);
      }
      StageRow& row = s.stages[a.stage];
      row.points += 1;
      row.successes += a.success ? 1 : 0;
      row.hours += a.seconds / 3600.0;
      row.evaluations += a.evaluations;
      iterations[a.stage] += a.iterations;
      if (a.stage == 0 && a.success) s.initial_successes += 1;
    }
  }
  for (size_t i = 0; i < s.stages.size(); ++i) {
    s.stages[i].stage = static_cast<int>(i);
    if (s.stages[i].points > 0)
      s.stages[i].mean_iterations = static_cast<double>(iterations[i]) / s.stages[i].points;
  }
  return s;
}

std::string stage_table_markdown(const RunSummary& summary) {
  std::string out =
      "| stage | successes / points | hours | mean CMA iterations | evaluations |\n"
      "|---|---|---|---|---|\n";
  char line[200];
  for (const StageRow& r : summary.stages) {
    const std::string name =
        r.stage == 0
            ? "initial points"
            : (r.stage == 1 ? "scaled by 0.8" : "scaled by 0.8^" + std::to_string(r.stage));
    std::snprintf(line, sizeof line, "| %s | %d / %d | %.2f | %.1f | %ld |\n", name.c_str(),
                  r.successes, r.points, r.hours, r.mean_iterations, r.evaluations);
    out += line;
  }
  std::snprintf(line, sizeof line, "| all | %d / %d points done (grid: %d) | %.2f | | %ld |\n",
                summary.successes, summary.points_done, summary.grid_points, summary.hours,
                summary.evaluations);
  out += line;
  return out;
}

nlohmann::json to_json(const RunSummary& summary) {
  nlohmann::json stages = nlohmann::json::array();
  for (const StageRow& r : summary.stages)
    stages.push_back({{"stage", r.stage},
                      {"points", r.points},
                      {"successes", r.successes},
                      {"hours", r.hours},
                      {"mean_iterations", r.mean_iterations},
                      {"evaluations", r.evaluations}});
  return {{"grid_points", summary.grid_points},
          {"points_done", summary.points_done},
          {"successes", summary.successes},
          {"initial_stage_successes", summary.initial_successes},
          {"evaluations", summary.evaluations},
          {"hours", summary.hours},
          {"stages", stages}};
}

}  // namespace kw

// The grid optimisation (Lee & Kwon 2017 §4.2, §5; docs/design.md §8): θ* for every grid point, one
// CMA-ES generation at a time, so that the whole state can be checkpointed after every
// generation and a resumed run continues exactly where the checkpoint left it.
//
// Per point, in schedule order (nearest the origin first): start CMA-ES at the k1-NN mean of the
// points already done (the baseline θ for the first); run it until its best E < success_E or
// max_iterations generations; a best E > failure_E is a failure: P is scaled by `scale` toward the
// origin and the point starts again (stage 1, 2, … up to max_stages − 1). The initial mean itself
// is evaluated with the first generation (one extra rollout) and kept if nothing beats it.
//
// Determinism: each stage's CMA-ES is seeded from (seed, point position, stage); E depends only
// on (P, θ). So the table depends on the settings and the seed, not on threads, ranks or resumes.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "optimize/cmaes.h"
#include "optimize/generation_evaluator.h"
#include "optimize/grid_schedule.h"
#include "params/controller_block.h"

namespace kw {

inline constexpr json_fields::FileFormat kGridCheckpointFormat = {"kw-grid-checkpoint", 1};

struct GridSettings {
  GridDefinition grid = paper_grid();
  double half_seconds = 10.0;  // objective: simulated seconds per half (reference, mirror)
  int lambda = 24;             // CMA-ES population (paper §5)
  double sigma0 = 0.1;         // CMA-ES initial step, in θ units (gains ~0.1–1)
  int max_iterations = 200;    // CMA-ES generations per stage (paper §5)
  // not in the paper: a stage whose best E is still above failure_E (every θ tried fell) after
  // this many generations is failed early, so a hopeless stage costs a fifth of 200 (0: never)
  int give_up_iterations = 40;
  double success_E = 2000.0;  // stop a stage as soon as its best E is below this (paper §5)
  double failure_E = 3000.0;  // a best E above this is a failure: scale P and retry (paper §5)
  double scale = 0.8;         // P ← P·scale per retry (paper §4.2)
  int max_stages = 8;         // stages 0 … max_stages − 1 (0.8^7 ≈ 0.21 of the requested P)
  int k1 = 4;                 // neighbours of the initial mean (paper §6: 4)
  double theta_lower = 0.0;   // box bounds of every gain (each acts in its documented sign)
  double theta_upper = 3.0;
  bool evaluate_initial_mean = true;  // evaluate the start θ with the first generation
  std::uint64_t seed = 1;             // seeds every stage's CMA-ES
  // the controller θ is optimised under (docs/walking.md, params/controller_block.h): its kt and
  // heading_gain always set (a checkpoint or table without them was made under these defaults),
  // the other settings where a θ file's block names them (kw optimize --theta)
  ControllerBlock controller = {.kt = default_tracking_gains().kt,
                                .heading_gain = ControllerSettings{}.heading_gain};
  // where CMA-ES starts a point that has no successful neighbour yet (the first one): the
  // baseline θ, or the θ file's gains (kw optimize --theta)
  std::array<double, Theta::kSize> start_theta = baseline_theta().to_array();
  // not in the paper (docs/optimization.md, "A stable gait at every point"): θ is scored on the
  // references at P + each offset as well, E the worst of them, so a θ* walks its neighbourhood
  // and not one trajectory; a candidate that falls at P is not run on them (its E is already a
  // failure). Empty: the paper's E at P alone.
  std::vector<ModulationParams> offsets;
  // not in the paper: a stage whose start θ (the k1 neighbours' blend, or start_theta) already
  // succeeds keeps it, rather than the generation's best sample by a few points of tracking
  bool keep_successful_start = false;
};

// The paper's set-up: 45 points, 10 s halves, λ = 24, 200 iterations, E < 2000 / > 3000.
GridSettings paper_grid_settings();
// A tiny run for tests: 3 points, 1 s halves, λ = 6, 3 generations per point (no early stop).
GridSettings smoke_grid_settings();

nlohmann::json to_json(const GridSettings& settings);
// Saved settings (a checkpoint's or a table's) with the fields added since version 1 filled in
// with the defaults they were made under, so that they compare with to_json().
nlohmann::json with_default_controller(nlohmann::json settings);

// One generation's outcome, for progress lines.
struct GenerationReport {
  int position = 0;  // the point's place in the schedule, 0-based
  int points = 0;    // points in the schedule
  int grid_index = 0;
  int stage = 0;
  ModulationParams p;  // effective P
  int iteration = 0;   // CMA-ES generations of this stage so far
  double generation_best_E = 0.0;
  double best_E = 0.0;  // best of this stage so far
  int evaluations = 0;  // rollouts in this generation
  double seconds = 0.0;
  bool stage_finished = false;
  bool point_finished = false;
  bool success = false;  // of the finished stage
};

class GridOptimizer {
 public:
  GridOptimizer(GridSettings settings, TableIdentity identity);

  // restores a checkpoint() after checking it belongs to this run; throws InputError naming
  // `source` for another format/version, a checksum mismatch, different settings or identity, or
  // an inconsistent state
  static GridOptimizer from_checkpoint(const nlohmann::json& checkpoint, const std::string& source,
                                       const GridSettings& settings, const TableIdentity& identity);

  bool done() const { return position_ >= static_cast<int>(order_.size()); }
  // runs one generation of the current point (starting its stage if needed)
  GenerationReport step(GenerationEvaluator& evaluator);

  // the complete state after the last step, versioned and checksummed
  nlohmann::json checkpoint() const;
  // the points finished so far
  ParamTable table() const;

  const GridSettings& settings() const { return settings_; }
  int position() const { return position_; }
  int points() const { return static_cast<int>(order_.size()); }
  int stage() const { return stage_; }
  int iteration() const { return cma_ ? cma_->iteration() : 0; }
  long generations() const { return generations_; }
  long evaluations() const { return evaluations_; }
  double seconds() const { return seconds_; }

 private:
  void start_stage();
  void finish_stage();
  // E of each candidate: at P, and the worst over P's neighbours for those that walk P;
  // `rollouts` counts the objective evaluations it ran
  std::vector<double> neighbourhood_E(GenerationEvaluator& evaluator, const ModulationParams& p,
                                      const std::vector<Theta>& batch, long& rollouts) const;
  ModulationParams current_p() const;

  GridSettings settings_;
  TableIdentity identity_;
  std::vector<int> order_;              // grid indices in schedule order
  std::vector<TablePoint> done_;        // finished points, schedule order
  int position_ = 0;                    // the point being optimised (index into order_)
  int stage_ = 0;                       // its stage
  std::vector<PointAttempt> attempts_;  // its finished stages
  // the running stage (absent between stages)
  std::optional<Cmaes> cma_;
  std::array<double, Theta::kSize> start_theta_{};
  Theta stage_best_theta_;
  double stage_best_E_ = 0.0;
  long stage_evaluations_ = 0;
  double stage_seconds_ = 0.0;
  // totals over the run
  long generations_ = 0, evaluations_ = 0;
  double seconds_ = 0.0;
};

// Reads and validates a checkpoint file (format, version, checksum); the run-specific checks are
// GridOptimizer::from_checkpoint's.
nlohmann::json read_grid_checkpoint(const std::string& path);
// Writes atomically, creating the parent folder.
void write_grid_checkpoint(const std::string& path, const nlohmann::json& checkpoint);

}  // namespace kw

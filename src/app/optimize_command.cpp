// kinectwalker optimize --grid paper|smoke [--out FILE] [--checkpoint FILE] [--resume]
//                       [--threads N] [--seed S] [--reference FILE] [--theta FILE]
// The grid optimisation of Lee & Kwon 2017 §4.2–§5 (docs/design.md §8): θ* per grid point by
// CMA-ES, written as a parameter table (params/param_table.h). Checkpoints after every generation;
// --resume continues from the checkpoint with at most one generation lost and ends with the table
// an uninterrupted run with the same seed gives. Under mpirun every rank runs this command: rank 0
// runs the schedule and CMA-ES, all ranks evaluate rollouts (optimize/mpi_evaluator.h).
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "app/cli_util.h"
#include "app/commands.h"
#include "app/offline_setup.h"
#include "core/error.h"
#include "optimize/grid_optimizer.h"
#include "optimize/mpi_evaluator.h"
#include "params/theta_file.h"

namespace kw::app {
namespace {

struct OptimizeArgs {
  std::string grid = "paper";
  std::string out;         // default out/params_<grid>.json
  std::string checkpoint;  // default <out>.checkpoint
  bool resume = false;
  int threads = 0;  // 0: all cores (per rank under MPI)
  unsigned long long seed = 1;
  std::string reference;               // base walk BVH; empty: the shipped one
  std::string theta;                   // θ file: its controller block and, as the start, its gains
  std::optional<double> kt;            // the tracking stiffness θ is optimised under, 1/s²
  std::optional<double> heading_gain;  // the controller's heading gain
  std::string also;                    // P's neighbours: offsets x,y,z;… (m)
  bool keep_start = false;             // a start θ that succeeds is kept
  std::optional<double> half_seconds;  // the evaluation's halves, s (the paper's 10)
};

GridSettings settings_for(const OptimizeArgs& a) {
  GridSettings s;
  if (a.grid == "paper")
    s = paper_grid_settings();
  else if (a.grid == "smoke")
    s = smoke_grid_settings();
  else
    throw InputError("--grid", 0, "expected paper or smoke, got '" + a.grid + "'");
  s.seed = a.seed;
  if (a.kt && !(*a.kt > 0)) throw InputError("--kt", 0, "must be positive");
  if (a.heading_gain && !(*a.heading_gain >= 0))
    throw InputError("--heading-gain", 0, "must not be negative");
  if (!a.theta.empty()) {
    // the grid under the θ file's controller, from its gains; kt and heading_gain stay set
    const ThetaFile file = read_theta_file(a.theta);
    const ControllerBlock defaults = s.controller;
    s.controller = file.controller;
    s.controller.kt = file.controller.kt.value_or(*defaults.kt);
    s.controller.heading_gain = file.controller.heading_gain.value_or(*defaults.heading_gain);
    s.start_theta = file.theta.to_array();
  }
  if (a.kt) s.controller.kt = *a.kt;
  if (a.heading_gain) s.controller.heading_gain = *a.heading_gain;
  if (!a.also.empty()) s.offsets = parse_offsets(a.also);
  s.keep_successful_start = a.keep_start;
  if (a.half_seconds) {
    if (!(*a.half_seconds > 0 && *a.half_seconds <= 600))
      throw InputError("--half-seconds", 0, "need 0 < seconds <= 600");
    s.half_seconds = *a.half_seconds;
  }
  return s;
}

std::string duration_text(double seconds) {
  char b[32];
  const long s = static_cast<long>(seconds + 0.5);
  if (s >= 3600)
    std::snprintf(b, sizeof b, "%ldh%02ldm", s / 3600, (s / 60) % 60);
  else
    std::snprintf(b, sizeof b, "%ldm%02lds", s / 60, s % 60);
  return b;
}

// Rough time left: the mean wall time per point so far (the current one counted by its share
// of max_iterations) times the points left. Retries and early successes make it a guess.
double eta_seconds(const GridOptimizer& g) {
  const double fraction =
      g.done() ? 0.0
               : std::min(1.0, g.iteration() / double(std::max(1, g.settings().max_iterations)));
  const double progress = g.position() + fraction;
  if (progress <= 0) return 0.0;
  return g.seconds() / progress * (g.points() - progress);
}

void print_progress(const GridOptimizer& g, const GenerationReport& r, long session_evaluations,
                    double session_seconds) {
  std::fprintf(stderr,
               "point %d/%d (grid %d, P=(%.3f, %.3f, %.3f)) stage %d iteration %d/%d: best E %.1f "
               "(generation %.1f), %.2f evaluations/s, ETA %s\n",
               r.position + 1, r.points, r.grid_index, r.p.x, r.p.y, r.p.z, r.stage, r.iteration,
               g.settings().max_iterations, r.best_E, r.generation_best_E,
               session_seconds > 0 ? session_evaluations / session_seconds : 0.0,
               duration_text(eta_seconds(g)).c_str());
  if (r.stage_finished)
    std::fprintf(
        stderr, "point %d/%d stage %d %s: E %.1f after %d iterations%s\n", r.position + 1, r.points,
        r.stage, r.success ? "succeeded" : "FAILED", r.best_E, r.iteration,
        r.point_finished
            ? ""
            : (", retrying with P scaled by " + std::to_string(g.settings().scale)).c_str());
}

nlohmann::json summary(const ParamTable& t, const std::string& out, double wall_s, int threads,
                       int ranks) {
  int successes = 0, initial = 0;
  long evaluations = 0;
  double seconds = 0.0, failed_s = 0.0;  // evaluation time, and the failed stages' share of it
  for (const TablePoint& p : t.points) {
    successes += p.success;
    initial += p.success && p.stage == 0;
    evaluations += p.evaluations;
    for (const PointAttempt& a : p.attempts) {
      seconds += a.seconds;
      if (!a.success) failed_s += a.seconds;
    }
  }
  return {{"table", out},
          {"grid", t.grid.name},
          {"points", t.points.size()},
          {"successes", successes},
          {"initial_stage_successes", initial},
          {"evaluations", evaluations},
          {"wall_s", wall_s},
          {"evaluations_per_s", wall_s > 0 ? evaluations / wall_s : 0.0},
          {"failed_stages_s", failed_s},
          {"failed_stages_share", seconds > 0 ? failed_s / seconds : 0.0},
          {"threads", threads},
          {"ranks", ranks}};
}

// Rank 0 (or the only process): the schedule, CMA-ES, checkpoints, the table.
void drive(const OptimizeArgs& a, const GridSettings& settings, const GridWorld& world,
           GenerationEvaluator& evaluator, int threads, int ranks) {
  const std::string out = a.out.empty() ? "out/params_" + a.grid + ".json" : a.out;
  const std::string checkpoint = a.checkpoint.empty() ? out + ".checkpoint" : a.checkpoint;
  const bool have_checkpoint = std::filesystem::exists(checkpoint);
  if (have_checkpoint && !a.resume)
    throw InputError(checkpoint, 0,
                     "a checkpoint exists: pass --resume to continue it, or remove it to start "
                     "again");
  GridOptimizer g = have_checkpoint
                        ? GridOptimizer::from_checkpoint(read_grid_checkpoint(checkpoint),
                                                         checkpoint, settings, world.identity)
                        : GridOptimizer(settings, world.identity);
  if (have_checkpoint)
    std::fprintf(stderr,
                 "resumed from %s: point %d/%d, stage %d, iteration %d (%ld generations, "
                 "%ld evaluations done)\n",
                 checkpoint.c_str(), std::min(g.position() + 1, g.points()), g.points(), g.stage(),
                 g.iteration(), g.generations(), g.evaluations());
  else if (a.resume)
    std::fprintf(stderr, "no checkpoint at %s: starting a new run\n", checkpoint.c_str());
  std::fprintf(stderr, "optimize: grid %s (%d points), seed %llu, %d thread(s) x %d rank(s)\n",
               settings.grid.name.c_str(), g.points(),
               static_cast<unsigned long long>(settings.seed), threads, ranks);
  const long evaluations0 = g.evaluations();
  const double seconds0 = g.seconds();
  while (!g.done()) {
    const GenerationReport r = g.step(evaluator);
    write_grid_checkpoint(checkpoint, g.checkpoint());
    print_progress(g, r, g.evaluations() - evaluations0, g.seconds() - seconds0);
  }
  const ParamTable table = g.table();
  write_param_table(out, table);
  // the final checkpoint stays: resuming it only rewrites the same table
  std::cout << summary(table, out, g.seconds(), threads, ranks).dump() << "\n";
}

void run_optimize(const OptimizeArgs& a) {
  const GridSettings settings = settings_for(a);
  const GridWorld world = make_grid_world(a.reference, settings.half_seconds, settings.controller);
  ThreadedEvaluator local(world.problem, a.threads);
  if (!launched_by_mpi()) {
    drive(a, settings, world, local, local.threads(), 1);
    return;
  }
  if (!mpi_built())
    throw InputError("optimize", 0, "started by mpirun, but this binary was built without MPI");
  MpiSession session;
  if (session.rank() != 0) {
    serve_mpi_worker(session, local);
    return;
  }
  try {
    MpiEvaluator evaluator(session, local);
    drive(a, settings, world, evaluator, local.threads(), session.size());
  } catch (const std::exception& e) {
    // the workers wait in a broadcast: end the whole job
    std::fprintf(stderr, "error: %s\n", e.what());
    session.abort(1);
  }
}

}  // namespace

void add_optimize_command(CLI::App& app) {
  auto args = std::make_shared<OptimizeArgs>();
  auto* cmd = app.add_subcommand("optimize", "optimise θ over a grid of modulated walks (CMA-ES)");
  cmd->add_option("--grid", args->grid, "paper (45 points, hours) or smoke (3 points, seconds)");
  cmd->add_option("--out", args->out, "table to write (default out/params_<grid>.json)");
  cmd->add_option("--checkpoint", args->checkpoint, "checkpoint file (default <out>.checkpoint)");
  cmd->add_flag("--resume", args->resume, "continue from the checkpoint");
  cmd->add_option("--threads", args->threads, "evaluation threads per process (default: all)");
  cmd->add_option("--seed", args->seed, "random seed (default 1)");
  cmd->add_option("--reference", args->reference, "base walk, BVH (default data/base_walk.bvh)");
  cmd->add_option("--theta", args->theta,
                  "θ file: the grid is optimised under its controller block, each point starting "
                  "from its gains until a neighbour has succeeded (default: the baseline θ under "
                  "the legacy controller)");
  cmd->add_option("--kt", args->kt,
                  "tracking stiffness Kt the table is optimised under, 1/s² (default 120)");
  cmd->add_option("--heading-gain", args->heading_gain,
                  "the controller's heading gain the table is optimised under (default 0)");
  cmd->add_option("--also", args->also,
                  "score θ on P's neighbours too, P + each offset (x,y,z;x,y,z;… m): E is the "
                  "worst of them, run only for a θ that walks P (default: P alone, the paper's)");
  cmd->add_option("--half-seconds", args->half_seconds,
                  "seconds per half of the evaluation (default: the grid's, 10 for paper: the 20 s "
                  "evaluation); longer halves score what a long walk accumulates");
  cmd->add_flag("--keep-start", args->keep_start,
                "a stage whose start θ (its neighbours' blend) succeeds keeps it rather than the "
                "first generation's best sample");
  cmd->callback([args] { run_optimize(*args); });
}

}  // namespace kw::app

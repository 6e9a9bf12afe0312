// kinectwalker tune [walk options] [--iterations N] [--seed S] [--threads N] [--sigma X]
//                   [--out FILE.json]
// Optimises θ for one reference walk with CMA-ES on the objective (Lee & Kwon 2017 §5), a whole
// generation evaluated in parallel threads. With the base walk this is how the baseline θ was
// found; the grid optimisation (issue "Parameterised controller") repeats it per grid point.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <functional>
#include <memory>

#include "app/cli_util.h"
#include "app/commands.h"
#include "app/offline_setup.h"
#include "core/error.h"
#include "optimize/cmaes.h"
#include "optimize/parallel_evaluation.h"
#include "params/theta_file.h"
#include "robustness/training_suite.h"
#include "rollout/objective.h"

namespace kw::app {
namespace {

struct TuneArgs {
  WalkArgs walk;
  int iterations = 60;
  unsigned long long seed = 1;
  int threads = 0;  // 0: all cores
  double sigma = 0.1;
  std::string out = "out/theta.json";
  // also score θ on the reference modulated by P + each of these offsets ("x,y,z;x,y,z"): E is
  // the sum, so θ must walk them all (a single deterministic rollout rewards luck)
  std::string also_offsets;
  // also score θ on these walks (BVH files, each from its start, as --reference loads it): one θ
  // for several references at once (issue 17)
  std::vector<std::string> also_references;
  double half_seconds = 10.0;  // the evaluation's halves (10 s: the paper's 20 s)
  // also score θ on the training suite (robustness/training_suite.h): offsets, pushes, frictions
  bool training_suite = false;
  TrainingPushes training_pushes;       // its push forces and phases
  double training_peak_torque = 0.0;    // N m: its plain walk's peak torque scored above this
  double training_flight = 0.0;         // per percent of a walked case's steps in the air
  std::vector<double> training_crouch;  // m: crouched walks added to the training suite
  bool training_lean = false;           // a scripted leaning upper body added to it
  bool training_squat = false;          // a scripted knee bend added to it
};

// the references θ is scored on: the one of the walk options, then P + each --also offset, then
// each --also-reference
std::vector<std::shared_ptr<const ReferenceMotion>> scored_references(const WalkSetup& w,
                                                                      const TuneArgs& a) {
  std::vector<std::shared_ptr<const ReferenceMotion>> references = {w.reference};
  const auto add = [&](Motion motion) {
    ReferenceMotion ref(w.skeleton, std::move(motion));
    references.push_back(
        std::make_shared<const ReferenceMotion>(a.walk.mirror ? ref.mirrored(w.skeleton) : ref));
  };
  const std::vector<ModulationParams> offsets = parse_offsets(a.also_offsets);
  const Motion base = offsets.empty() ? Motion{} : load_base_walk(w.skeleton, a.walk.reference);
  for (const ModulationParams& o : offsets)
    add(modulate_reference(w.skeleton, base, {w.p.x + o.x, w.p.y + o.y, w.p.z + o.z}).motion);
  for (const std::string& file : a.also_references) add(load_base_walk(w.skeleton, file));
  return references;
}

// CMA-ES from the walk's θ, every gain within [0, 3]
Cmaes make_cmaes(const Theta& start, const TuneArgs& a) {
  CmaesOptions co;
  co.seed = a.seed;
  co.sigma0 = a.sigma;
  co.max_iterations = a.iterations;
  co.lower = Eigen::VectorXd::Zero(Theta::kSize);  // every gain acts in its documented direction
  co.upper = Eigen::VectorXd::Constant(Theta::kSize, 3.0);
  const auto t0 = start.to_array();
  return Cmaes(Eigen::Map<const Eigen::VectorXd>(t0.data(), Theta::kSize), co);
}

// generations until CMA-ES stops, each evaluated in parallel, progress on stderr
void run_generations(Cmaes& cma, int threads, const std::function<double(const Theta&)>& score) {
  const auto start = std::chrono::steady_clock::now();
  while (!cma.done()) {
    const std::vector<Eigen::VectorXd>& xs = cma.ask();
    const std::vector<double> fitness = evaluate_in_parallel(
        static_cast<int>(xs.size()), threads, [&](int i) { return score(theta_of(xs[i])); });
    cma.tell(fitness);
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::fprintf(
        stderr,
        "iteration %d: best E %.1f (generation best %.1f), sigma %.3g, %.1f evaluations/s\n",
        cma.iteration(), cma.best_fitness(), *std::min_element(fitness.begin(), fitness.end()),
        cma.sigma(), cma.evaluations() / elapsed);
  }
}

void run_tune(const TuneArgs& a) {
  const WalkSetup w = make_walk_setup(a.walk);
  ObjectiveOptions objective;
  objective.rollout = w.rollout;
  if (!(a.half_seconds > 0)) throw InputError("--half-seconds", 0, "must be positive");
  objective.half_seconds = a.half_seconds;
  const std::vector<std::shared_ptr<const ReferenceMotion>> references = scored_references(w, a);
  // the training suite's world: the same walk and controller, its own copy of the model
  WalkSetup suite_setup = a.training_suite ? make_walk_setup(a.walk) : WalkSetup{};
  const SuiteWorld suite = a.training_suite ? make_suite_world(suite_setup, a.walk) : SuiteWorld{};
  const std::vector<SuiteCase> training =
      a.training_suite ? training_suite_cases(a.training_pushes, a.training_crouch, a.training_lean,
                                              a.training_squat)
                       : std::vector<SuiteCase>{};
  const auto score = [&](const Theta& theta) {
    double E = 0.0;
    for (const auto& ref : references)
      E += evaluate_objective(w.skeleton, w.model.get(), *ref, theta, objective).E;
    if (!training.empty())
      E += training_suite_score(suite, training, theta, a.training_peak_torque, a.training_flight);
    return E;
  };
  Cmaes cma = make_cmaes(w.theta, a);
  run_generations(cma, resolve_thread_count(a.threads), score);
  // CMA-ES samples around its start but never evaluates it: a start better than every sample is
  // the answer
  const double start_E = score(w.theta);
  const bool kept_start = start_E <= cma.best_fitness();
  ThetaFile file;
  file.theta = kept_start ? w.theta : theta_of(cma.best_x());
  file.controller = controller_block_of(w.rollout);
  const ObjectiveResult r =
      evaluate_objective(w.skeleton, w.model.get(), *w.reference, file.theta, objective);
  file.record = {{"E", r.E},
                 {"fell", r.fell()},
                 {"distance_m", r.halves[0].distance_m + r.halves[1].distance_m},
                 {"reference", w.reference_name},
                 {"P", {w.p.x, w.p.y, w.p.z}},
                 {"seed", a.seed},
                 {"iterations", cma.iteration()},
                 {"evaluations", cma.evaluations()},
                 {"stop", cma.stop_reason()},
                 {"start_E", start_E},
                 {"references", references.size()},
                 {"also_references", a.also_references},
                 {"E_all_references", kept_start ? start_E : cma.best_fitness()},
                 {"kept_start", kept_start},
                 {"training_suite", a.training_suite}};
  if (a.training_suite) {
    file.record["training_pushes_N"] = a.training_pushes.forces_n;
    file.record["training_phases"] = a.training_pushes.phases;
    if (a.training_peak_torque > 0) file.record["training_peak_torque_nm"] = a.training_peak_torque;
    if (a.training_flight > 0) file.record["training_flight_score"] = a.training_flight;
    if (!a.training_crouch.empty()) file.record["training_crouch_m"] = a.training_crouch;
    if (a.training_lean) file.record["training_lean"] = true;
    if (a.training_squat) file.record["training_squat"] = true;
  }
  write_theta_file(a.out, file);
  std::printf("%s\n", to_json(file).dump().c_str());
}

}  // namespace

void add_tune_command(CLI::App& app) {
  auto args = std::make_shared<TuneArgs>();
  auto* cmd = app.add_subcommand("tune", "optimise θ for one reference walk with CMA-ES");
  add_walk_options(cmd, args->walk);
  cmd->add_option("--iterations", args->iterations, "CMA-ES generations (default 60)");
  cmd->add_option("--seed", args->seed, "random seed (default 1)");
  cmd->add_option("--threads", args->threads, "evaluation threads (default: all cores)");
  cmd->add_option("--sigma", args->sigma, "initial CMA-ES step size (default 0.1)");
  cmd->add_option("--out", args->out, "θ file to write (default out/theta.json)");
  cmd->add_option("--half-seconds", args->half_seconds,
                  "seconds per half of the evaluation (default 10: the 20 s evaluation)");
  cmd->add_option(
         "--also-reference", args->also_references,
         "also score θ on these reference walks (BVH files, comma-separated): E is the sum")
      ->delimiter(',');
  cmd->add_option("--also", args->also_offsets,
                  "also score θ on the references at P + each offset (x,y,z;x,y,z;...): E is "
                  "the sum");
  cmd->add_flag("--training-suite", args->training_suite,
                "also score θ on the training suite (a 40 s walk, offsets ±2 cm, 150 N pushes, "
                "frictions 0.7 and 1.2; not the standard suite's cases): 1000 per fall and the "
                "share left, 1000 per case walked at under half the reference's pace");
  cmd->add_option("--training-pushes", args->training_pushes.forces_n,
                  "the training suite's push forces, N (default 150; e.g. 150,250)")
      ->delimiter(',')
      ->check(CLI::PositiveNumber);
  cmd->add_option("--training-peak-torque", args->training_peak_torque,
                  "score the training suite's plain walk 5 per N m its peak joint torque exceeds "
                  "this (default 0: off)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--training-flight", args->training_flight,
                  "score every training case walked this per percent of its steps with neither "
                  "foot on the floor (default 0: off)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--training-crouch", args->training_crouch,
                  "add walks of the reference lowered this much to the training suite, m (e.g. "
                  "0.06,0.12: a person's knee bend)")
      ->delimiter(',')
      ->check(CLI::Range(0.0, 0.3));
  cmd->add_flag("--training-lean", args->training_lean,
                "add a scripted person leaning their trunk sideways and forward (15 s, driving the "
                "upper body as play does; not the suite's routine) to the training suite");
  cmd->add_flag("--training-squat", args->training_squat,
                "add a scripted person bending their knees 8-17 cm under way (15 s, twice; the "
                "knees copied as play copies them; not the suite's routine) to the training suite");
  cmd->add_option("--training-phases", args->training_pushes.phases,
                  "the step phases its pushes start at (default 0.1,0.6)")
      ->delimiter(',')
      ->check(CLI::Range(0.0, 0.999));
  cmd->callback([args] { run_tune(*args); });
}

}  // namespace kw::app

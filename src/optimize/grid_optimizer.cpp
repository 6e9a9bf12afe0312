#include "optimize/grid_optimizer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>

#include "core/error.h"
#include "core/file_io.h"
#include "core/json_fields.h"
#include "params/content_hash.h"

namespace kw {

namespace jf = json_fields;

namespace {

// the largest checkpoint file read (a 45-point run is ~100 kB)
constexpr size_t kMaxCheckpointBytes = size_t{64} << 20;
// an E that is not finite (it should not happen: a diverged rollout is a fall) is stored as this
constexpr double kWorstE = 1e12;

double finite_E(double e) {
  return std::isfinite(e) ? e : kWorstE;
}

nlohmann::json array_json(const std::array<double, Theta::kSize>& v) {
  return nlohmann::json(std::vector<double>(v.begin(), v.end()));
}

}  // namespace

GridSettings paper_grid_settings() {
  return GridSettings{};
}

GridSettings smoke_grid_settings() {
  GridSettings s;
  s.grid = smoke_grid();
  s.half_seconds = 1.0;
  s.lambda = 6;
  s.max_iterations = 3;
  s.success_E = 0.0;  // never stop early, so a point spans several checkpoints
  s.max_stages = 2;
  return s;
}

nlohmann::json to_json(const GridSettings& s) {
  nlohmann::json j = {{"grid", s.grid.name},
                      {"half_seconds", s.half_seconds},
                      {"lambda", s.lambda},
                      {"sigma0", s.sigma0},
                      {"max_iterations", s.max_iterations},
                      {"give_up_iterations", s.give_up_iterations},
                      {"success_E", s.success_E},
                      {"failure_E", s.failure_E},
                      {"scale", s.scale},
                      {"max_stages", s.max_stages},
                      {"k1", s.k1},
                      {"theta_lower", s.theta_lower},
                      {"theta_upper", s.theta_upper},
                      {"evaluate_initial_mean", s.evaluate_initial_mean},
                      {"seed", s.seed}};
  // kt and heading_gain always, the block's other settings where on; the start θ where it is not
  // the baseline's: the settings of a run under the legacy controller read as they always did
  j.update(to_json(s.controller));
  if (s.start_theta != baseline_theta().to_array()) j["start_theta"] = s.start_theta;
  // written only where set: the paper's settings read as they always did
  if (!s.offsets.empty()) {
    nlohmann::json offsets = nlohmann::json::array();
    for (const ModulationParams& o : s.offsets) offsets.push_back(to_json(o));
    j["offsets"] = offsets;
  }
  if (s.keep_successful_start) j["keep_successful_start"] = true;
  return j;
}

nlohmann::json with_default_controller(nlohmann::json settings) {
  const GridSettings defaults;
  if (settings.is_object()) {
    if (!settings.contains("kt")) settings["kt"] = *defaults.controller.kt;
    if (!settings.contains("heading_gain"))
      settings["heading_gain"] = *defaults.controller.heading_gain;
  }
  return settings;
}

GridOptimizer::GridOptimizer(GridSettings settings, TableIdentity identity)
    : settings_(std::move(settings)),
      identity_(std::move(identity)),
      order_(schedule_order(settings_.grid)) {}

ModulationParams GridOptimizer::current_p() const {
  return stage_point(settings_.grid.point(order_[position_]), settings_.scale, stage_);
}

void GridOptimizer::start_stage() {
  const ModulationParams p = current_p();
  start_theta_ = knn_initial_mean(done_, p, settings_.k1, settings_.start_theta);
  CmaesOptions o;
  o.lambda = settings_.lambda;
  o.sigma0 = settings_.sigma0;
  o.lower = Eigen::VectorXd::Constant(Theta::kSize, settings_.theta_lower);
  o.upper = Eigen::VectorXd::Constant(Theta::kSize, settings_.theta_upper);
  o.seed = stage_seed(settings_.seed, position_, stage_);
  o.max_iterations = settings_.max_iterations;
  o.stop_fitness = settings_.success_E;
  Eigen::VectorXd mean0(Theta::kSize);
  for (int i = 0; i < Theta::kSize; ++i)
    mean0[i] = std::clamp(start_theta_[i], settings_.theta_lower, settings_.theta_upper);
  for (int i = 0; i < Theta::kSize; ++i) start_theta_[i] = mean0[i];
  cma_.emplace(mean0, o);
  stage_best_theta_ = Theta::from_array(start_theta_);
  stage_best_E_ = std::numeric_limits<double>::infinity();
  stage_evaluations_ = 0;
  stage_seconds_ = 0.0;
}

GenerationReport GridOptimizer::step(GenerationEvaluator& evaluator) {
  if (done()) throw std::logic_error("GridOptimizer::step: the schedule is finished");
  if (!cma_) start_stage();
  const ModulationParams p = current_p();
  // the generation, plus the start θ with the first one
  const std::vector<Eigen::VectorXd>& xs = cma_->ask();
  std::vector<Theta> batch;
  for (const Eigen::VectorXd& x : xs) batch.push_back(theta_of(x));
  const bool with_start = settings_.evaluate_initial_mean && cma_->iteration() == 0;
  if (with_start) batch.push_back(Theta::from_array(start_theta_));
  const auto t0 = std::chrono::steady_clock::now();
  long rollouts = 0;  // objective evaluations, the neighbours' included
  std::vector<double> E = neighbourhood_E(evaluator, p, batch, rollouts);
  const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  cma_->tell(std::vector<double>(E.begin(), E.begin() + static_cast<long>(xs.size())));
  // the stage's best over everything evaluated (the start θ included); first wins ties
  double generation_best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < E.size(); ++i) {
    generation_best = std::min(generation_best, E[i]);
    if (E[i] < stage_best_E_) {
      stage_best_E_ = E[i];
      stage_best_theta_ = batch[i];
    }
  }
  if (settings_.keep_successful_start && with_start && E.back() < settings_.success_E) {
    stage_best_E_ = E.back();  // the start θ, evaluated last with the first generation
    stage_best_theta_ = batch.back();
  }
  stage_evaluations_ += rollouts;
  stage_seconds_ += dt;
  evaluations_ += rollouts;
  seconds_ += dt;
  ++generations_;

  GenerationReport r;
  r.position = position_;
  r.points = points();
  r.grid_index = order_[position_];
  r.stage = stage_;
  r.p = p;
  r.iteration = cma_->iteration();
  r.generation_best_E = generation_best;
  r.best_E = stage_best_E_;
  r.evaluations = static_cast<int>(rollouts);
  r.seconds = dt;
  const bool hopeless = settings_.give_up_iterations > 0 && stage_best_E_ > settings_.failure_E &&
                        cma_->iteration() >= settings_.give_up_iterations;
  if (stage_best_E_ < settings_.success_E || cma_->done() || hopeless) {
    r.stage_finished = true;
    r.success = stage_best_E_ <= settings_.failure_E;
    finish_stage();
    r.point_finished = stage_ == 0;
  }
  return r;
}

std::vector<double> GridOptimizer::neighbourhood_E(GenerationEvaluator& evaluator,
                                                   const ModulationParams& p,
                                                   const std::vector<Theta>& batch,
                                                   long& rollouts) const {
  std::vector<double> E = evaluator.evaluate(p, batch);
  rollouts = static_cast<long>(batch.size());
  for (double& e : E) e = finite_E(e);
  // the candidates that walk P, on each neighbour: E is the worst reference's
  std::vector<int> walking;
  for (int i = 0; i < static_cast<int>(E.size()); ++i)
    if (E[i] <= settings_.failure_E) walking.push_back(i);
  if (walking.empty()) return E;
  std::vector<Theta> survivors;
  for (int i : walking) survivors.push_back(batch[i]);
  for (const ModulationParams& o : settings_.offsets) {
    const std::vector<double> e = evaluator.evaluate({p.x + o.x, p.y + o.y, p.z + o.z}, survivors);
    rollouts += static_cast<long>(survivors.size());
    for (size_t k = 0; k < walking.size(); ++k)
      E[walking[k]] = std::max(E[walking[k]], finite_E(e[k]));
  }
  return E;
}

void GridOptimizer::finish_stage() {
  PointAttempt a;
  a.stage = stage_;
  a.P = current_p();
  a.E = stage_best_E_;
  a.success = stage_best_E_ <= settings_.failure_E;
  a.iterations = cma_->iteration();
  a.evaluations = stage_evaluations_;
  a.seconds = stage_seconds_;
  attempts_.push_back(a);
  cma_.reset();
  if (!a.success && stage_ + 1 < settings_.max_stages) {
    ++stage_;  // retry closer to the origin (paper §4.2)
    return;
  }
  TablePoint t;
  t.grid_index = order_[position_];
  t.requested_P = settings_.grid.point(t.grid_index);
  t.effective_P = a.P;
  t.theta = stage_best_theta_;
  t.E = a.E;
  t.success = a.success;
  t.stage = a.stage;
  for (const PointAttempt& s : attempts_) {
    t.iterations += s.iterations;
    t.evaluations += s.evaluations;
    t.seconds += s.seconds;
  }
  t.attempts = std::move(attempts_);
  attempts_.clear();
  done_.push_back(std::move(t));
  ++position_;
  stage_ = 0;
}

ParamTable GridOptimizer::table() const {
  ParamTable t;
  t.identity = identity_;
  t.grid = settings_.grid;
  t.settings = to_json(settings_);
  t.controller = settings_.controller;
  t.points = done_;
  return t;
}

nlohmann::json GridOptimizer::checkpoint() const {
  nlohmann::json attempts = nlohmann::json::array();
  // the finished stages of the current point
  for (const PointAttempt& a : attempts_) attempts.push_back(to_json(a));
  nlohmann::json stage = nullptr;
  if (cma_)
    stage = {{"cmaes", cma_->to_json()},
             {"start_theta", array_json(start_theta_)},
             {"best_theta", array_json(stage_best_theta_.to_array())},
             {"best_E", stage_best_E_},
             {"evaluations", stage_evaluations_},
             {"seconds", stage_seconds_}};
  nlohmann::json j = {{"format", kGridCheckpointFormat.name},
                      {"version", kGridCheckpointFormat.version},
                      {"settings", to_json(settings_)},
                      {"table", param_table_body(table())},
                      {"progress",
                       {{"position", position_},
                        {"stage", stage_},
                        {"attempts", attempts},
                        {"running_stage", stage},
                        {"generations", generations_},
                        {"evaluations", evaluations_},
                        {"seconds", seconds_}}}};
  add_checksum(j);
  return j;
}

GridOptimizer GridOptimizer::from_checkpoint(const nlohmann::json& j, const std::string& source,
                                             const GridSettings& settings,
                                             const TableIdentity& identity) {
  jf::expect_format(j, source, kGridCheckpointFormat);
  verify_checksum(j, source);
  const jf::Where top{source, ""};
  // the checkpoint must come from the same run: settings (grid, seed, …) and character/base walk
  const nlohmann::json saved_settings = with_default_controller(jf::member(j, top, "settings"));
  if (saved_settings != to_json(settings))
    jf::fail(top / "settings",
             "the checkpoint was made with other settings: " + saved_settings.dump() +
                 "; this run has " + to_json(settings).dump());
  GridOptimizer g(settings, identity);
  ParamTable table = param_table_from_body(jf::member(j, top, "table"), source, "table");
  if (!(table.identity == identity))
    jf::fail(top / "table.identity",
             "the checkpoint was made for another character or base walk (" +
                 table.identity.base_walk + ", hash " + table.identity.base_walk_hash +
                 "; this run: " + identity.base_walk + ", hash " + identity.base_walk_hash + ")");
  const jf::Where wp = top / "progress";
  const nlohmann::json& progress = jf::member(j, top, "progress");
  g.position_ = static_cast<int>(
      jf::integer(jf::member(progress, wp, "position"), wp / "position", 0, g.points()));
  g.stage_ = static_cast<int>(
      jf::integer(jf::member(progress, wp, "stage"), wp / "stage", 0, settings.max_stages - 1));
  if (table.points.size() != static_cast<size_t>(g.position_))
    jf::fail(wp / "position", "disagrees with the number of finished points in the table");
  for (size_t i = 0; i < table.points.size(); ++i)
    if (table.points[i].grid_index != g.order_[i])
      jf::fail(jf::Where{source, "table.points"}[i], "is not the point the schedule has there");
  g.done_ = std::move(table.points);
  // the current point's finished stages: failures of stages 0, 1, … in order
  const jf::Where wa = wp / "attempts";
  const nlohmann::json& attempts = jf::array(jf::member(progress, wp, "attempts"), wa);
  if (attempts.size() != static_cast<size_t>(g.stage_))
    jf::fail(wa, "expected one finished stage per stage before the current one");
  for (size_t s = 0; s < attempts.size(); ++s) {
    g.attempts_.push_back(point_attempt_from_json(attempts[s], source, wa[s].path));
    if (g.attempts_[s].stage != static_cast<int>(s) || g.attempts_[s].success)
      jf::fail(wa[s], "expected the failure of stage " + std::to_string(s));
  }
  // the running stage
  const nlohmann::json& running = jf::member(progress, wp, "running_stage");
  if (!running.is_null()) {
    if (g.done()) jf::fail(wp / "running_stage", "present although every point is finished");
    const jf::Where wr = wp / "running_stage";
    try {
      g.cma_ = Cmaes::from_json(jf::member(running, wr, "cmaes"));
    } catch (const InputError& e) {
      jf::fail(wr / "cmaes", e.problem());
    }
    if (g.cma_->dimension() != Theta::kSize || g.cma_->lambda() != settings.lambda)
      jf::fail(wr / "cmaes", "dimension or population disagree with the settings");
    const auto to_theta = [&](const char* name) {
      const std::vector<double> v = jf::number_array(jf::member(running, wr, name), wr / name);
      if (v.size() != Theta::kSize) jf::fail(wr / name, "expected ten gains");
      std::array<double, Theta::kSize> a;
      std::copy(v.begin(), v.end(), a.begin());
      return a;
    };
    g.start_theta_ = to_theta("start_theta");
    g.stage_best_theta_ = Theta::from_array(to_theta("best_theta"));
    g.stage_best_E_ = jf::finite_number(jf::member(running, wr, "best_E"), wr / "best_E");
    g.stage_evaluations_ =
        jf::integer(jf::member(running, wr, "evaluations"), wr / "evaluations", 0, 1L << 50);
    g.stage_seconds_ = jf::finite_number(jf::member(running, wr, "seconds"), wr / "seconds");
  }
  g.generations_ =
      jf::integer(jf::member(progress, wp, "generations"), wp / "generations", 0, 1L << 50);
  g.evaluations_ =
      jf::integer(jf::member(progress, wp, "evaluations"), wp / "evaluations", 0, 1L << 50);
  g.seconds_ = jf::finite_number(jf::member(progress, wp, "seconds"), wp / "seconds");
  return g;
}

nlohmann::json read_grid_checkpoint(const std::string& path) {
  nlohmann::json j = jf::parse(read_text_file(path, kMaxCheckpointBytes), path);
  jf::expect_format(j, path, kGridCheckpointFormat);
  verify_checksum(j, path);
  return j;
}

void write_grid_checkpoint(const std::string& path, const nlohmann::json& checkpoint) {
  create_parent_folder(path);
  write_file_atomic(path, checkpoint.dump() + "\n");
}

}  // namespace kw

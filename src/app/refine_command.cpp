// kinectwalker refine --params TABLE --out TABLE [--radius R] [--also OFFSETS] [--iterations N]
//                     [--sigma S] [--seed S] [--threads N] [--resume]
// The robustness pass over a finished table (optimize/robustness_pass.h; docs/optimization.md):
// each successful point within --radius of the origin is re-optimised on its reference and the
// references a few millimetres away, nearest the origin first. The output is the whole table —
// refined points with their new θ, the rest as they were — with a "robustness_pass" record in its
// settings, written after every point; --resume continues a killed pass at the point it was in.
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <set>

#include "app/cli_util.h"
#include "app/commands.h"
#include "app/offline_setup.h"
#include "core/error.h"
#include "core/json_fields.h"
#include "optimize/robustness_pass.h"
#include "params/content_hash.h"

namespace kw::app {
namespace {

namespace jf = json_fields;

constexpr const char* kPassField = "robustness_pass";

struct RefineArgs {
  std::string params;
  std::string out;
  double radius = -1.0;  // < 0: every successful point
  std::string also = "0,-0.005,0;0,0,0.005;0.005,0,0";
  int iterations = RobustnessSettings{}.iterations;
  double sigma = RobustnessSettings{}.sigma0;
  unsigned long long seed = 1;
  int threads = 0;
  std::string reference;
  bool resume = false;
};

RobustnessSettings settings_for(const RefineArgs& a) {
  RobustnessSettings s;
  s.offsets = parse_offsets(a.also);
  if (a.radius >= 0) s.radius_m = a.radius;
  if (a.iterations < 1) throw InputError("--iterations", 0, "must be at least 1");
  s.iterations = a.iterations;
  if (!(a.sigma > 0)) throw InputError("--sigma", 0, "must be positive");
  s.sigma0 = a.sigma;
  s.seed = a.seed;
  return s;
}

// The pass's record in the output table's settings: its settings, the table it started from
// and the points done so far.
struct PassRecord {
  nlohmann::json settings;
  std::string source_checksum;
  std::vector<RefinedPoint> points;
};

nlohmann::json to_json(const PassRecord& r) {
  nlohmann::json points = nlohmann::json::array();
  for (const RefinedPoint& p : r.points) points.push_back(kw::to_json(p));
  return {{"settings", r.settings}, {"source_checksum", r.source_checksum}, {"points", points}};
}

PassRecord pass_record_from(const ParamTable& table, const std::string& path) {
  const jf::Where w{path, std::string("settings.") + kPassField};
  if (!table.settings.contains(kPassField)) jf::fail(w, "missing: not a table this command wrote");
  const nlohmann::json& j = table.settings[kPassField];
  PassRecord r;
  r.settings = jf::member(j, w, "settings");
  r.source_checksum = jf::string(jf::member(j, w, "source_checksum"), w / "source_checksum");
  const jf::Where wp = w / "points";
  const nlohmann::json& points = jf::array(jf::member(j, w, "points"), wp);
  for (size_t i = 0; i < points.size(); ++i)
    r.points.push_back(refined_point_from_json(points[i], path, wp[i].path));
  return r;
}

double half_seconds_of(const ParamTable& table, const std::string& path) {
  if (!table.settings.contains("half_seconds")) return 10.0;
  const jf::Where w{path, "settings.half_seconds"};
  const double h = jf::finite_number(table.settings["half_seconds"], w);
  if (!(h > 0)) jf::fail(w, "must be positive");
  return h;
}

// the world the table was optimised in: the same character and base walk
void check_same_world(const ParamTable& source, const GridWorld& world, const std::string& path) {
  check_character(source.identity, world.identity, path);
  if (source.identity.base_walk_hash != world.identity.base_walk_hash)
    throw InputError(
        path, 0,
        "the table was optimised on another base walk (hash " + source.identity.base_walk_hash +
            "; this one: " + world.identity.base_walk_hash + "): pass it with --reference");
}

// With --resume, the table in --out and its record, checked to continue this pass; the table
// and record as they stand otherwise.
void resume_pass(const RefineArgs& a, const RobustnessSettings& settings,
                 const std::string& source_checksum, ParamTable& table, PassRecord& record) {
  if (!std::filesystem::exists(a.out)) return;
  if (!a.resume)
    throw InputError(a.out, 0, "exists: pass --resume to continue its pass, or remove it");
  table = read_param_table(a.out);
  record = pass_record_from(table, a.out);
  if (record.source_checksum != source_checksum)
    throw InputError(a.out, 0, "was refined from another table than " + a.params);
  if (record.settings != to_json(settings))
    throw InputError(a.out, 0,
                     "was refined with other settings: " + record.settings.dump() +
                         "; this run has " + to_json(settings).dump());
  std::fprintf(stderr, "resumed %s: %zu point(s) done\n", a.out.c_str(), record.points.size());
}

// the points of `order` not yet in `record`, each refined then appended and written
void refine_remaining(const std::vector<int>& order, const GridWorld& world,
                      const RobustnessSettings& settings, int threads, ParamTable& table,
                      PassRecord& record, const std::function<void()>& write) {
  std::set<int> done;
  for (const RefinedPoint& p : record.points) done.insert(p.grid_index);
  ThreadedEvaluator evaluator(world.problem, threads);
  std::fprintf(stderr, "refine: %zu point(s), %zu reference(s) each, %d thread(s)\n", order.size(),
               1 + settings.offsets.size(), evaluator.threads());
  int position = 0;
  for (const int i : order) {
    ++position;
    TablePoint& point = table.points[i];
    if (done.count(point.grid_index)) continue;
    const ModulationParams& p = point.effective_P;
    const RefinedPoint r =
        refine_point(point, evaluator, settings, [&](const RobustnessProgress& g) {
          std::fprintf(
              stderr,
              "point %d/%zu (grid %d, P=(%.3f, %.3f, %.3f)) iteration %d/%d: best sum E %.1f "
              "(theta* %.1f), %.2f evaluations/s\n",
              position, order.size(), g.grid_index, p.x, p.y, p.z, g.iteration, settings.iterations,
              g.best, g.start,
              g.seconds > 0 ? g.evaluations * (1 + settings.offsets.size()) / g.seconds : 0.0);
        });
    std::fprintf(stderr, "point %d/%zu: sum E %.1f -> %.1f, %s\n", position, order.size(),
                 r.E_robust_before, r.E_robust_after, r.replaced ? "replaced" : "theta* kept");
    record.points.push_back(r);
    write();
  }
}

// the result line: what the whole pass (resumed parts included) did
void print_refine_summary(const std::string& out, const PassRecord& record) {
  int replaced = 0;
  long evaluations = 0;
  double seconds = 0.0;
  for (const RefinedPoint& r : record.points) {
    replaced += r.replaced;
    evaluations += r.evaluations;
    seconds += r.seconds;
  }
  std::cout << nlohmann::json{{"table", out},
                              {"points_refined", record.points.size()},
                              {"replaced", replaced},
                              {"evaluations", evaluations},
                              {"seconds", seconds}}
                   .dump()
            << "\n";
}

void run_refine(const RefineArgs& a) {
  if (a.params.empty() || a.out.empty())
    throw InputError("refine", 0, "--params and --out are required");
  const RobustnessSettings settings = settings_for(a);
  const ParamTable source = read_param_table(a.params);
  if (source.settings.contains(kPassField))
    throw InputError(a.params, 0,
                     "the table has had a robustness pass already: refine the table it came from");
  const std::string source_checksum = to_json(source)["checksum"].get<std::string>();
  const GridWorld world = make_table_grid_world(
      source, a.reference, half_seconds_of(source, a.params), source.controller);
  check_same_world(source, world, a.params);

  // the table being refined and the record of what is done: a resumed pass's, or a new one
  ParamTable table = source;
  PassRecord record{to_json(settings), source_checksum, {}};
  resume_pass(a, settings, source_checksum, table, record);
  const auto write = [&] {
    table.settings[kPassField] = to_json(record);
    write_param_table(a.out, table);
  };
  write();
  refine_remaining(robustness_order(source, settings.radius_m), world, settings, a.threads, table,
                   record, write);
  print_refine_summary(a.out, record);
}

}  // namespace

void add_refine_command(CLI::App& app) {
  auto args = std::make_shared<RefineArgs>();
  auto* cmd = app.add_subcommand(
      "refine", "robustness pass: re-optimise a table's θ on nearby references too (CMA-ES)");
  cmd->add_option("--params", args->params, "the table to refine (kw optimize)")->required();
  cmd->add_option("--out", args->out, "the refined table to write")->required();
  cmd->add_option("--radius", args->radius,
                  "refine the points with |P| up to this, m, nearest first (default: all)");
  cmd->add_option("--also", args->also,
                  "offsets of the other references (x,y,z;...; default 5 mm along each axis)");
  cmd->add_option("--iterations", args->iterations, "CMA-ES generations per point (default 25)");
  cmd->add_option("--sigma", args->sigma, "initial CMA-ES step (default 0.05)");
  cmd->add_option("--seed", args->seed, "random seed (default 1)");
  cmd->add_option("--threads", args->threads, "evaluation threads (default: all)");
  cmd->add_option("--reference", args->reference,
                  "the base walk the table was optimised on (default data/base_walk.bvh)");
  cmd->add_flag("--resume", args->resume, "continue the pass in --out");
  cmd->callback([args] { run_refine(*args); });
}

}  // namespace kw::app

// kinectwalker report (--params TABLE | --checkpoint FILE) [--figure PNG] [--table-out FILE]
//                     [--json]
// What a grid optimisation made, as the paper reports it (Lee & Kwon 2017 §7): Table 1 (per stage
// of the 0.8 scaling, successes / points, hours, mean CMA-ES iterations) and the picture of the
// optimised parameter space. A checkpoint gives the same for a run still going, from the points
// it has finished; --table-out writes those points as a table that play and compare take, to try
// the blending before the run ends.
#include <iostream>
#include <memory>

#include "app/commands.h"
#include "core/error.h"
#include "core/json_fields.h"
#include "optimize/grid_optimizer.h"
#include "report/param_space_figure.h"
#include "report/stage_summary.h"

namespace kw::app {
namespace {

struct ReportArgs {
  std::string params, checkpoint, figure, table_out;
  bool json = false;
};

void run_report(const ReportArgs& args) {
  ParamTable table;
  nlohmann::json progress;  // a checkpoint's: where the run is
  std::string source;
  if (!args.params.empty()) {
    source = args.params;
    table = read_param_table(args.params);
  } else {
    source = args.checkpoint;
    const nlohmann::json j = read_grid_checkpoint(args.checkpoint);
    table = param_table_from_body(json_fields::member(j, {source, ""}, "table"), source, "table");
    const nlohmann::json& p = j.at("progress");
    progress = {{"position", p.at("position")},
                {"stage", p.at("stage")},
                {"generations", p.at("generations")},
                {"evaluations", p.at("evaluations")},
                {"hours", p.at("seconds").get<double>() / 3600.0}};
  }
  const RunSummary summary = summarise_run(table);
  if (!args.figure.empty()) {
    ParamSpaceFigure f;
    f.title = "Optimised parameter space, grid '" + table.grid.name +
              "': " + std::to_string(summary.points_done) + " of " +
              std::to_string(summary.grid_points) + " points, " +
              std::to_string(summary.initial_successes) + " succeeded at the requested P";
    if (table.settings.contains("success_E"))
      f.success_E = table.settings["success_E"].get<double>();
    if (table.settings.contains("failure_E"))
      f.failure_E = table.settings["failure_E"].get<double>();
    write_param_space_png(table, f, args.figure);
  }
  if (!args.table_out.empty()) write_param_table(args.table_out, table);
  nlohmann::json out = to_json(summary);
  out["source"] = source;
  if (!progress.is_null()) out["checkpoint_progress"] = progress;
  if (!args.figure.empty()) out["figure"] = args.figure;
  if (!args.table_out.empty()) out["table_out"] = args.table_out;
  if (!args.json) std::cout << stage_table_markdown(summary);
  std::cout << out.dump() << "\n";
}

}  // namespace

void add_report_command(CLI::App& app) {
  auto args = std::make_shared<ReportArgs>();
  auto* cmd = app.add_subcommand(
      "report", "Table 1 and the picture of the parameter space for a table or a checkpoint");
  auto* params = cmd->add_option("--params", args->params, "parameter table (kw optimize)");
  auto* checkpoint =
      cmd->add_option("--checkpoint", args->checkpoint, "a running optimisation's checkpoint");
  params->excludes(checkpoint);
  cmd->add_option("--figure", args->figure, "write the picture of the parameter space (PNG)");
  cmd->add_option("--table-out", args->table_out,
                  "write the points finished so far as a parameter table (for play, compare)");
  cmd->add_flag("--json", args->json, "print only the JSON line");
  cmd->callback([args] {
    if (args->params.empty() == args->checkpoint.empty())
      throw InputError("report", 0, "give one of --params TABLE or --checkpoint FILE");
    run_report(*args);
  });
}

}  // namespace kw::app

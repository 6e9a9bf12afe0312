// ./kw play: a person's poses — a file or live over the WebSocket — drive the biped in real time
// (docs/design.md §9–§10), optionally streamed to the browser viewer. The loop is the live
// library's (live/play_loop.h); this file reads the command line and prints the result.
#include "app/play_command.h"

#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/cli_util.h"
#include "app/commands.h"
#include "app/walk_setup.h"
#include "character/character.h"
#include "core/error.h"
#include "core/text_split.h"
#include "games/game_world.h"
#include "input/recording.h"
#include "live/file_source.h"
#include "live/play_loop.h"
#include "live/play_report.h"
#include "live/recording_catalog.h"
#include "motion/retarget.h"
#include "params/theta_file.h"
#include "performer/performance_script.h"

namespace kw::app {
namespace {

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) {
  g_stop = 1;
}

// "trunk,arms,knees", any subset, or "none"
PerformerCopy parse_copy(const std::string& text) {
  PerformerCopy c{false, false, false};
  if (text == "none") return c;
  for (const std::string_view part : split_fields(text, ',')) {
    if (part == "trunk")
      c.trunk = true;
    else if (part == "arms")
      c.arms = true;
    else if (part == "knees")
      c.knees = true;
    else
      throw InputError(
          "--copy", 0,
          "expected trunk, arms, knees (comma-separated) or none, got '" + std::string(part) + "'");
  }
  return c;
}

// the θ source in words, for the "controller:" line on stderr
std::string describe_controller(const PlayArgs& a, const ParamTable* table) {
  if (table) {
    long successful = 0;
    for (const TablePoint& p : table->points) successful += p.success;
    return "table " + a.params + " (" + std::to_string(successful) + " of " +
           std::to_string(table->points.size()) + " points successful)";
  }
  if (!a.theta.empty()) return "θ file " + a.theta;
  return std::filesystem::exists(default_theta_path())
             ? "baseline: the default θ file " + default_theta_path()
             : "baseline θ";
}

// the viewer and the pose WebSocket, if asked for (always for live input)
std::unique_ptr<WebServer> start_server(const PlayArgs& a) {
  if (a.input != "ws" && a.serve.empty()) return nullptr;
  WebServerConfig config;
  config.bind = parse_bind_address(a.serve.empty() ? "127.0.0.1:8080" : a.serve);
  config.web_root = a.web_root;
  std::unique_ptr<WebServer> server = WebServer::start(config);
  std::fprintf(stderr, "[kw] serving %s\n", server->url().c_str());
  if (a.print_url) {
    std::printf("viewer: %s (open it in a browser; Ctrl-C stops)\n", server->url().c_str());
    std::fflush(stdout);
  }
  return server;
}

// the loop's settings: frames to play (none: a file's length; live input and --loop go on until
// Ctrl-C), the pace, the viewer's choosers
PlayLoopOptions loop_options(const PlayArgs& a, const FileSource* file) {
  PlayLoopOptions o;
  o.pace.paced = !a.fast;
  const double seconds = a.seconds > 0.0 ? a.seconds : !file || a.loop ? 0.0 : file->duration_s();
  o.ticks = std::lround(seconds * kPoseRateHz);
  o.record = !a.record.empty();
  o.recordings = recording_catalog(a.recordings);
  o.loop_recordings = a.loop;
  o.games = game_choices();
  return o;
}

void print_result(const PlayArgs& a, const PlayController& c, const PlayLoop& loop) {
  nlohmann::json out = play_report_json(loop);
  out["input"] = a.input;
  out["controller"] = c.theta.parameterized() ? "parameterized"
                      : a.theta.empty()       ? "baseline"
                                              : "theta:" + a.theta;
  if (c.table) out["table"] = a.params;
  out["reference"] = play_walk_name(c, a.reference);
  out["controller_settings"] = to_json(controller_block_of(c.options.rollout));
  out["copy"] = a.copy;
  if (loop.world().rules) out["seed"] = a.seed;
  const PlayStats& s = loop.world().session->stats();
  if (!a.json)
    std::printf(
        "played %ld frames (%.1f s), %ld falls, upper body %.1f deg off, latency p99 %.3f ms\n",
        s.frames, s.frames / kPoseRateHz, s.falls, s.upper_body_error_deg(),
        out["latency_ms_p99"].get<double>());
  std::printf("%s\n", out.dump().c_str());
}

}  // namespace

PlayController make_play_controller(const PlayArgs& a, const Skeleton& skeleton) {
  PlayController c;
  const bool have_default = std::filesystem::exists(default_theta_path());
  // --baseline: the bare θ, the default θ file's (the hand-tuned baseline θ without it)
  const std::string theta_file = !a.theta.empty()             ? a.theta
                                 : a.baseline && have_default ? default_theta_path()
                                                              : "";
  if (!theta_file.empty()) {
    // the θ with the controller settings it was tuned under
    const ThetaFile file = read_theta_file(theta_file);
    c.theta = ThetaSource(file.theta);
    apply_controller_block(file.controller, c.options.rollout);
  }
  if (!a.params.empty()) {
    // the table with the controller it was optimised under
    c.table = std::make_shared<const ParamTable>(read_param_table_for(a.params, skeleton));
    apply_controller_block(c.table->controller, c.options.rollout);
    // the viewer's switch turns the table off for the bare default θ, under the same controller
    c.theta = have_default ? ThetaSource(c.table, read_theta_file(default_theta_path()).theta)
                           : ThetaSource(c.table);
  }
  c.options.copy = parse_copy(a.copy);
  return c;
}

std::shared_ptr<const ReferenceMotion> play_walk(const Skeleton& skeleton, const PlayController& c,
                                                 const std::string& reference) {
  return std::make_shared<const ReferenceMotion>(
      skeleton, c.table ? load_base_walk_for(skeleton, *c.table, reference)
                        : load_base_walk(skeleton, reference));
}

std::string play_walk_name(const PlayController& c, const std::string& reference) {
  return !reference.empty() ? reference
         : c.table          ? table_base_walk_path(c.table->identity)
                            : default_base_walk_path();
}

PlayArgs with_default_controller(PlayArgs args) {
  if (!args.params.empty() || args.baseline || !args.theta.empty()) return args;
  if (std::filesystem::exists(default_param_table_path()))
    args.params = default_param_table_path();
  else
    args.baseline = true;
  return args;
}

void run_play(const PlayArgs& args) {
  if (args.input.empty()) throw InputError("--input", 0, "give a file, routine:NAME or 'ws'");
  if (!args.params.empty() + args.baseline + !args.theta.empty() > 1)
    throw InputError("--params", 0, "use one of --params, --theta or --baseline");
  const PlayArgs a = with_default_controller(args);
  Skeleton skeleton = make_character();
  if (a.game != "none") parse_game(a.game);  // refuse an unknown name before any work
  const PlayController c = make_play_controller(a, skeleton);
  const auto walk = play_walk(skeleton, c, a.reference);
  std::fprintf(stderr, "[kw] controller: %s; walk: %s\n",
               describe_controller(a, c.table.get()).c_str(),
               play_walk_name(c, a.reference).c_str());
  std::unique_ptr<FileSource> file;
  if (a.input != "ws")
    file =
        open_performance_source(skeleton, a.input, parse_input_format(a.format, "--format"), a.loop,
                                parse_bvh_import_options(a.bvh_unit, a.bvh_up, a.bvh_map));
  const std::unique_ptr<WebServer> server = start_server(a);
  const auto make_world = [&](const std::string& game) {
    return make_game_world(skeleton, walk, c.theta, game, a.seed, c.options);
  };
  PlayLoopOptions options = loop_options(a, file.get());
  PlayLoop loop(skeleton, make_world, a.game, std::move(file), server.get(), std::move(options));
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  loop.run([] { return g_stop != 0; });
  if (!a.record.empty()) write_recording(a.record, loop.recorded());
  print_result(a, c, loop);
}

void add_play_command(CLI::App& app) {
  auto a = std::make_shared<PlayArgs>();
  auto* cmd = app.add_subcommand("play", "a person's poses (a file or live) drive the biped");
  cmd->add_option("--input", a->input,
                  "performance file, routine:NAME (" + join_fields(performance_names(), ", ") +
                      "), or 'ws' for live poses over the WebSocket")
      ->required();
  cmd->add_option("--format", a->format, "input format: " + input_format_names());
  cmd->add_option("--unit", a->bvh_unit,
                  "a BVH input's length unit (m, cm, mm, inch, cmu; guessed)");
  cmd->add_option("--up", a->bvh_up, "a BVH input's up axis, y or z (default: guessed)");
  cmd->add_option("--map", a->bvh_map, "a name table for a BVH input (docs/foundation.md)");
  cmd->add_option("--params", a->params,
                  "parameter table, θ blended at the person's P (default: the shipped " +
                      default_param_table_path() + ")");
  cmd->add_option("--theta", a->theta,
                  "one θ for every P (a kw tune output or the ten named gains, JSON)");
  cmd->add_flag("--baseline", a->baseline,
                "the bare θ for every P instead of the table: the default θ file (" +
                    default_theta_path() + ") with its controller");
  cmd->add_option("--reference", a->reference,
                  "the walk to walk, BVH (default: a table's own base walk, else "
                  "data/base_walk.bvh)");
  cmd->add_flag("--fast", a->fast, "as fast as possible (same results), not paced to the clock");
  cmd->add_option("--seconds", a->seconds, "play this long (default: the file's length)");
  cmd->add_flag("--loop", a->loop, "start the file over at its end");
  cmd->add_option("--record", a->record, "save the (cleaned) input frames as a recording");
  cmd->add_flag("--json", a->json, "print only the JSON result line");
  cmd->add_option(
      "--serve", a->serve,
      "serve the viewer and the pose WebSocket on HOST:PORT (default 127.0.0.1:8080 for ws)");
  cmd->add_option("--web-root", a->web_root, "the viewer's files");
  cmd->add_option("--game", a->game,
                  "play a demo game: stones or boxes (default none; docs: src/games/game.h)");
  cmd->add_option("--seed", a->seed, "the game's seed: its throws and pool sizes (default 1)");
  cmd->add_option("--copy", a->copy,
                  "what of the person the biped copies: trunk, arms, knees (comma-separated, "
                  "default all) or none; the rest follows the walk");
  cmd->add_option(
      "--recordings", a->recordings,
      "a folder of performance files the viewer may choose from (besides the routines)");
  cmd->callback([a] { run_play(*a); });
}

}  // namespace kw::app

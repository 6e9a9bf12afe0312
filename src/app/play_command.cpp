// ./kw play: a person's poses — a file or live over the WebSocket — drive the biped in real time
// (docs/design.md §9–§10), optionally streamed to the browser viewer.
#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <thread>

#include "app/cli_util.h"
#include "app/commands.h"
#include "app/play_command.h"
#include "app/walk_setup.h"
#include "character/character.h"
#include "character/mjcf.h"
#include "core/error.h"
#include "core/text_split.h"
#include "games/game_world.h"
#include "input/recording.h"
#include "kinematics/forward_kinematics.h"
#include "live/file_source.h"
#include "live/live_source.h"
#include "live/play_session.h"
#include "live/viewer_stream.h"
#include "motion/retarget.h"
#include "net/web_server.h"
#include "params/theta_file.h"
#include "performer/performance_script.h"
#include "sim/mujoco_model.h"

namespace kw::app {
namespace {

using Clock = std::chrono::steady_clock;

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) {
  g_stop = 1;
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(q * (v.size() - 1) + 0.5))];
}

constexpr const char* kRoutinePrefix = "routine:";

// a performance by its command-line name: a file, or "routine:NAME"
std::unique_ptr<FileSource> open_source(const Skeleton& skeleton, const std::string& input,
                                        InputFormat format, bool loop,
                                        const BvhImportOptions& bvh = {}) {
  if (input.rfind(kRoutinePrefix, 0) == 0) {
    const std::string name = input.substr(std::string(kRoutinePrefix).size());
    Performance p;
    try {
      p.frames = render_performance(skeleton, name);
    } catch (const std::invalid_argument& e) {
      throw InputError("--input", 0, e.what());
    }
    p.format = "routine";
    p.source = name;
    return std::make_unique<FileSource>(std::move(p), loop);
  }
  return std::make_unique<FileSource>(read_performance(input, format, bvh), loop);
}

// whether `name` may be sent in a control message (docs/protocol.md, "Names")
bool control_name(const std::string& name) {
  return !name.empty() && name.size() <= 64 && name[0] != '.' &&
         name.find_first_not_of(
             "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-.") ==
             std::string::npos;
}

// What the viewer's recording chooser offers: the routines by name, then the files of
// `folder` by file name.
std::map<std::string, std::string> recording_catalog(const std::string& folder) {
  std::map<std::string, std::string> out;
  for (const std::string& r : performance_names()) out[r] = kRoutinePrefix + r;
  if (folder.empty()) return out;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(folder, ec)) {
    const std::string name = e.path().filename().string();
    if (e.is_regular_file() && control_name(name) && name != "live") out[name] = e.path().string();
  }
  if (ec) throw InputError(folder, 0, "--recordings: " + ec.message());
  return out;
}

// The loop's pace over the last half second, for the viewer's status line.
class PaceMeter {
 public:
  void frame(Clock::time_point now) {
    if (frames_++ == 0) since_ = now;
    const double dt = std::chrono::duration<double>(now - since_).count();
    if (dt >= 0.5) {
      fps_ = (frames_ - 1) / dt;
      frames_ = 1;
      since_ = now;
    }
  }
  double fps() const { return fps_; }

 private:
  long frames_ = 0;
  Clock::time_point since_;
  double fps_ = 0.0;
};

// the θ source in words, for the "controller:" line on stderr
std::string describe_controller(const PlayArgs& a, const ParamTable* table) {
  if (table) {
    long successful = 0;
    for (const TablePoint& p : table->points) successful += p.success;
    return "table " + a.params + " (" + std::to_string(successful) + " of " +
           std::to_string(table->points.size()) + " points successful)";
  }
  return a.theta.empty() ? "baseline θ" : "θ file " + a.theta;
}

std::string join_names(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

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
  bool live = a.input == "ws";
  Skeleton skeleton = make_character();
  if (a.game != "none") parse_game(a.game);  // refuse an unknown name before any work
  auto walk = std::make_shared<const ReferenceMotion>(
      skeleton, load_motion_bvh(skeleton, std::string(KW_DATA_DIR) + "/base_walk.bvh"));
  ThetaSource theta;
  PlayOptions options;
  if (!a.theta.empty()) {
    // the θ with the controller settings it was tuned under
    const ThetaFile file = read_theta_file(a.theta);
    theta = ThetaSource(file.theta);
    apply_controller_block(file.controller, options.rollout);
  }
  std::shared_ptr<const ParamTable> table;
  if (!a.params.empty()) {
    // the table with the controller it was optimised under
    table = std::make_shared<const ParamTable>(read_param_table_for(a.params, skeleton));
    apply_controller_block(table->controller, options.rollout);
    theta = ThetaSource(table);
  }
  std::fprintf(stderr, "[kw] controller: %s\n", describe_controller(a, table.get()).c_str());
  options.copy = parse_copy(a.copy);
  GameWorld world = make_game_world(skeleton, walk, theta, a.game, a.seed, options);

  const InputFormat format = parse_input_format(a.format, "--format");
  std::unique_ptr<FileSource> file;
  if (!live)
    file = open_source(skeleton, a.input, format, a.loop,
                       parse_bvh_import_options(a.bvh_unit, a.bvh_up, a.bvh_map));
  const auto source_name = [&] {
    return live ? std::string("ws") : file->performance().format + ":" + file->performance().source;
  };
  std::unique_ptr<WebServer> server;
  if (live || !a.serve.empty()) {
    WebServerConfig config;
    config.bind = parse_bind_address(a.serve.empty() ? "127.0.0.1:8080" : a.serve);
    config.web_root = a.web_root;
    server = WebServer::start(config);
    std::fprintf(stderr, "[kw] serving %s\n", server->url().c_str());
    if (a.print_url) {
      std::printf("viewer: %s (open it in a browser; Ctrl-C stops)\n", server->url().c_str());
      std::fflush(stdout);
    }
  }
  const std::map<std::string, std::string> catalog = recording_catalog(a.recordings);
  ViewerStream viewer(skeleton, source_name());
  {
    std::vector<std::string> names;
    for (const auto& [name, path] : catalog) names.push_back(name);
    if (server) names.push_back("live");
    // the games; "none" ends one
    viewer.set_choices(std::move(names), {"none", "stones", "boxes"});
  }
  std::unique_ptr<LiveSource> live_source;
  if (server) live_source = std::make_unique<LiveSource>(*server);  // the viewer may switch to live

  // 0 ticks: no limit (live input and a looping file go on until Ctrl-C)
  const double seconds = a.seconds > 0.0 ? a.seconds : live || a.loop ? 0.0 : file->duration_s();
  const long ticks = static_cast<long>(std::lround(seconds * kPoseRateHz));
  const auto period = std::chrono::microseconds(static_cast<long>(1e6 / kPoseRateHz));
  std::vector<PersonFrame> recorded;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  const auto start = Clock::now();
  auto next_tick = start;
  PaceMeter pace;
  long states = 0;
  double stream_s = 0.0;  // wall time spent building and offering states (the viewer's cost)
  bool paused = false;
  const PersonFrame* input = nullptr;
  // the viewer's state: after each frame and halfway through it (60 Hz)
  const auto stream = [&] {
    if (!server) return;
    const auto t0 = Clock::now();
    if (world.game)
      viewer.set_game(game_name(world.game->kind()),
                      score_fields(world.game->kind(), world.game->score()),
                      state_objects(*world.game, world.session->walker().simulation()));
    else
      viewer.set_game("", {}, {});
    viewer.broadcast(*server, *world.session, input, paused);
    stream_s += std::chrono::duration<double>(Clock::now() - t0).count();
    ++states;
  };
  for (long k = 0; (ticks == 0 || k < ticks) && !g_stop;) {
    if (!a.fast) {
      // paced to the clock; after a stall (or a pause) the clock restarts rather than racing
      next_tick += period;
      const auto now = Clock::now();
      if (next_tick < now - 4 * period) next_tick = now;
      std::this_thread::sleep_until(next_tick);
    }
    if (server) {
      const ViewerRequests req = viewer.handle_commands(*server, *world.session, paused);
      for (const ControlCommand& c : req.fire)
        if (world.game) world.game->fire(c.fire_left ? Side::kLeft : Side::kRight);
      // a game chosen in the viewer: a fresh world with its pools
      if (req.game == "none" || req.game == "stones" || req.game == "boxes") {
        world.game.reset();  // the rules and the session first: they refer to the model
        world.session.reset();
        world = make_game_world(skeleton, walk, theta, req.game, a.seed, options);
      }
      if (req.recording == "live") {
        live = true;
        file.reset();
        world.session->recalibrate();
        viewer.set_source(source_name());
      } else if (auto it = catalog.find(req.recording); it != catalog.end()) {
        try {
          file = open_source(skeleton, it->second, InputFormat::kAuto, a.loop);
          live = false;
          world.session->recalibrate();
          viewer.set_source(source_name());
        } catch (const InputError& e) {
          std::fprintf(stderr, "[kw] recording %s: %s\n", req.recording.c_str(), e.what());
        }
      } else if (!req.recording.empty()) {
        std::fprintf(stderr, "[kw] no recording named '%s'\n", req.recording.c_str());
      }
      StreamStatus status;
      status.fps = paused ? 0.0 : pace.fps();
      status.realtime_factor = status.fps / kPoseRateHz;
      status.rejected = server->counters().messages_rejected;
      if (file) {
        const FrameSanitizerStats& f = file->sanitizer_stats();
        status.rejected += f.dropped_duplicate + f.dropped_out_of_order;
      }
      viewer.set_status(status);
    }
    if (paused) {
      // the state keeps streaming so that the viewer shows the pause; in --fast too, at the
      // clock's pace
      if (a.fast) std::this_thread::sleep_for(period);
      stream();
      continue;
    }
    input = nullptr;
    if (live) {
      input = live_source->next();
    } else {
      input = file->next();
      if (file->ended()) break;
    }
    if (input && !a.record.empty()) recorded.push_back(*input);
    if (world.game)
      world.game->tick(*world.session, input, stream);
    else
      world.session->tick(input, stream);
    stream();
    pace.frame(Clock::now());
    ++k;
  }
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();
  if (!a.record.empty()) write_recording(a.record, recorded);

  const PlaySession& session = *world.session;
  const PlayStats& s = session.stats();
  const double n = std::max<long>(1, s.frames);
  nlohmann::json out;
  out["input"] = a.input;
  out["controller"] = theta.parameterized() ? "parameterized"
                      : a.theta.empty()     ? "baseline"
                                            : "theta:" + a.theta;
  if (table) out["table"] = a.params;
  out["controller_settings"] = to_json(controller_block_of(options.rollout));
  out["copy"] = a.copy;
  out["frames"] = s.frames;
  out["seconds"] = s.frames / kPoseRateHz;
  out["falls"] = s.falls;
  out["calibrated"] = session.calibrated();
  if (session.calibration()) {
    out["calibration"] = {{"tilt_deg", session.calibration()->tilt_deg},
                          {"scale", session.calibration()->scale},
                          {"legs_tracked", session.calibration()->legs_tracked}};
  }
  out["upper_body_error_deg"] = s.upper_body_error_deg();
  out["pelvis_offset_error_m"] = s.pelvis_offset_error_m();
  out["P_mean"] = {s.p_sum.x / n, s.p_sum.y / n, s.p_sum.z / n};
  out["P_max"] = {s.p_abs_max.x, s.p_abs_max.y, s.p_abs_max.z};
  out["input_frames"] = s.input_frames;
  out["input_frames_reused"] = s.input_frames_reused;
  out["tracking_lost_frames"] = s.tracking_lost_frames;
  if (file) {
    const FrameSanitizerStats& f = file->sanitizer_stats();
    out["input_repairs"] = {{"gaps", f.gaps},
                            {"frames_missing", f.frames_missing},
                            {"duplicates", f.dropped_duplicate},
                            {"out_of_order", f.dropped_out_of_order},
                            {"joints_not_finite", f.joints_not_finite},
                            {"joints_absurd", f.joints_absurd},
                            {"joints_teleported", f.joints_teleported}};
    out["warnings"] = file->performance().warnings;
  }
  out["latency_ms_p50"] = percentile(s.latency_ms, 0.5);
  out["latency_ms_p99"] = percentile(s.latency_ms, 0.99);
  out["realtime_factor"] = wall > 0 ? (s.frames / kPoseRateHz) / wall : 0.0;
  out["wall_s"] = wall;
  if (world.game) {
    out["game"] = game_name(world.game->kind());
    for (const auto& [name, value] : score_fields(world.game->kind(), world.game->score()))
      if (name == "survival_s")
        out[name] = value;
      else if (name != "seconds" && name != "falls")
        out[name] = static_cast<long>(value);  // counts
    out["seed"] = a.seed;
  }
  if (!a.record.empty()) out["recorded_frames"] = recorded.size();
  if (server) {
    const NetCounters c = server->counters();
    out["viewer"] = {{"states", states},
                     {"stream_s", stream_s},
                     {"stream_share", wall > 0 ? stream_s / wall : 0.0},
                     {"states_sent", c.states_sent},
                     {"states_dropped", c.states_dropped},
                     {"clients_total", c.clients_total},
                     {"poses_received", c.poses_received},
                     {"commands_received", c.commands_received}};
  }
  if (!a.json)
    std::printf(
        "played %ld frames (%.1f s), %ld falls, upper body %.1f deg off, latency p99 %.3f ms\n",
        s.frames, s.frames / kPoseRateHz, s.falls, s.upper_body_error_deg(),
        out["latency_ms_p99"].get<double>());
  std::printf("%s\n", out.dump().c_str());
}

void add_play_command(CLI::App& app) {
  auto a = std::make_shared<PlayArgs>();
  auto* cmd = app.add_subcommand("play", "a person's poses (a file or live) drive the biped");
  cmd->add_option("--input", a->input,
                  "performance file, routine:NAME (" + join_names(performance_names()) +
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
  cmd->add_flag("--baseline", a->baseline, "the baseline θ for every P instead of the table");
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

// ./kw play: a person's poses — a file or live over the WebSocket — drive the biped in real time
// (DESIGN §9–§10), optionally streamed to the browser viewer; with --game, in one of the demo
// games (DESIGN §11, src/games/game.h), which the viewer can also switch.
#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <thread>

#include "app/cli_util.h"
#include "app/commands.h"
#include "app/walk_setup.h"
#include "character/character.h"
#include "character/mjcf.h"
#include "core/error.h"
#include "games/game.h"
#include "input/recording.h"
#include "kinematics/forward_kinematics.h"
#include "live/file_source.h"
#include "live/play_session.h"
#include "live/viewer_stream.h"
#include "motion/retarget.h"
#include "net/web_server.h"
#include "sim/mujoco_model.h"

namespace kw::app {
namespace {

using Clock = std::chrono::steady_clock;

struct PlayArgs {
  std::string input;
  std::string format = "auto";
  std::string params;
  bool baseline = false;
  bool fast = false;
  double seconds = 0.0;
  bool loop = false;
  std::string record;
  bool json = false;
  std::string serve;
  std::string web_root = std::string(KW_DATA_DIR) + "/../web";
  std::string game = "none";
  unsigned seed = 1;
};

// What --game and the viewer's game command choose: the model (with the game's pools), the live
// session on it and the game's rules.
struct PlayWorld {
  std::unique_ptr<GameModel> game_model;  // null without a game
  ModelPtr model;
  std::unique_ptr<PlaySession> session;
  std::unique_ptr<Game> game;
};

PlayWorld make_play_world(const Skeleton& skeleton, std::shared_ptr<const ReferenceMotion> walk,
                          const ThetaSource& theta, const std::string& game, unsigned seed) {
  PlayWorld w;
  if (game == "none") {
    w.model = load_model(make_mjcf(skeleton));
  } else {
    GameModelOptions gmo;
    gmo.seed = seed;
    w.game_model = std::make_unique<GameModel>(make_game_model(skeleton, parse_game(game), gmo));
    w.model = load_model(make_mjcf(skeleton, w.game_model->mjcf));
  }
  w.session = std::make_unique<PlaySession>(skeleton, w.model.get(), walk, theta);
  if (w.game_model) {
    GameOptions go;
    go.seed = seed;
    w.game = std::make_unique<Game>(*w.game_model, w.model.get(), go);
  }
  return w;
}

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) {
  g_stop = 1;
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(q * (v.size() - 1) + 0.5))];
}

void run_play(const PlayArgs& a) {
  if (a.input.empty()) throw InputError("--input", 0, "give a file or 'ws'");
  const bool live = a.input == "ws";
  if (!a.params.empty() && a.baseline)
    throw InputError("--params", 0, "use --params or --baseline, not both");
  if (a.game != "none") parse_game(a.game);  // refuse an unknown name before any work
  Skeleton skeleton = make_character();
  auto walk = std::make_shared<const ReferenceMotion>(
      skeleton, load_motion_bvh(skeleton, std::string(KW_DATA_DIR) + "/base_walk.bvh"));
  ThetaSource theta;
  if (!a.params.empty())
    theta =
        ThetaSource(std::make_shared<const ParamTable>(read_param_table_for(a.params, skeleton)));
  PlayWorld world = make_play_world(skeleton, walk, theta, a.game, a.seed);

  std::unique_ptr<FileSource> file;
  if (!live)
    file = std::make_unique<FileSource>(a.input, parse_input_format(a.format, "--format"), a.loop);
  std::unique_ptr<WebServer> server;
  if (live || !a.serve.empty()) {
    WebServerConfig config;
    config.bind = parse_bind_address(a.serve.empty() ? "127.0.0.1:8080" : a.serve);
    config.web_root = a.web_root;
    server = WebServer::start(config);
    std::fprintf(stderr, "[kw] serving %s\n", server->url().c_str());
  }
  ViewerStream viewer(skeleton, live ? "ws" : file->performance().format + ":" + a.input);

  const double seconds = a.seconds > 0.0 ? a.seconds : live ? 1e9 : file->duration_s();
  const long ticks = static_cast<long>(std::lround(seconds * kPoseRateHz));
  std::vector<PersonFrame> recorded;
  FrameSanitizer live_cleaner;
  std::vector<SanitizedFrame> cleaned;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  const auto start = Clock::now();
  bool paused = false;
  for (long k = 0; k < ticks && !g_stop; ++k) {
    if (!a.fast)
      std::this_thread::sleep_until(
          start + std::chrono::microseconds(static_cast<long>(k * 1e6 / kPoseRateHz)));
    if (server) {
      std::vector<ControlCommand> for_loop;
      viewer.handle_commands(*server, *world.session, paused, &for_loop);
      for (const ControlCommand& c : for_loop) {
        if (c.kind == ControlKind::kFire && world.game)
          world.game->fire(c.fire_left ? Side::kLeft : Side::kRight);
        // a game chosen in the viewer: a fresh world with its pools
        if (c.kind == ControlKind::kGame &&
            (c.name == "none" || c.name == "stones" || c.name == "boxes")) {
          world.game.reset();  // the rules and the session first: they refer to the model
          world.session.reset();
          world = make_play_world(skeleton, walk, theta, c.name, a.seed);
        }
      }
    }
    if (paused) {
      --k;
      continue;
    }
    const PersonFrame* input = nullptr;
    if (live) {
      ReceivedPose received;
      cleaned.clear();
      if (server->take_pose(&received)) live_cleaner.push(received.frame, cleaned);
      for (auto it = cleaned.rbegin(); it != cleaned.rend(); ++it)
        if (!it->missing) {
          input = &it->frame;
          break;
        }
    } else {
      input = file->next();
      if (file->ended()) break;
    }
    if (input && !a.record.empty()) recorded.push_back(*input);
    if (world.game)
      world.game->tick(*world.session, input);
    else
      world.session->tick(input);
    if (server) {
      if (world.game)
        viewer.set_game(game_name(world.game->kind()),
                        score_fields(world.game->kind(), world.game->score()),
                        state_objects(*world.game, world.session->walker().simulation()));
      else
        viewer.set_game("", {}, {});
      viewer.broadcast(*server, *world.session, input, paused);
    }
  }
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();
  if (!a.record.empty()) write_recording(a.record, recorded);

  const PlaySession& session = *world.session;
  const PlayStats& s = session.stats();
  const double n = std::max<long>(1, s.frames);
  nlohmann::json out;
  out["input"] = a.input;
  out["controller"] = theta.parameterized() ? "parameterized" : "baseline";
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
  if (world.game) {
    out["game"] = game_name(world.game->kind());
    for (const auto& [name, value] : score_fields(world.game->kind(), world.game->score()))
      if (name == "survival_s")
        out[name] = value;
      else if (name != "seconds" && name != "falls")
        out[name] = static_cast<long>(value);  // counts
    out["seed"] = a.seed;
  }
  out["latency_ms_p50"] = percentile(s.latency_ms, 0.5);
  out["latency_ms_p99"] = percentile(s.latency_ms, 0.99);
  out["realtime_factor"] = wall > 0 ? (s.frames / kPoseRateHz) / wall : 0.0;
  out["wall_s"] = wall;
  if (!a.record.empty()) out["recorded_frames"] = recorded.size();
  if (!a.json)
    std::printf(
        "played %ld frames (%.1f s), %ld falls, upper body %.1f deg off, latency p99 %.3f ms\n",
        s.frames, s.frames / kPoseRateHz, s.falls, s.upper_body_error_deg(),
        out["latency_ms_p99"].get<double>());
  std::printf("%s\n", out.dump().c_str());
}

}  // namespace

void add_play_command(CLI::App& app) {
  auto a = std::make_shared<PlayArgs>();
  auto* cmd = app.add_subcommand("play", "a person's poses (a file or live) drive the biped");
  cmd->add_option("--input", a->input,
                  "performance file, or 'ws' for live poses over the WebSocket")
      ->required();
  cmd->add_option("--format", a->format, "input format: " + input_format_names());
  cmd->add_option("--params", a->params, "parameter table (θ blended at the person's P)");
  cmd->add_flag("--baseline", a->baseline,
                "the baseline θ for every P (the default without --params)");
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
  cmd->callback([a] { run_play(*a); });
}

}  // namespace kw::app

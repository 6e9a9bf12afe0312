// kinectwalker render [walk options] [--seconds S] [--frames N] --out FILE.png
// Simulates like `walk`, then draws the walk offscreen with MuJoCo's renderer: a contact sheet
// (PNG) and, where ffmpeg is installed, an MP4 beside it (FILE.mp4).
// With --performance NAME it draws one of the project's scripted routines instead (no
// simulation: the character posed as the performer, seen from the front like a webcam would) —
// the person in the browser tests' fake webcam video.
// With --game stones|boxes [--seed N] it plays the game with the scripted player
// (games/game_player.h) and draws the one frame with the most objects in play near the character,
// θ as `play --game` chooses it.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "app/cli_util.h"
#include "app/commands.h"
#include "app/play_command.h"
#include "app/walk_setup.h"
#include "character/character.h"
#include "character/mjcf.h"
#include "core/error.h"
#include "core/text_split.h"
#include "games/game_player.h"
#include "games/game_world.h"
#include "live/file_source.h"
#include "live/play_loop.h"
#include "motion/retarget.h"
#include "performer/performance_script.h"
#include "render/image_io.h"
#include "render/person_colours.h"
#include "render/renderer.h"

namespace kw::app {
namespace {

struct RenderArgs {
  WalkArgs walk;
  std::string out = "out/walk.png";
  int sheet_frames = 12;  // pictures in the contact sheet
  int width = 480, height = 360;
  bool video = true;
  std::string performance;          // a routine (performer/performance_script.h) instead of a walk
  double from_s = 0.0, to_s = 0.0;  // its part to draw; to 0: to its end
  std::string game;                 // a demo game instead of the walk
  std::string play;                 // a performance file the biped copies (the live loop)
  unsigned seed = 1;
};

void create_parent_folder(const std::string& file) {
  const auto parent = std::filesystem::path(file).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
}

// The routine's poses at 30 Hz, frontal, as a contact sheet and an MP4.
void run_render_performance(const RenderArgs& a) {
  const Skeleton sk = make_character();
  ModelPtr model = load_model(make_mjcf(sk));
  std::vector<PerformanceKey> keys;
  try {
    keys = performance_keys(a.performance);
  } catch (const std::invalid_argument& e) {
    throw InputError("--performance", 0, e.what());
  }
  // dressed like a person, so that a pose estimator takes it for one
  dress_as_person(model.get());
  RenderOptions ro = default_render_options();
  ro.width = a.width;
  ro.height = a.height;
  ro.azimuth = 180.0;  // from straight ahead, as a webcam in front of the person
  ro.elevation = -5.0;
  ro.distance = 3.0;
  ro.lookat_height = 1.0;
  OffscreenRenderer renderer(model.get(), ro);
  const double to = a.to_s > 0.0 ? a.to_s : keys.back().t;
  const std::vector<std::vector<double>> qpos =
      performance_qpos(sk, model.get(), keys, a.from_s, to);
  if (qpos.empty()) throw InputError("--from", 0, "need 0 <= --from <= --to");
  std::vector<Image> frames;
  for (const std::vector<double>& q : qpos) frames.push_back(renderer.render_qpos(q));
  create_parent_folder(a.out);
  const int n = std::max(1, a.sheet_frames);
  std::vector<Image> picked;
  for (int i = 0; i < n; ++i)
    picked.push_back(frames[std::min(frames.size() - 1, i * frames.size() / n)]);
  write_png(contact_sheet(picked, std::min(n, 4), 4), a.out);
  std::printf("%s, %.2f..%.2f s: %zu frames; contact sheet %s\n", a.performance.c_str(), a.from_s,
              to, frames.size(), a.out.c_str());
  if (a.video && ffmpeg_available()) {
    const std::string mp4 = std::filesystem::path(a.out).replace_extension(".mp4").string();
    encode_mp4(frames, kPoseRateHz, mp4);
    std::printf("video: %s (%zu frames at 30 Hz)\n", mp4.c_str(), frames.size());
  }
}

// the θ source of the walk options, as play takes it
PlayArgs play_args(const RenderArgs& a) {
  PlayArgs args;
  args.params = a.walk.params;
  args.theta = a.walk.theta_file;
  args.baseline = a.walk.baseline;
  return args;
}

void render_game(const RenderArgs& a) {
  const Skeleton skeleton = make_character();
  const GameKind kind = parse_game(a.game);
  // θ as play --game chooses it (the shipped table unless --baseline, --params or --theta)
  const PlayController c = make_play_controller(with_default_controller(play_args(a)), skeleton);
  std::unique_ptr<PlayWorld> world = make_game_world(
      skeleton, play_walk(skeleton, c, a.walk.reference), c.theta, a.game, a.seed, c.options);
  const Game& game = *game_of(*world);
  const double seconds = a.walk.seconds > 0 ? a.walk.seconds : 8.0;
  const BusiestFrame best =
      play_to_busiest_frame(*world, game_player_frames(skeleton, kind, seconds));
  RenderOptions ro = default_render_options();
  ro.width = a.width;
  ro.height = a.height;
  ro.distance = 4.5;
  OffscreenRenderer renderer(world->model.get(), ro);
  create_parent_folder(a.out);
  write_png(renderer.render_qpos(best.qpos), a.out);
  const GameScore& s = game.score();
  std::printf("%s: %.1f s, %ld thrown, %ld hits, %ld falls, %ld shots; %d objects near: %s\n",
              a.game.c_str(), s.seconds, s.spawned, s.hits, s.falls, s.shots, best.objects_near,
              a.out.c_str());
}

// The contact sheet of `qpos` (every frame), and an MP4 of all of them where ffmpeg is installed.
void draw_frames(const mjModel* model, const std::vector<std::vector<double>>& qpos,
                 const RenderArgs& a, const std::string& summary) {
  RenderOptions ro = default_render_options();
  ro.width = a.width;
  ro.height = a.height;
  OffscreenRenderer renderer(model, ro);
  if (qpos.empty()) throw std::runtime_error("nothing to render: no frame ran");
  const auto draw = [&](const std::vector<double>& q) { return renderer.render_qpos(q); };
  // every frame for the video; without one, only the contact sheet's
  std::vector<Image> frames;
  if (a.video && ffmpeg_available())
    for (const std::vector<double>& q : qpos) frames.push_back(draw(q));
  std::vector<Image> picked;
  const int n = std::max(1, a.sheet_frames);
  for (int i = 0; i < n; ++i) {
    const size_t k = std::min<size_t>(qpos.size() - 1, i * qpos.size() / n);
    picked.push_back(frames.empty() ? draw(qpos[k]) : frames[k]);
  }
  create_parent_folder(a.out);
  write_png(contact_sheet(picked, std::min(n, 4), 4), a.out);
  std::printf("%s; contact sheet of %d frames: %s\n", summary.c_str(), n, a.out.c_str());
  if (a.video) {
    const std::string mp4 = std::filesystem::path(a.out).replace_extension(".mp4").string();
    if (!frames.empty()) {
      encode_mp4(frames, 30.0, mp4);
      std::printf("video: %s (%zu frames at 30 Hz)\n", mp4.c_str(), frames.size());
    } else {
      std::printf("no video: ffmpeg is not installed\n");
    }
  }
}

// The biped copying a performance file through the play loop, frame by frame; θ as play
// chooses it (the shipped table unless --baseline, --params or --theta).
void render_play(const RenderArgs& a) {
  PlayArgs args = play_args(a);
  args.input = a.play;
  const Skeleton skeleton = make_character();
  const PlayController c = make_play_controller(with_default_controller(args), skeleton);
  const auto walk = play_walk(skeleton, c, a.walk.reference);
  // every frame of the file once, the last too: a looping source stops only at the ticks
  auto file = open_performance_source(skeleton, a.play, InputFormat::kAuto, /*loop=*/true);
  PlayLoopOptions o;
  o.pace.paced = false;
  o.ticks = std::lround(file->duration_s() * kPoseRateHz);
  if (a.walk.seconds > 0) o.ticks = std::min(o.ticks, std::lround(a.walk.seconds * kPoseRateHz));
  if (o.ticks == 0) throw std::runtime_error("nothing to render: no frame ran");
  const auto make_world = [&](const std::string&) {
    return make_play_world(skeleton, walk, c.theta, c.options);
  };
  PlayLoop loop(skeleton, make_world, "none", std::move(file), nullptr, o);
  std::vector<std::vector<double>> qpos;
  loop.after_tick = [&](long, double) {
    const Eigen::VectorXd q = loop.world().session->walker().simulation().qpos();
    qpos.emplace_back(q.data(), q.data() + q.size());
  };
  loop.run();
  const PlayStats& s = loop.world().session->stats();
  char summary[512];
  std::snprintf(summary, sizeof summary, "%s: %zu frames, %ld falls, upper body %.1f deg off",
                a.play.c_str(), qpos.size(), s.falls, s.upper_body_error_deg());
  draw_frames(loop.world().model.get(), qpos, a, summary);
}

void run_render(const RenderArgs& a) {
  if (!a.game.empty()) return render_game(a);
  if (!a.performance.empty()) return run_render_performance(a);
  if (!a.play.empty()) return render_play(a);
  WalkSetup w = make_walk_setup(a.walk);
  RolloutOptions o = w.rollout;
  o.seconds = a.walk.seconds > 0 ? a.walk.seconds : 6.0;
  o.record_every_frames = 1;
  const RolloutResult r = run_rollout(w.skeleton, w.model.get(), w.reference, w.theta, o);
  char summary[512];
  std::snprintf(summary, sizeof summary, "%s: %s after %.2f s, %.2f m", w.reference_name.c_str(),
                r.fell ? "FELL" : "walking", r.seconds, r.distance_m);
  draw_frames(w.model.get(), r.qpos, a, summary);
}

}  // namespace

void add_render_command(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  auto* cmd = app.add_subcommand("render",
                                 "simulate a walk and draw it offscreen (PNG contact sheet, MP4)");
  add_walk_options(cmd, args->walk);
  cmd->add_option("--seconds", args->walk.seconds, "simulated time (default 6 s)");
  cmd->add_option("--out", args->out,
                  "contact sheet PNG (default out/walk.png); the MP4 goes beside it");
  cmd->add_option("--frames", args->sheet_frames, "pictures in the contact sheet (default 12)");
  cmd->add_option("--width", args->width, "frame width in pixels (default 480)");
  cmd->add_option("--height", args->height, "frame height in pixels (default 360)");
  cmd->add_flag("!--no-video", args->video, "skip the MP4");
  cmd->add_option("--performance", args->performance,
                  "draw a scripted routine (posed, not simulated) from the front instead: " +
                      join_fields(performance_names(), ", "));
  cmd->add_option("--from", args->from_s, "with --performance: start time, s");
  cmd->add_option("--to", args->to_s, "with --performance: end time, s (default: its end)");
  cmd->add_option("--game", args->game,
                  "draw a demo game (stones or boxes) played by the scripted player: one PNG");
  cmd->add_option("--seed", args->seed, "the game's seed (default 1)");
  cmd->add_option(
      "--play", args->play,
      "draw the biped copying a performance file (the play loop; θ as play chooses it)");
  cmd->callback([args] { run_render(*args); });
}

}  // namespace kw::app

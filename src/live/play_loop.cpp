#include "live/play_loop.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <thread>
#include <utility>

#include "core/error.h"
#include "live/file_source.h"

namespace kw {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

PlayLoop::PlayLoop(const Skeleton& skeleton, WorldFactory make_world, const std::string& game,
                   std::unique_ptr<PoseSource> source, WebServer* server, PlayLoopOptions options)
    : skeleton_(skeleton),
      make_world_(std::move(make_world)),
      world_(make_world_(game)),
      source_(std::move(source)),
      server_(server),
      options_(std::move(options)),
      clock_(options_.pace) {
  if (!source_ && !server_) throw std::invalid_argument("PlayLoop: live input needs a server");
  if (!source_) live_ = std::make_unique<LiveSource>(*server_);
  if (!server_) return;
  viewer_ = std::make_unique<ViewerStream>(skeleton_, current().name());
  if (options_.recordings.empty() && options_.games.empty()) return;
  std::vector<std::string> names;
  for (const auto& [name, path] : options_.recordings) names.push_back(name);
  names.push_back("live");
  viewer_->set_choices(std::move(names), options_.games);
}

void PlayLoop::run(const std::function<bool()>& stop) {
  const auto start = Clock::now();
  clock_.start(start);
  for (long k = 0; (options_.ticks == 0 || k < options_.ticks) && !(stop && stop());) {
    clock_.wait();
    const auto t0 = Clock::now();
    if (before_tick) before_tick(*world_->session);
    if (viewer_) handle_viewer();
    if (paused_) {
      // the state keeps streaming so that the viewer shows the pause; unpaced too, at the clock's
      // pace
      if (!clock_.paced()) std::this_thread::sleep_for(clock_.period());
      stream();
      continue;
    }
    input_ = current().next();
    if (current().ended()) break;
    if (input_ && options_.record) recorded_.push_back(*input_);
    step();
    if (after_tick) after_tick(k, 1e3 * seconds_since(t0));
    ++k;
  }
  stats_.wall_s = seconds_since(start);
  stats_.late_ticks = clock_.late_ticks();
}

// one frame of the world, the viewer's states halfway through it and after it
void PlayLoop::step() {
  std::function<void()> mid_frame;
  if (options_.mid_frame_states) mid_frame = [this] { stream(); };
  if (world_->rules)
    world_->rules->tick(*world_->session, input_, mid_frame);
  else
    world_->session->tick(input_, mid_frame);
  stream();
  ++stats_.ticks;
  // the pace over the last half second
  const auto now = Clock::now();
  if (pace_frames_++ == 0) pace_since_ = now;
  const double dt = std::chrono::duration<double>(now - pace_since_).count();
  if (dt >= 0.5) {
    fps_ = (pace_frames_ - 1) / dt;
    pace_frames_ = 1;
    pace_since_ = now;
  }
}

void PlayLoop::handle_viewer() {
  const ViewerRequests req = viewer_->handle_commands(*server_, *world_->session, paused_);
  for (const ControlCommand& c : req.fire)
    if (world_->rules) world_->rules->fire(c.fire_left ? Side::kLeft : Side::kRight);
  // a game chosen in the viewer: a fresh world with its pools (the old one gone first: its
  // session refers to its model)
  if (std::find(options_.games.begin(), options_.games.end(), req.game) != options_.games.end()) {
    world_.reset();
    world_ = make_world_(req.game);
  }
  if (!req.recording.empty()) switch_recording(req.recording);
  StreamStatus status;
  status.fps = paused_ ? 0.0 : fps_;
  status.realtime_factor = status.fps / kPoseRateHz;
  status.rejected = server_->counters().messages_rejected + current().rejected();
  viewer_->set_status(status);
}

void PlayLoop::switch_recording(const std::string& name) {
  if (name == "live") {
    source_.reset();
    if (!live_) live_ = std::make_unique<LiveSource>(*server_);
  } else if (auto it = options_.recordings.find(name); it != options_.recordings.end()) {
    try {
      source_ = open_performance_source(skeleton_, it->second, InputFormat::kAuto,
                                        options_.loop_recordings);
    } catch (const InputError& e) {
      std::fprintf(stderr, "[kw] recording %s: %s\n", name.c_str(), e.what());
      return;
    }
  } else {
    std::fprintf(stderr, "[kw] no recording named '%s'\n", name.c_str());
    return;
  }
  input_ = nullptr;  // the old source's frame is gone
  world_->session->recalibrate();
  viewer_->set_source(current().name());
}

// the viewer's state now
void PlayLoop::stream() {
  if (!viewer_) return;
  const auto t0 = Clock::now();
  const PlayRules* rules = world_->rules.get();
  if (rules)
    viewer_->set_game(rules->name(), rules->score(),
                      rules->objects(world_->session->walker().simulation()));
  else
    viewer_->set_game("", {}, {});
  viewer_->broadcast(*server_, *world_->session, input_, paused_);
  stats_.stream_s += seconds_since(t0);
  ++stats_.states;
}

}  // namespace kw

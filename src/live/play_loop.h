// The paced play loop (docs/design.md §9–§11) that `kw play`, `kw demo`, `kw soak`, `kw render
// --play` and the games all run: per 30 Hz tick it waits for the clock, applies what the viewer
// asked for (pause, reset, push, controller switch, fire; a recording or a game, which switch the
// source or rebuild the world), takes the source's next frame and steps the world (through the
// game's rules, if any), streaming the state to the viewer halfway through the frame and after
// it. It ends after `ticks` frames, when a file source ends, or when `stop` says so.
#pragma once

#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "live/live_source.h"
#include "live/pace_clock.h"
#include "live/play_world.h"
#include "live/pose_source.h"
#include "live/viewer_stream.h"
#include "net/web_server.h"

namespace kw {

struct PlayLoopOptions {
  PaceOptions pace;     // paced to the clock, or (pace.paced false) as fast as possible
  long ticks = 0;       // frames to play; 0: until the source ends (live input never does) or stop
  bool record = false;  // keep the input frames (recorded())
  bool mid_frame_states = true;  // the viewer's state halfway through each frame too (60 Hz)
  // the viewer's recording chooser: name → what open_performance_source takes (recording_catalog.h)
  std::map<std::string, std::string> recordings;
  bool loop_recordings = false;    // a recording chosen in the viewer starts over at its end
  std::vector<std::string> games;  // the viewer's game chooser ("none" ends a game); empty: none
};

struct PlayLoopStats {
  long ticks = 0;         // frames played (paused ticks not counted)
  long states = 0;        // viewer states built and offered
  double stream_s = 0.0;  // wall time spent on them (the viewer's cost), s
  double wall_s = 0.0;    // the loop's wall time, s
  long late_ticks = 0;    // ticks begun more than a period late (PaceClock)
};

class PlayLoop {
 public:
  // a fresh world for a game's name ("none": the plain play world), e.g. make_game_world
  using WorldFactory = std::function<std::unique_ptr<PlayWorld>(const std::string& game)>;

  // Plays `game`'s world (from make_world) from `source`; a null source: the poses over the
  // WebSocket. `server` (null: no viewer, no WebSocket) must outlive the loop. Throws
  // std::invalid_argument for live input without a server.
  PlayLoop(const Skeleton& skeleton, WorldFactory make_world, const std::string& game,
           std::unique_ptr<PoseSource> source, WebServer* server, PlayLoopOptions options = {});

  // Runs until the loop ends (see above); `stop` is asked once a tick.
  void run(const std::function<bool()>& stop = {});

  // called each tick after the clock and before anything else (the soak's faults)
  std::function<void(PlaySession& session)> before_tick;
  // called after each played tick: its index from 0, and its time from the clock to the last
  // state, ms
  std::function<void(long tick, double step_ms)> after_tick;

  const PlayWorld& world() const { return *world_; }
  PlayWorld& world() { return *world_; }
  // what plays now (at the end: what played last)
  const PoseSource& source() const { return source_ ? *source_ : *live_; }
  bool live() const { return !source_; }
  const WebServer* server() const { return server_; }  // null: no viewer
  // the input frames played, when options.record
  bool records() const { return options_.record; }
  const std::vector<PersonFrame>& recorded() const { return recorded_; }
  const PlayLoopStats& stats() const { return stats_; }

 private:
  using Clock = std::chrono::steady_clock;

  PoseSource& current() { return source_ ? *source_ : *live_; }
  void handle_viewer();
  void switch_recording(const std::string& name);
  void stream();
  void step();

  const Skeleton& skeleton_;
  WorldFactory make_world_;
  std::unique_ptr<PlayWorld> world_;
  std::unique_ptr<PoseSource> source_;  // null: live_
  std::unique_ptr<LiveSource> live_;    // made when first needed
  WebServer* server_;
  PlayLoopOptions options_;
  PaceClock clock_;
  std::unique_ptr<ViewerStream> viewer_;  // with a server
  const PersonFrame* input_ = nullptr;    // this tick's frame (the last one while paused)
  bool paused_ = false;
  std::vector<PersonFrame> recorded_;
  PlayLoopStats stats_;
  // the loop's pace over the last half second, for the viewer's status line
  long pace_frames_ = 0;
  Clock::time_point pace_since_;
  double fps_ = 0.0;
};

}  // namespace kw

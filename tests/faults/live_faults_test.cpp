// The live loop (PlaySession fed by LiveSource from a real WebServer, as ./kw play --input ws)
// under faults: hostile clients (floods, oversized and binary messages, a client vanishing
// mid-message, several at once) while the loop keeps its 30 Hz frames of 30 physics steps (the
// 900 Hz pace) and the server stays up; a source that stalls for seconds and then bursts; a
// simulation driven to NaN, reported as a fall, reset, and play going on.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <limits>
#include <memory>
#include <thread>

#include "character/character.h"
#include "character/mjcf.h"
#include "live/live_source.h"
#include "live/play_session.h"
#include "live/viewer_stream.h"
#include "motion/retarget.h"
#include "net/pose_message.h"
#include "net/raw_ws_client.h"
#include "net/web_server.h"
#include "performer/performance_script.h"
#include "sim/mujoco_model.h"

namespace kw {
namespace {

using Clock = std::chrono::steady_clock;

struct World {
  Skeleton sk = make_character();
  ModelPtr model = load_model(make_mjcf(sk));
  std::shared_ptr<const ReferenceMotion> walk = std::make_shared<const ReferenceMotion>(
      // the surging base walk: the walk the baseline θ these tests play with was tuned on
      sk, load_motion_bvh(sk, std::string(KW_DATA_DIR) + "/base_walk_surging.bvh"));
  std::vector<PersonFrame> wave = render_performance(sk, "wave");
};

World& world() {
  static World w;
  return w;
}

// the frame's joints alone, at time t (the reader takes every joint as tracked)
std::string pose_message(PersonFrame f, double t) {
  f.time_s = t;
  return write_pose_message(f, {.tracking = false, .orientations = false, .hands = false});
}

// The live loop as ./kw play runs it, paced at 30 Hz for `ticks` frames; records how it kept
// its pace.
struct LoopRun {
  long late_ticks = 0;  // started more than one frame late
  double worst_step_ms = 0.0;
  double wall_s = 0.0;
};
LoopRun run_loop(WebServer& server, PlaySession& session, LiveSource& live, long ticks,
                 const std::function<void(long)>& each_tick = {}) {
  ViewerStream viewer(world().sk, "ws");
  LoopRun r;
  bool paused = false;
  const auto start = Clock::now();
  for (long k = 0; k < ticks; ++k) {
    const auto due = start + std::chrono::microseconds(static_cast<long>(k * 1e6 / kPoseRateHz));
    if (Clock::now() > due + std::chrono::microseconds(static_cast<long>(1e6 / kPoseRateHz)))
      ++r.late_ticks;
    std::this_thread::sleep_until(due);
    const auto t0 = Clock::now();
    if (each_tick) each_tick(k);
    viewer.handle_commands(server, session, paused);
    const PersonFrame* input = live.next();
    session.tick(input);
    viewer.broadcast(server, session, input, paused);
    r.worst_step_ms = std::max(
        r.worst_step_ms, std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }
  r.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  return r;
}

std::unique_ptr<WebServer> start_server() {
  WebServerConfig config;
  config.bind.port = 0;
  return WebServer::start(config);
}

// a well-behaved client: the wave at 30 Hz from its own thread, until told to stop; with
// `stall`, silent between stall_from_s and stall_to_s, then everything held back at once
class PerformerClient {
 public:
  PerformerClient(int port, double stall_from_s = -1, double stall_to_s = -1)
      : thread_([=, this] {
          RawWsClient c;
          if (!c.connect(port)) return;
          const auto start = Clock::now();
          for (int i = 0; !stop_; ++i) {
            std::this_thread::sleep_until(
                start + std::chrono::microseconds(static_cast<long>(i * 1e6 / kPoseRateHz)));
            const double t = i / kPoseRateHz;
            if (t >= stall_from_s && t < stall_to_s) continue;  // stalled: held back
            if (t >= stall_to_s && !burst_sent_ && stall_to_s > 0) {
              // the burst: every frame of the stall at once
              for (int j = static_cast<int>(stall_from_s * kPoseRateHz); j < i; ++j)
                c.send_text(pose_message(world().wave[j % world().wave.size()], j / kPoseRateHz));
              burst_sent_ = true;
            }
            c.send_text(pose_message(world().wave[i % world().wave.size()], t));
            while (c.receive(0.0)) {
            }
            ++sent_;
          }
        }) {}
  ~PerformerClient() {
    stop_ = true;
    thread_.join();
  }
  long sent() const { return sent_; }

 private:
  std::atomic<bool> stop_{false};
  std::atomic<long> sent_{0};
  bool burst_sent_ = false;
  std::thread thread_;
};

TEST(LiveFaults, HostileClientsWhileTheLoopKeepsItsPace) {
  auto server = start_server();
  const int port = server->port();
  PlaySession session(world().sk, world().model.get(), world().walk, ThetaSource());
  LiveSource live(*server);
  PerformerClient performer(port);
  std::atomic<bool> stop{false};
  std::vector<std::thread> hostile;
  // a flood, over and over (of refused messages: a second client sending valid poses would
  // compete with the performer in the mailbox, the newest pose winning, docs/protocol.md)
  hostile.emplace_back([&] {
    const std::string refused = R"({"type":"pose","version":2,"time":1})";
    while (!stop) {
      RawWsClient c;
      if (!c.connect(port)) continue;
      for (int i = 0; i < 500 && !stop; ++i) c.send_text(refused);
    }
  });
  // oversized, binary and garbage messages, and a client vanishing mid-message
  hostile.emplace_back([&] {
    for (int round = 0; !stop; ++round) {
      RawWsClient c;
      if (!c.connect(port)) continue;
      c.send_frame(2, std::string(300, '\x01'));         // binary
      c.send_text(std::string("\xff\xfe{\"type\"", 9));  // garbage
      c.send_frame_header(1, 5000);                      // vanishes mid-message
      c.send_raw(std::string(100, 'a'));
      c.drop();
      RawWsClient big;
      if (big.connect(port)) big.send_text(std::string(200 * 1024, ' '));  // oversized: closed
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  });
  // several clients at once, connecting and leaving
  hostile.emplace_back([&] {
    while (!stop) {
      std::vector<std::unique_ptr<RawWsClient>> many;
      for (int i = 0; i < 5; ++i) {
        many.push_back(std::make_unique<RawWsClient>());
        many.back()->connect(port);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  });
  const long ticks = 90;  // 3 s
  const LoopRun r = run_loop(*server, session, live, ticks);
  stop = true;
  for (std::thread& t : hostile) t.join();

  // the pace: every frame run, on time (two cores shared with the clients: a little slack)
  EXPECT_EQ(session.stats().frames, ticks);
  EXPECT_LT(r.wall_s, ticks / kPoseRateHz + 0.5);
  EXPECT_LE(r.late_ticks, 3);
  EXPECT_LT(r.worst_step_ms, 1000.0 / kPoseRateHz);
  // the performer's poses got through despite everything
  EXPECT_GT(session.stats().input_frames, ticks / 3);
  const NetCounters c = server->counters();
  EXPECT_GT(c.rate_limited, 0u);
  EXPECT_GT(c.too_large, 0u);
  EXPECT_GT(c.not_text, 0u);
  EXPECT_GT(c.messages_rejected, 0u);
  // the server is still up: a new client connects and is greeted
  RawWsClient probe;
  ASSERT_TRUE(probe.connect(port));
  EXPECT_TRUE(probe.receive_text_where(
      [](const std::string& m) { return m.find("\"hello\"") != std::string::npos; }, 2.0));
}

TEST(LiveFaults, StallForSecondsThenBurst) {
  auto server = start_server();
  PlaySession session(world().sk, world().model.get(), world().walk, ThetaSource());
  LiveSource live(*server);
  long reused_before_stall = 0, reused_after_stall = 0, input_after_stall = 0;
  LoopRun r;
  {
    // 1 s of poses, 2.5 s of nothing, then the 75 held-back frames at once, then 1.5 s more
    PerformerClient performer(server->port(), 1.0, 3.5);
    r = run_loop(*server, session, live, 150, [&](long k) {
      if (k == 35) reused_before_stall = session.stats().input_frames_reused;
      if (k == 100) {  // 65 ticks inside the stall
        reused_after_stall = session.stats().input_frames_reused;
        input_after_stall = session.stats().input_frames;
      }
    });
  }
  EXPECT_EQ(session.stats().frames, 150);
  EXPECT_LE(r.late_ticks, 3);
  // the stall: previous poses reused for most of its 75 frames
  EXPECT_GT(reused_after_stall - reused_before_stall, 55);
  // after the burst, poses arrive again
  EXPECT_GT(session.stats().input_frames - input_after_stall, 30);
  // the burst was coalesced in the mailbox or rate-limited, not queued up behind the loop
  const NetCounters c = server->counters();
  EXPECT_GT(c.poses_overwritten + c.rate_limited, 30u);
}

TEST(LiveFaults, SimulationDrivenToNanIsAFallThenPlayGoesOn) {
  PlaySession s(world().sk, world().model.get(), world().walk, ThetaSource());
  const auto& wave = world().wave;
  for (int i = 0; i < 60; ++i) s.tick(&wave[i]);
  ASSERT_EQ(s.stats().falls, 0);
  // blow the simulation up: every velocity NaN
  mjData* d = s.walker().simulation().data();
  for (int i = 0; i < world().model->nv; ++i) d->qvel[i] = std::numeric_limits<double>::quiet_NaN();
  s.tick(&wave[60]);
  EXPECT_EQ(s.stats().falls, 1);
  // reset: finite and upright again, and play goes on
  for (int i = 61; i < 120; ++i) s.tick(&wave[i]);
  EXPECT_EQ(s.stats().frames, 120);
  EXPECT_TRUE(s.walker().simulation().qvel().allFinite());
  EXPECT_TRUE(s.walker().simulation().root_position().allFinite());
  EXPECT_GT(s.walker().simulation().root_position().z(), 0.7);
  EXPECT_EQ(s.stats().falls, 1);
}

}  // namespace
}  // namespace kw

// ./kw soak: hours of noisy input through the live loop (issue 8, docs/reliability.md). A
// randomised mix of performances (the shared Kinect v2 recordings when present, the project's
// samples, synthetic routines) with bad input thrown in (NaN joints, teleports, gaps, stalls and
// bursts, garbage and oversized messages, floods, vanishing clients, control resets, pushes and
// simulations driven to NaN) plays through PlaySession at 30 Hz with the pose WebSocket served
// and a client connected. Reports frames, falls, resets, errors handled, memory (RSS) and the
// loop's worst step time; the JSON line last. Exits non-zero when memory grew after the warm-up,
// the loop fell behind its pace, or the server stopped answering.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <limits>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <random>
#include <thread>

#include "app/cli_util.h"
#include "app/commands.h"
#include "app/walk_setup.h"
#include "character/character.h"
#include "character/mjcf.h"
#include "core/error.h"
#include "core/process_memory.h"
#include "input/frame_sanitizer.h"
#include "input/read_performance.h"
#include "live/live_source.h"
#include "live/play_session.h"
#include "live/soak_mix.h"
#include "live/viewer_stream.h"
#include "motion/retarget.h"
#include "net/pose_message.h"
#include "net/raw_ws_client.h"
#include "net/web_server.h"
#include "performer/performance_script.h"
#include "sim/mujoco_model.h"

namespace kw::app {
namespace {

using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

struct SoakArgs {
  double minutes = 2.0;
  unsigned seed = 1;
  bool fast = false;  // not paced (a quick check; the step times are then meaningless)
  bool json = false;
  // memory may grow by this much after the warm-up before the soak counts it as growth, kB
  // (allocator arenas and civetweb's per-connection threads wobble by a few hundred kB)
  long growth_tolerance_kb = 4096;
};

// the pose message of a frame (docs/protocol.md): its joints and tracking states
std::string pose_message(const PersonFrame& f) {
  return write_pose_message(f, {.orientations = false, .hands = false});
}

// The performances of the mix: every readable file found, then the synthetic routines.
std::vector<SoakPerformance> soak_performances(const Skeleton& skeleton,
                                               std::vector<std::string>* skipped) {
  std::vector<SoakPerformance> out;
  const fs::path shared = fs::path(KW_DATA_DIR) / ".." / ".." / "shared" / "data" / "kinect2";
  std::vector<fs::path> files = {fs::path(KW_DATA_DIR) / "base_walk.bvh"};
  std::error_code ec;
  if (fs::is_directory(shared, ec))
    for (const auto& e : fs::recursive_directory_iterator(shared, ec))
      if (e.is_regular_file() && (e.path().extension() == ".csv" || e.path().extension() == ".txt"))
        files.push_back(e.path());
  std::sort(files.begin() + 1, files.end());
  for (const fs::path& f : files) {
    try {
      const Performance p = read_performance(f.string());
      SoakPerformance s{"file:" + f.lexically_normal().string(), {}};
      for (const SanitizedFrame& c : sanitize_frames(p.frames).frames) s.frames.push_back(c.frame);
      out.push_back(std::move(s));
    } catch (const InputError& e) {
      skipped->push_back(e.what());
    }
  }
  for (const std::string& name : performance_names())
    out.push_back({"synthetic:" + name, render_performance(skeleton, name, {}, 0.004, 7)});
  return out;
}

// The connected client: sends what the loop hands it (poses, garbage), reads and drops the
// server's state stream, reconnects when the server closed it (after an oversized message).
class SoakClient {
 public:
  explicit SoakClient(int port) : port_(port), thread_([this] { run(); }) {}
  ~SoakClient() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    wake_.notify_one();
    thread_.join();
  }

  enum class Kind { kText, kBinary, kOversized, kHalfFrameThenVanish, kFloodThenVanish };
  void send(Kind kind, std::string payload = {}) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      queue_.push_back({kind, std::move(payload)});
    }
    wake_.notify_one();
  }
  long reconnects() const { return reconnects_; }
  long send_failures() const { return send_failures_; }

 private:
  struct Action {
    Kind kind;
    std::string payload;
  };

  void run() {
    auto client = std::make_unique<RawWsClient>();
    client->connect(port_);
    while (true) {
      std::deque<Action> actions;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait_for(lock, std::chrono::milliseconds(10),
                       [&] { return stop_ || !queue_.empty(); });
        if (stop_) return;
        actions.swap(queue_);
      }
      for (const Action& a : actions) {
        if (!act(a, *client)) {
          ++send_failures_;
          reconnect(client);
        }
      }
      // the server's state stream: read and drop what is there; a close frame or the end of
      // the connection (after an oversized message) means connecting again
      bool closed = client->closed_by_server();
      while (!closed) {
        const auto m = client->receive(0.0);
        if (!m) break;
        closed = m->opcode == 8;
      }
      if (closed || client->closed_by_server()) reconnect(client);
    }
  }

  void reconnect(std::unique_ptr<RawWsClient>& client) {
    client = std::make_unique<RawWsClient>();
    client->connect(port_);
    ++reconnects_;
  }

  // false when the connection failed
  bool act(const Action& a, RawWsClient& client) {
    switch (a.kind) {
      case Kind::kText:
        return client.send_text(a.payload);
      case Kind::kBinary:
        return client.send_frame(2, a.payload);
      case Kind::kOversized:
        // over the size limit: the server refuses it and closes the connection
        client.send_text(std::string(200 * 1024, ' '));
        return true;
      case Kind::kHalfFrameThenVanish: {
        RawWsClient other;
        if (other.connect(port_)) {
          other.send_frame_header(1, 2000);
          other.send_raw(a.payload.substr(0, 100));
        }
        other.drop();
        return true;
      }
      case Kind::kFloodThenVanish: {
        RawWsClient other;
        if (other.connect(port_)) {
          for (int i = 0; i < 400; ++i) other.send_text(a.payload);
          other.send_frame_header(1, a.payload.size());
          other.send_raw(a.payload.substr(0, a.payload.size() / 2));
        }
        other.drop();
        return true;
      }
    }
    return true;
  }

  int port_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<Action> queue_;
  bool stop_ = false;
  std::atomic<long> reconnects_{0}, send_failures_{0};
  std::thread thread_;
};

// a garbage message of one of several kinds, from the mix's random numbers
std::string garbage(std::mt19937& random) {
  switch (std::uniform_int_distribution<int>(0, 5)(random)) {
    case 0:
      return "{\"type\":\"pose\",\"version\":1,\"time\":NaN}";
    case 1:
      return "{\"type\":\"pose\",\"version\":1,\"time\":1,\"joints\":[[1,2]]}";
    case 2:
      return "[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[]]]]]]]]]]]]]]]]]]]]";
    case 3:
      return "{\"type\":\"control\",\"version\":1,\"command\":\"recording\",\"name\":\"../../etc/"
             "passwd\"}";
    case 4:
      return "{\"type\":\"pose\",\"version\":2}";
    default: {
      std::string s(std::uniform_int_distribution<int>(1, 300)(random), '\0');
      for (char& c : s) c = static_cast<char>(std::uniform_int_distribution<int>(0, 255)(random));
      return s;
    }
  }
}

void run_soak(const SoakArgs& a) {
  if (!(a.minutes > 0.0)) throw InputError("--minutes", 0, "must be positive");
  Skeleton skeleton = make_character();
  ModelPtr model = load_model(make_mjcf(skeleton));
  auto walk = std::make_shared<const ReferenceMotion>(
      skeleton, load_motion_bvh(skeleton, std::string(KW_DATA_DIR) + "/base_walk.bvh"));
  PlaySession session(skeleton, model.get(), walk, ThetaSource());

  std::vector<std::string> skipped;
  SoakMixOptions mix_options;
  mix_options.seed = a.seed;
  SoakMix mix(soak_performances(skeleton, &skipped), mix_options);
  std::mt19937 random(a.seed + 1);

  WebServerConfig config;
  config.bind = parse_bind_address("127.0.0.1:0");
  auto server = WebServer::start(config);
  LiveSource live(*server);
  ViewerStream viewer(skeleton, "soak");
  auto client = std::make_unique<SoakClient>(server->port());
  FrameSanitizer direct_cleaner;
  std::vector<SanitizedFrame> cleaned;

  const long ticks = std::lround(a.minutes * 60.0 * kPoseRateHz);
  // memory: warm-up is the first third (at most a minute); RSS sampled once a second after it
  const long warm_ticks = std::min<long>(ticks / 3, std::lround(60 * kPoseRateHz));
  long rss_warm_kb = 0, rss_max_after_warm_kb = 0;
  std::vector<std::pair<double, long>> rss_samples;  // (minute, kB), once every 10 s

  long held_back_until = -1;  // a stall: no frames until this tick, then a burst
  std::vector<std::string> burst;
  long skip_until = -1;  // a gap
  std::map<std::string, long> events;
  long blow_ups = 0, pushes = 0, late_ticks = 0;
  double worst_step_ms = 0.0, step_ms_sum = 0.0;
  std::vector<double> step_ms;
  step_ms.reserve(static_cast<size_t>(ticks));
  bool paused = false;

  const auto start = Clock::now();
  for (long k = 0; k < ticks; ++k) {
    const auto due = start + std::chrono::microseconds(static_cast<long>(k * 1e6 / kPoseRateHz));
    if (!a.fast) {
      if (Clock::now() > due + std::chrono::milliseconds(static_cast<long>(1000 / kPoseRateHz)))
        ++late_ticks;  // started more than a frame late
      std::this_thread::sleep_until(due);
    }
    const auto t0 = Clock::now();
    SoakMix::Tick t = mix.next();
    if (t.event != SoakEvent::kNone) ++events[soak_event_name(t.event)];
    switch (t.event) {
      case SoakEvent::kGap:
        skip_until = k + t.gap_frames;
        break;
      case SoakEvent::kStall:
        held_back_until = k + std::lround(t.stall_s * kPoseRateHz);
        break;
      case SoakEvent::kGarbage: {
        const int kind = std::uniform_int_distribution<int>(0, 3)(random);
        client->send(kind == 0   ? SoakClient::Kind::kBinary
                     : kind == 1 ? SoakClient::Kind::kOversized
                                 : SoakClient::Kind::kText,
                     garbage(random));
        break;
      }
      case SoakEvent::kFlood:
        client->send(std::uniform_int_distribution<int>(0, 1)(random)
                         ? SoakClient::Kind::kFloodThenVanish
                         : SoakClient::Kind::kHalfFrameThenVanish,
                     pose_message(t.frame));
        break;
      case SoakEvent::kControlReset:
        client->send(SoakClient::Kind::kText,
                     R"({"type":"control","version":1,"command":"reset"})");
        break;
      case SoakEvent::kBlowUp: {
        // the simulation driven to NaN: the fall check must catch it and the session reset
        mjData* d = session.walker().simulation().data();
        for (int i = 0; i < model->nv; ++i) d->qvel[i] = std::numeric_limits<double>::quiet_NaN();
        ++blow_ups;
        break;
      }
      case SoakEvent::kPush:
        session.walker().push_once(Vec3(0, 3000, 0), 0.2);
        ++pushes;
        break;
      default:
        break;
    }

    viewer.handle_commands(*server, session, paused);
    paused = false;  // the soak's client never pauses; a stray resume keeps it so
    const PersonFrame* input = nullptr;
    const bool gap = k < skip_until;
    if (t.direct) {
      // in-process input: NaN and absurd joints reach the sanitizer as a file's would
      cleaned.clear();
      if (!gap) direct_cleaner.push(t.frame, cleaned);
      for (auto it = cleaned.rbegin(); it != cleaned.rend(); ++it)
        if (!it->missing) {
          input = &it->frame;
          break;
        }
      live.next();  // drain the mailbox
    } else {
      if (!gap) {
        if (k < held_back_until) {
          burst.push_back(pose_message(t.frame));
        } else {
          for (std::string& m : burst) client->send(SoakClient::Kind::kText, std::move(m));
          burst.clear();
          client->send(SoakClient::Kind::kText, pose_message(t.frame));
        }
      }
      input = live.next();
    }
    session.tick(input);
    viewer.broadcast(*server, session, input, false);
    const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    worst_step_ms = std::max(worst_step_ms, ms);
    step_ms_sum += ms;
    step_ms.push_back(ms);

    if (k == warm_ticks) rss_warm_kb = read_process_memory().rss_kb;
    if (k > warm_ticks && k % std::lround(kPoseRateHz) == 0)
      rss_max_after_warm_kb = std::max(rss_max_after_warm_kb, read_process_memory().rss_kb);
    if (k % std::lround(10 * kPoseRateHz) == 0)
      rss_samples.push_back({k / kPoseRateHz / 60.0, read_process_memory().rss_kb});
    if (!a.json && k % std::lround(60 * kPoseRateHz) == 0 && k > 0)
      std::fprintf(stderr, "[kw] soak %.0f/%.0f min: %ld falls, RSS %ld kB, worst step %.1f ms\n",
                   k / kPoseRateHz / 60.0, a.minutes, session.stats().falls,
                   read_process_memory().rss_kb, worst_step_ms);
  }
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();
  const long client_reconnects = client->reconnects();
  client.reset();
  // the server still answers: a new client connects and gets its hello
  bool server_up = false;
  {
    RawWsClient probe;
    server_up = probe.connect(server->port()) && probe.receive(2.0).has_value();
  }
  const ProcessMemory memory = read_process_memory();
  const NetCounters c = server->counters();
  const FrameSanitizerStats& ls = live.sanitizer_stats();
  const FrameSanitizerStats& ds = direct_cleaner.stats();
  std::sort(step_ms.begin(), step_ms.end());
  const double p99 = step_ms.empty() ? 0.0 : step_ms[(step_ms.size() - 1) * 99 / 100];

  const long growth_kb = std::max(memory.rss_kb, rss_max_after_warm_kb) - rss_warm_kb;
  const bool grew = growth_kb > a.growth_tolerance_kb;
  // keeping the pace: every tick within its frame (a slow machine shows in late_ticks)
  const bool kept_pace = a.fast || late_ticks <= ticks / 100;
  nlohmann::json out;
  out["minutes"] = a.minutes;
  out["seed"] = a.seed;
  out["frames"] = session.stats().frames;
  out["wall_s"] = wall;
  out["performances"] = mix.performances();
  out["segments"] = mix.segments();
  out["skipped_files"] = skipped;
  out["falls"] = session.stats().falls;
  out["resets"] = session.stats().falls + static_cast<long>(c.commands_received);
  out["blow_ups_injected"] = blow_ups;
  out["pushes_injected"] = pushes;
  out["events"] = events;
  out["errors_handled"] = {{"messages_rejected", c.messages_rejected},
                           {"rate_limited", c.rate_limited},
                           {"too_large", c.too_large},
                           {"not_text", c.not_text},
                           {"clients_refused", c.clients_refused},
                           {"client_reconnects", client_reconnects},
                           {"joints_not_finite", ls.joints_not_finite + ds.joints_not_finite},
                           {"joints_absurd", ls.joints_absurd + ds.joints_absurd},
                           {"joints_teleported", ls.joints_teleported + ds.joints_teleported},
                           {"gaps", ls.gaps + ds.gaps},
                           {"frames_missing", ls.frames_missing + ds.frames_missing},
                           {"clock_restarts", ls.clock_restarts + ds.clock_restarts}};
  out["poses_received"] = c.poses_received;
  out["clients_total"] = c.clients_total;
  out["input_frames"] = session.stats().input_frames;
  out["input_frames_reused"] = session.stats().input_frames_reused;
  out["rss_kb_warm"] = rss_warm_kb;
  out["rss_kb_final"] = memory.rss_kb;
  out["rss_kb_peak"] = memory.peak_rss_kb;
  out["rss_growth_kb"] = growth_kb;
  out["rss_samples"] = rss_samples;
  out["memory_grew"] = grew;
  out["step_ms_worst"] = worst_step_ms;
  out["step_ms_p99"] = p99;
  out["step_ms_mean"] = step_ms.empty() ? 0.0 : step_ms_sum / step_ms.size();
  out["late_ticks"] = late_ticks;
  out["kept_pace"] = kept_pace;
  out["server_up"] = server_up;
  const bool ok = !grew && kept_pace && server_up;
  out["ok"] = ok;
  if (!a.json)
    std::printf(
        "soak %.1f min: %ld frames, %ld falls, RSS %ld -> %ld kB (peak %ld), worst step "
        "%.1f ms, %s\n",
        a.minutes, session.stats().frames, session.stats().falls, rss_warm_kb, memory.rss_kb,
        memory.peak_rss_kb, worst_step_ms, ok ? "ok" : "FAILED");
  std::printf("%s\n", out.dump().c_str());
  std::fflush(stdout);
  if (!ok)
    throw InputError("soak", 0,
                     grew         ? "memory grew after the warm-up"
                     : !kept_pace ? "the loop fell behind its pace"
                                  : "the server stopped answering");
}

}  // namespace

void add_soak_command(CLI::App& app) {
  auto a = std::make_shared<SoakArgs>();
  auto* cmd = app.add_subcommand(
      "soak", "noisy performances and bad input through the live loop for minutes or hours");
  cmd->add_option("--minutes", a->minutes, "how long, minutes of real time (default 2)");
  cmd->add_option("--seed", a->seed, "seeds the mix of performances and faults");
  cmd->add_flag("--fast", a->fast, "not paced to the clock (a quick check)");
  cmd->add_option("--growth-tolerance-kb", a->growth_tolerance_kb,
                  "RSS growth after the warm-up still counted as none, kB (default 4096)");
  cmd->add_flag("--json", a->json, "print only the JSON result line");
  cmd->callback([a] { run_soak(*a); });
}

}  // namespace kw::app

#include "live/soak_run.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "character/character.h"
#include "core/error.h"
#include "core/process_memory.h"
#include "input/read_performance.h"
#include "live/play_loop.h"
#include "live/soak_source.h"
#include "motion/retarget.h"
#include "net/raw_ws_client.h"
#include "performer/performance_script.h"

namespace kw {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Memory and step times over the soak: RSS at the warm-up's end (the first third, at most a
// minute), its largest after it (sampled once a second), a sample every 10 s.
struct SoakMeter {
  long warm_ticks = 0;
  long rss_warm_kb = 0, rss_max_after_warm_kb = 0;
  std::vector<std::pair<double, long>> rss_samples;  // (minute, kB)
  std::vector<double> step_ms;
  double worst_step_ms = 0.0, step_ms_sum = 0.0;

  void tick(long k, double ms) {
    worst_step_ms = std::max(worst_step_ms, ms);
    step_ms_sum += ms;
    step_ms.push_back(ms);
    if (k == warm_ticks) rss_warm_kb = read_process_memory().rss_kb;
    if (k > warm_ticks && k % std::lround(kPoseRateHz) == 0)
      rss_max_after_warm_kb = std::max(rss_max_after_warm_kb, read_process_memory().rss_kb);
    if (k % std::lround(10 * kPoseRateHz) == 0)
      rss_samples.push_back({k / kPoseRateHz / 60.0, read_process_memory().rss_kb});
  }
};

// the bad input the server and the sanitizers refused or mended
json errors_handled(const NetCounters& c, const SoakSource& source, long client_reconnects) {
  const FrameSanitizerStats& ls = source.live_stats();
  const FrameSanitizerStats& ds = source.direct_stats();
  return {{"messages_rejected", c.messages_rejected},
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
}

// the memory and pace part of the report
void add_meter(const SoakMeter& m, const ProcessMemory& memory, json& out) {
  std::vector<double> sorted = m.step_ms;
  std::sort(sorted.begin(), sorted.end());
  out["rss_kb_warm"] = m.rss_warm_kb;
  out["rss_kb_final"] = memory.rss_kb;
  out["rss_kb_peak"] = memory.peak_rss_kb;
  out["rss_growth_kb"] = std::max(memory.rss_kb, m.rss_max_after_warm_kb) - m.rss_warm_kb;
  out["rss_samples"] = m.rss_samples;
  out["step_ms_worst"] = m.worst_step_ms;
  out["step_ms_p99"] = sorted.empty() ? 0.0 : sorted[(sorted.size() - 1) * 99 / 100];
  out["step_ms_mean"] = sorted.empty() ? 0.0 : m.step_ms_sum / sorted.size();
}

// the verdict: memory, pace, server
SoakResult verdict(const SoakOptions& o, const PlayLoop& loop, bool server_up, json out) {
  const bool grew = out["rss_growth_kb"].get<long>() > o.growth_tolerance_kb;
  // keeping the pace: every tick within its frame (a slow machine shows in late_ticks)
  const long late = loop.stats().late_ticks;
  const bool kept_pace = !o.paced || late <= loop.stats().ticks / 100;
  out["memory_grew"] = grew;
  out["late_ticks"] = late;
  out["kept_pace"] = kept_pace;
  out["server_up"] = server_up;
  SoakResult r;
  r.ok = !grew && kept_pace && server_up;
  out["ok"] = r.ok;
  r.failure = r.ok         ? ""
              : grew       ? "memory grew after the warm-up"
              : !kept_pace ? "the loop fell behind its pace"
                           : "the server stopped answering";
  r.report = std::move(out);
  return r;
}

}  // namespace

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

SoakResult run_soak(const SoakOptions& o) {
  if (!(o.minutes > 0.0)) throw InputError("--minutes", 0, "must be positive");
  const Skeleton skeleton = make_character();
  auto walk = std::make_shared<const ReferenceMotion>(
      skeleton, load_motion_bvh(skeleton, std::string(KW_DATA_DIR) + "/base_walk.bvh"));
  std::vector<std::string> skipped;
  SoakMixOptions mix_options;
  mix_options.seed = o.seed;
  WebServerConfig config;
  config.bind = parse_bind_address("127.0.0.1:0");
  std::unique_ptr<WebServer> server = WebServer::start(config);
  auto owned =
      std::make_unique<SoakSource>(soak_performances(skeleton, &skipped), mix_options, *server);
  SoakSource& source = *owned;

  PlayLoopOptions lo;
  lo.pace.paced = o.paced;
  lo.pace.restart_after_periods = 0.0;  // behind is behind: the soak counts it
  lo.ticks = std::lround(o.minutes * 60.0 * kPoseRateHz);
  lo.mid_frame_states = false;
  const auto make_world = [&](const std::string&) {
    return make_play_world(skeleton, walk, ThetaSource());
  };
  PlayLoop loop(skeleton, make_world, "none", std::move(owned), server.get(), lo);
  SoakMeter meter;
  meter.warm_ticks = std::min<long>(lo.ticks / 3, std::lround(60 * kPoseRateHz));
  meter.step_ms.reserve(static_cast<size_t>(lo.ticks));
  loop.before_tick = [&](PlaySession& session) { source.disturb(session); };
  loop.after_tick = [&](long k, double ms) {
    meter.tick(k, ms);
    if (o.progress && k % std::lround(60 * kPoseRateHz) == 0 && k > 0)
      std::fprintf(stderr, "[kw] soak %.0f/%.0f min: %ld falls, RSS %ld kB, worst step %.1f ms\n",
                   k / kPoseRateHz / 60.0, o.minutes, loop.world().session->stats().falls,
                   read_process_memory().rss_kb, meter.worst_step_ms);
  };
  loop.run();

  const long client_reconnects = source.stop_client();
  // the server still answers: a new client connects and gets its hello
  RawWsClient probe;
  const bool server_up = probe.connect(server->port()) && probe.receive(2.0).has_value();
  const NetCounters c = server->counters();
  const PlayStats& s = loop.world().session->stats();
  json out;
  out["minutes"] = o.minutes;
  out["seed"] = o.seed;
  out["frames"] = s.frames;
  out["wall_s"] = loop.stats().wall_s;
  out["performances"] = source.mix().performances();
  out["segments"] = source.mix().segments();
  out["skipped_files"] = skipped;
  out["falls"] = s.falls;
  out["resets"] = s.falls + static_cast<long>(c.commands_received);
  out["blow_ups_injected"] = source.blow_ups();
  out["pushes_injected"] = source.pushes();
  out["events"] = source.events();
  out["errors_handled"] = errors_handled(c, source, client_reconnects);
  out["poses_received"] = c.poses_received;
  out["clients_total"] = c.clients_total;
  out["input_frames"] = s.input_frames;
  out["input_frames_reused"] = s.input_frames_reused;
  add_meter(meter, read_process_memory(), out);
  return verdict(o, loop, server_up, std::move(out));
}

}  // namespace kw

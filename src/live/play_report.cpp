#include "live/play_report.h"

#include <algorithm>

#include "live/file_source.h"

namespace kw {
namespace {

using nlohmann::json;

// the session's counts, the person's calibration, the copy's errors and P
json session_json(const PlaySession& session) {
  const PlayStats& s = session.stats();
  const double n = std::max<long>(1, s.frames);
  json out;
  out["frames"] = s.frames;
  out["seconds"] = s.frames / kPoseRateHz;
  out["falls"] = s.falls;
  out["fall_times_s"] = s.fall_times_s;
  if (!s.first_fall_reason.empty()) out["first_fall_reason"] = s.first_fall_reason;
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
  out["latency_ms_p50"] = percentile(s.latency_ms, 0.5);
  out["latency_ms_p99"] = percentile(s.latency_ms, 0.99);
  return out;
}

// what the frame sanitizer mended in a file, and the reader's warnings
void add_file_repairs(const FileSource& file, json& out) {
  const FrameSanitizerStats& f = file.sanitizer_stats();
  out["input_repairs"] = {{"gaps", f.gaps},
                          {"frames_missing", f.frames_missing},
                          {"duplicates", f.dropped_duplicate},
                          {"out_of_order", f.dropped_out_of_order},
                          {"joints_not_finite", f.joints_not_finite},
                          {"joints_absurd", f.joints_absurd},
                          {"joints_teleported", f.joints_teleported}};
  out["warnings"] = file.performance().warnings;
}

// the game's name and score: counts as integers, the longest survival in seconds
void add_game_score(const PlayRules& rules, json& out) {
  out["game"] = rules.name();
  for (const auto& [name, value] : rules.score())
    if (name == "survival_s")
      out[name] = value;
    else if (name != "seconds" && name != "falls")
      out[name] = static_cast<long>(value);
  if (const std::vector<std::string> notes = rules.notes(); !notes.empty()) out["notes"] = notes;
}

json viewer_json(const PlayLoopStats& s, const NetCounters& c) {
  return {{"states", s.states},
          {"stream_s", s.stream_s},
          {"stream_share", s.wall_s > 0 ? s.stream_s / s.wall_s : 0.0},
          {"states_sent", c.states_sent},
          {"states_dropped", c.states_dropped},
          {"clients_total", c.clients_total},
          {"poses_received", c.poses_received},
          {"commands_received", c.commands_received}};
}

}  // namespace

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(q * (v.size() - 1) + 0.5))];
}

json play_report_json(const PlayLoop& loop) {
  const PlaySession& session = *loop.world().session;
  const double wall = loop.stats().wall_s;
  json out = session_json(session);
  if (const auto* file = dynamic_cast<const FileSource*>(&loop.source()); file && !loop.live())
    add_file_repairs(*file, out);
  out["realtime_factor"] = wall > 0 ? (session.stats().frames / kPoseRateHz) / wall : 0.0;
  out["wall_s"] = wall;
  if (loop.world().rules) add_game_score(*loop.world().rules, out);
  if (loop.records()) out["recorded_frames"] = loop.recorded().size();
  if (loop.server()) out["viewer"] = viewer_json(loop.stats(), loop.server()->counters());
  return out;
}

}  // namespace kw

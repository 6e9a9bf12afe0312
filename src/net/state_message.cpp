#include "net/state_message.h"

#include <charconv>
#include <cmath>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string_view>

#include "net/client_message.h"

namespace kw {

namespace {

// The message is written straight into one string (60 of them a second, beside the simulation):
// nlohmann::json's tree of small allocations cost ~5 % of a frame's simulation time.
class Writer {
 public:
  explicit Writer(std::string& out) : out_(out) {}

  void raw(std::string_view s) { out_.append(s); }
  // a number as the shortest text that reads back the same; non-finite values become null
  void number(double v) {
    if (!std::isfinite(v)) return raw("null");
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    out_.append(buf, r.ptr);
  }
  void integer(long long v) {
    char buf[24];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    out_.append(buf, r.ptr);
  }
  // round to a step so the shortest decimal form is short
  void rounded(double v, double step) {
    number(std::isfinite(v) ? std::round(v / step) * step : v);
  }
  // about `digits` significant digits
  void significant(double v, int digits) {
    if (!std::isfinite(v) || v == 0.0) return number(v == 0.0 ? 0.0 : v);
    const double magnitude = std::floor(std::log10(std::fabs(v)));
    rounded(v, std::pow(10.0, magnitude - digits + 1));
  }
  // [a, b, ...], each rounded to `step`
  void rounded_array(std::initializer_list<double> values, double step) {
    raw("[");
    const char* separator = "";
    for (const double v : values) {
      raw(separator);
      rounded(v, step);
      separator = ",";
    }
    raw("]");
  }
  void vec3(const Vec3& v, double step) { rounded_array({v.x(), v.y(), v.z()}, step); }
  void boolean(bool b) { raw(b ? "true" : "false"); }
  // [w, x, y, z]
  void quat(const Quat& q, double step) { rounded_array({q.w(), q.x(), q.y(), q.z()}, step); }
  // a string, escaped (invalid UTF-8 in the loop's strings replaced rather than thrown on)
  void string(const std::string& s) {
    raw(nlohmann::json(s).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
  }

 private:
  std::string& out_;
};

}  // namespace

std::string write_state_message(const StateMessage& state) {
  constexpr double kPositionStep_m = 1e-4;
  constexpr double kQuaternionStep = 1e-5;

  std::string text;
  text.reserve(4096);
  Writer w(text);
  w.raw("{\"type\":\"state\",\"version\":");
  w.integer(kProtocolVersion);
  w.raw(",\"time\":");
  w.rounded(state.time_s, 1e-4);

  w.raw(",\"bodies\":{\"pos\":[");
  for (size_t i = 0; i < state.body_positions.size(); ++i) {
    if (i) w.raw(",");
    w.vec3(state.body_positions[i], kPositionStep_m);
  }
  w.raw("],\"quat\":[");
  for (size_t i = 0; i < state.body_orientations.size(); ++i) {
    if (i) w.raw(",");
    w.quat(state.body_orientations[i], kQuaternionStep);
  }
  w.raw("]},\"input\":{\"present\":");
  w.boolean(state.input_present);
  if (state.input_present) {
    w.raw(",\"joints\":[");
    for (int j = 0; j < kJointCount; ++j) {
      if (j) w.raw(",");
      w.vec3(state.input_joints[j], kPositionStep_m);
    }
    w.raw("],\"tracking\":[");
    for (int j = 0; j < kJointCount; ++j) {
      if (j) w.raw(",");
      w.integer(static_cast<int>(state.input_tracking[j]));
    }
    w.raw("]");
  }
  w.raw("},\"P\":");
  w.vec3(state.p, kPositionStep_m);
  w.raw(",\"theta\":[");
  for (size_t i = 0; i < state.theta.size(); ++i) {
    if (i) w.raw(",");
    w.significant(state.theta[i], 5);
  }
  w.raw("],\"pelvis_height\":");
  w.rounded(state.pelvis_height_m, kPositionStep_m);
  w.raw(",\"fps\":");
  w.rounded(state.fps, 0.1);
  w.raw(",\"realtime_factor\":");
  w.significant(state.realtime_factor, 4);
  w.raw(",\"falls\":");
  w.integer(state.falls);
  w.raw(",\"paused\":");
  w.boolean(state.paused);
  w.raw(",\"controller\":");
  w.string(controller_choice_name(state.controller));
  w.raw(",\"input_health\":{\"source\":");
  w.string(state.input.source);
  w.raw(",\"frames\":");
  w.integer(static_cast<long long>(state.input.frames));
  w.raw(",\"reused\":");
  w.integer(static_cast<long long>(state.input.reused));
  w.raw(",\"rejected\":");
  w.integer(static_cast<long long>(state.input.rejected));
  w.raw(",\"tracking\":");
  w.boolean(state.input.tracking);
  w.raw(",\"age\":");
  w.rounded(state.input.seconds_since_frame, 1e-3);
  w.raw("}");
  if (!state.game.empty()) {
    // counts as integers, times to 1 ms
    w.raw(",\"game\":{\"name\":");
    w.string(state.game);
    w.raw(",\"score\":{");
    for (size_t i = 0; i < state.game_score.size(); ++i) {
      const auto& [name, value] = state.game_score[i];
      if (i) w.raw(",");
      w.string(name);
      w.raw(":");
      if (value == std::floor(value) && std::abs(value) < 1e15)
        w.integer(static_cast<long long>(value));
      else
        w.rounded(value, 1e-3);
    }
    w.raw("}}");
  }
  if (!state.objects.empty()) {
    w.raw(",\"objects\":[");
    for (size_t i = 0; i < state.objects.size(); ++i) {
      const StateObject& o = state.objects[i];
      w.raw(i ? ",{\"kind\":" : "{\"kind\":");
      w.string(o.kind);
      w.raw(",\"pos\":");
      w.vec3(o.position, kPositionStep_m);
      w.raw(",\"quat\":");
      w.quat(o.orientation, kQuaternionStep);
      w.raw(",\"size\":");
      w.vec3(o.size, kPositionStep_m);
      w.raw("}");
    }
    w.raw("]");
  }
  w.raw("}");
  return text;
}

}  // namespace kw

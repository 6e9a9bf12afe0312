#include "net/state_message.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "net/client_message.h"

namespace kw {

namespace {

using nlohmann::json;

// round to a step so the shortest decimal form is short; non-finite values become null
json rounded(double value, double step) {
  if (!std::isfinite(value)) return nullptr;
  return std::round(value / step) * step;
}

// a number to about `digits` significant digits
json significant(double value, int digits) {
  if (!std::isfinite(value)) return nullptr;
  if (value == 0.0) return 0.0;
  const double magnitude = std::floor(std::log10(std::fabs(value)));
  return rounded(value, std::pow(10.0, magnitude - digits + 1));
}

json vec3(const Vec3& v, double step) {
  return json::array({rounded(v.x(), step), rounded(v.y(), step), rounded(v.z(), step)});
}

}  // namespace

std::string write_state_message(const StateMessage& state) {
  constexpr double kPositionStep_m = 1e-4;
  constexpr double kQuaternionStep = 1e-5;

  json message = {{"type", "state"}, {"version", kProtocolVersion}};
  message["time"] = rounded(state.time_s, 1e-4);

  json positions = json::array();
  for (const Vec3& p : state.body_positions) positions.push_back(vec3(p, kPositionStep_m));
  json orientations = json::array();
  for (const Quat& q : state.body_orientations) {
    orientations.push_back(
        json::array({rounded(q.w(), kQuaternionStep), rounded(q.x(), kQuaternionStep),
                     rounded(q.y(), kQuaternionStep), rounded(q.z(), kQuaternionStep)}));
  }
  message["bodies"] = {{"pos", std::move(positions)}, {"quat", std::move(orientations)}};

  json input = {{"present", state.input_present}};
  if (state.input_present) {
    json joints = json::array();
    json tracking = json::array();
    for (int j = 0; j < kJointCount; ++j) {
      joints.push_back(vec3(state.input_joints[j], kPositionStep_m));
      tracking.push_back(static_cast<int>(state.input_tracking[j]));
    }
    input["joints"] = std::move(joints);
    input["tracking"] = std::move(tracking);
  }
  message["input"] = std::move(input);

  message["P"] = vec3(state.p, kPositionStep_m);
  json theta = json::array();
  for (double t : state.theta) theta.push_back(significant(t, 5));
  message["theta"] = std::move(theta);
  message["pelvis_height"] = rounded(state.pelvis_height_m, kPositionStep_m);
  message["fps"] = rounded(state.fps, 0.1);
  message["realtime_factor"] = significant(state.realtime_factor, 4);
  message["falls"] = state.falls;
  message["paused"] = state.paused;
  message["controller"] = controller_choice_name(state.controller);
  message["input_health"] = {
      {"source", state.input.source},     {"frames", state.input.frames},
      {"reused", state.input.reused},     {"rejected", state.input.rejected},
      {"tracking", state.input.tracking}, {"age", rounded(state.input.seconds_since_frame, 1e-3)}};
  if (!state.game.empty()) {
    json score = json::object();
    // counts as integers, times to 1 ms
    for (const auto& [name, value] : state.game_score)
      score[name] = value == std::floor(value) && std::abs(value) < 1e15
                        ? json(static_cast<long long>(value))
                        : rounded(value, 1e-3);
    message["game"] = {{"name", state.game}, {"score", std::move(score)}};
  }
  if (!state.objects.empty()) {
    json objects = json::array();
    for (const StateObject& o : state.objects) {
      const Quat& q = o.orientation;
      objects.push_back(
          {{"kind", o.kind},
           {"pos", vec3(o.position, kPositionStep_m)},
           {"quat",
            json::array({rounded(q.w(), kQuaternionStep), rounded(q.x(), kQuaternionStep),
                         rounded(q.y(), kQuaternionStep), rounded(q.z(), kQuaternionStep)})},
           {"size", vec3(o.size, kPositionStep_m)}});
    }
    message["objects"] = std::move(objects);
  }
  // replace invalid UTF-8 in the loop's strings rather than throw
  return message.dump(-1, ' ', false, json::error_handler_t::replace);
}

}  // namespace kw

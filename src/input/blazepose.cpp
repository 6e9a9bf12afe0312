// BlazePose landmarks onto Kinect joints, and the JSON-lines reader.
#include "input/blazepose.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/file_io.h"
#include "input/performance_builder.h"
#include "input/text_fields.h"

namespace kw {

namespace {

using namespace input_detail;

// MediaPipe Pose landmark indices used here
enum Landmark : int {
  kLeftEar = 7,
  kRightEar = 8,
  kLeftShoulder = 11,
  kRightShoulder = 12,
  kLeftElbow = 13,
  kRightElbow = 14,
  kLeftWrist = 15,
  kRightWrist = 16,
  kLeftPinky = 17,
  kRightPinky = 18,
  kLeftIndex = 19,
  kRightIndex = 20,
  kLeftThumb = 21,
  kRightThumb = 22,
  kLeftHip = 23,
  kRightHip = 24,
  kLeftKnee = 25,
  kRightKnee = 26,
  kLeftAnkle = 27,
  kRightAnkle = 28,
  kLeftFootIndex = 31,
  kRightFootIndex = 32,
};

// Kinect joints with a landmark of their own
struct DirectJoint {
  Joint joint;
  int landmark;
};
constexpr DirectJoint kDirectJoints[] = {
    {Joint::kShoulderLeft, kLeftShoulder}, {Joint::kElbowLeft, kLeftElbow},
    {Joint::kWristLeft, kLeftWrist},       {Joint::kHandTipLeft, kLeftIndex},
    {Joint::kThumbLeft, kLeftThumb},       {Joint::kHipLeft, kLeftHip},
    {Joint::kKneeLeft, kLeftKnee},         {Joint::kAnkleLeft, kLeftAnkle},
    {Joint::kFootLeft, kLeftFootIndex},    {Joint::kShoulderRight, kRightShoulder},
    {Joint::kElbowRight, kRightElbow},     {Joint::kWristRight, kRightWrist},
    {Joint::kHandTipRight, kRightIndex},   {Joint::kThumbRight, kRightThumb},
    {Joint::kHipRight, kRightHip},         {Joint::kKneeRight, kRightKnee},
    {Joint::kAnkleRight, kRightAnkle},     {Joint::kFootRight, kRightFootIndex},
};

// where the inferred joints sit between their neighbours, measured on the Kinect v2 recordings
// under ../shared/data/kinect2/labanotation (a standing adult)
constexpr double kSpineMidFraction = 0.58;  // spine base -> spine shoulder
constexpr double kNeckFraction = 0.35;      // spine shoulder -> head
constexpr double kHandFraction = 0.5;       // wrist -> knuckle midpoint (pinky, index)

// a frame is ~3 kB of JSON; far longer lines are refused before parsing
constexpr size_t kMaxLineBytes = size_t{1} << 20;

int index(Joint j) {
  return static_cast<int>(j);
}

TrackingState weaker(TrackingState a, TrackingState b) {
  return std::min(a, b);
}

// an inferred joint is at best kInferred, and not tracked where a neighbour is not
TrackingState inferred_from(TrackingState a, TrackingState b) {
  return weaker(weaker(a, b), TrackingState::kInferred);
}

}  // namespace

BlazePoseOptions default_blazepose_options() {
  return {};
}

PersonFrame kinect_frame_from_blazepose(const BlazePoseLandmarks& landmarks, double time_s,
                                        const BlazePoseOptions& options) {
  // BlazePose (right, down, away) -> Kinect (sensor's left, up, away): a half turn about z
  std::array<Vec3, kBlazePoseLandmarkCount> p;
  std::array<TrackingState, kBlazePoseLandmarkCount> state;
  for (int i = 0; i < kBlazePoseLandmarkCount; ++i) {
    const Vec3& b = landmarks[i].position;
    p[i] = Vec3(-b.x(), -b.y(), b.z()) + options.hip_centre_m;
    const double v = landmarks[i].visibility;
    state[i] = v >= options.tracked_visibility    ? TrackingState::kTracked
               : v >= options.inferred_visibility ? TrackingState::kInferred
                                                  : TrackingState::kNotTracked;
  }
  PersonFrame frame;
  frame.time_s = time_s;
  for (const DirectJoint& d : kDirectJoints) {
    frame.positions[index(d.joint)] = p[d.landmark];
    frame.tracking[index(d.joint)] = state[d.landmark];
  }
  const auto set = [&frame](Joint j, const Vec3& position, TrackingState s) {
    frame.positions[index(j)] = position;
    frame.tracking[index(j)] = s;
  };
  set(Joint::kSpineBase, 0.5 * (p[kLeftHip] + p[kRightHip]),
      inferred_from(state[kLeftHip], state[kRightHip]));
  set(Joint::kSpineShoulder, 0.5 * (p[kLeftShoulder] + p[kRightShoulder]),
      inferred_from(state[kLeftShoulder], state[kRightShoulder]));
  set(Joint::kSpineMid,
      frame.at(Joint::kSpineBase) +
          kSpineMidFraction * (frame.at(Joint::kSpineShoulder) - frame.at(Joint::kSpineBase)),
      inferred_from(frame.state(Joint::kSpineBase), frame.state(Joint::kSpineShoulder)));
  set(Joint::kHead, 0.5 * (p[kLeftEar] + p[kRightEar]),
      inferred_from(state[kLeftEar], state[kRightEar]));
  set(Joint::kNeck,
      frame.at(Joint::kSpineShoulder) +
          kNeckFraction * (frame.at(Joint::kHead) - frame.at(Joint::kSpineShoulder)),
      inferred_from(frame.state(Joint::kSpineShoulder), frame.state(Joint::kHead)));
  const auto hand = [&](Joint j, int wrist, int pinky, int index_finger) {
    const Vec3 knuckles = 0.5 * (p[pinky] + p[index_finger]);
    set(j, p[wrist] + kHandFraction * (knuckles - p[wrist]),
        inferred_from(state[wrist], weaker(state[pinky], state[index_finger])));
  };
  hand(Joint::kHandLeft, kLeftWrist, kLeftPinky, kLeftIndex);
  hand(Joint::kHandRight, kRightWrist, kRightPinky, kRightIndex);
  return frame;
}

Performance parse_blazepose_jsonl(std::string_view text, const std::string& source,
                                  const BlazePoseOptions& options) {
  PerformanceBuilder performance("blazepose", source);
  LineReader lines(text, source);
  std::string_view line;
  double first_t = 0.0;
  while (lines.next(line)) {
    if (trim(line).empty()) continue;
    const FieldParser parse(source, lines.line());
    performance.check_room(parse);
    if (line.size() > kMaxLineBytes) {
      parse.fail("line of " + std::to_string(line.size()) + " bytes is too long for one frame");
    }
    nlohmann::json object;
    try {
      object = nlohmann::json::parse(line);
    } catch (const nlohmann::json::parse_error& e) {
      parse.fail("invalid JSON at column " + std::to_string(e.byte));
    } catch (const nlohmann::json::exception&) {
      // out_of_range: a number too large for a double (e.g. 1e99999)
      parse.fail("invalid JSON: a number out of range");
    }
    if (!object.is_object()) parse.fail("expected a JSON object {\"t\": ..., \"landmarks\": ...}");
    const auto t = object.find("t");
    if (t == object.end()) parse.fail("missing \"t\" (seconds)");
    if (!t->is_number()) parse.fail("\"t\" is not a number");
    const double time = t->get<double>();
    if (!std::isfinite(time) || std::abs(time) > kMaxAbsTime) parse.fail("absurd \"t\"");
    const auto list = object.find("landmarks");
    if (list == object.end()) parse.fail("missing \"landmarks\"");
    if (!list->is_array()) parse.fail("\"landmarks\" is not an array");
    if (performance.empty()) first_t = time;
    PersonFrame frame;
    if (list->empty()) {
      // the estimator saw nobody
      frame.time_s = time - first_t;
      frame.body_present = false;
    } else {
      if (list->size() != kBlazePoseLandmarkCount) {
        parse.fail("\"landmarks\" has " + std::to_string(list->size()) + " points, expected " +
                   std::to_string(kBlazePoseLandmarkCount) + " (or none)");
      }
      BlazePoseLandmarks landmarks;
      for (int i = 0; i < kBlazePoseLandmarkCount; ++i) {
        const nlohmann::json& point = (*list)[i];
        const std::string what = "landmark " + std::to_string(i);
        if (!point.is_array() || point.size() != 4) {
          parse.fail(what + " is not [x, y, z, visibility]");
        }
        double v[4];
        for (int k = 0; k < 4; ++k) {
          if (!point[k].is_number())
            parse.fail(what + " value " + std::to_string(k + 1) + " is not a number");
          v[k] = point[k].get<double>();
          if (!std::isfinite(v[k]) || std::abs(v[k]) > kMaxAbsCoordinate) {
            parse.fail("absurd " + what + " value " + std::to_string(k + 1));
          }
        }
        if (v[3] < 0.0 || v[3] > 1.0) parse.fail(what + " visibility is not in [0, 1]");
        landmarks[i] = {Vec3(v[0], v[1], v[2]), v[3]};
      }
      frame = kinect_frame_from_blazepose(landmarks, time - first_t, options);
    }
    performance.add(frame);
  }
  return std::move(performance).finish(text);
}

Performance read_blazepose_jsonl(const std::string& path, const BlazePoseOptions& options) {
  return parse_blazepose_jsonl(read_text_file(path, input_detail::kMaxFileBytes), path, options);
}

}  // namespace kw

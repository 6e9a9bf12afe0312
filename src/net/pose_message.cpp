#include "net/pose_message.h"

#include <nlohmann/json.hpp>
#include <string>

#include "input/blazepose.h"
#include "net/client_message.h"
#include "net/json_fields.h"

namespace kw {

namespace {

using net_detail::array_of;
using net_detail::fail;
using net_detail::number_in;
using nlohmann::json;

std::string joint_where(const char* field, int j) {
  return std::string(field) + "[" + std::to_string(j) + "] (" +
         std::string(joint_name(static_cast<Joint>(j))) + ")";
}

Vec3 position_from(const json& value, const std::string& where) {
  const json& xyz = array_of(value, where, 3);
  Vec3 p;
  for (int k = 0; k < 3; ++k) {
    p[k] = number_in(xyz[k], where + "[" + std::to_string(k) + "]", -kMaxPoseCoordinate_m,
                     kMaxPoseCoordinate_m);
  }
  return p;
}

// Kinect JointOrientation (w, x, y, z): unit, or all zero (the SDK's leaf joints) read as identity
Quat orientation_from(const json& value, const std::string& where) {
  const json& wxyz = array_of(value, where, 4);
  double q[4];
  for (int k = 0; k < 4; ++k) {
    q[k] = number_in(wxyz[k], where + "[" + std::to_string(k) + "]", -2.0, 2.0);
  }
  const Quat quat(q[0], q[1], q[2], q[3]);
  const double norm = quat.norm();
  if (norm == 0.0) return Quat::Identity();
  if (norm < 0.9 || norm > 1.1) {
    fail(where + ": quaternion norm " + std::to_string(norm) + " is not 1 (nor 0)");
  }
  return quat.normalized();
}

HandState hand_from(const json& value, const std::string& where) {
  const std::string& name = net_detail::string_field(value, where, 16);
  if (name == "unknown") return HandState::kUnknown;
  if (name == "not_tracked") return HandState::kNotTracked;
  if (name == "open") return HandState::kOpen;
  if (name == "closed") return HandState::kClosed;
  if (name == "lasso") return HandState::kLasso;
  fail(where + ": expected unknown, not_tracked, open, closed or lasso");
}

void read_kinect_fields(const json& message, PersonFrame* frame) {
  net_detail::check_known_fields(message, {"type", "version", "format", "time", "body", "joints",
                                           "tracking", "orientations", "hands"});
  // joints: required when a body is present
  const json* joints = net_detail::optional(message, "joints");
  if (!joints && frame->body_present) fail("missing field 'joints'");
  if (joints) {
    array_of(*joints, "joints", kJointCount);
    for (int j = 0; j < kJointCount; ++j) {
      frame->positions[j] = position_from((*joints)[j], joint_where("joints", j));
    }
    // tracking: default all tracked
    frame->tracking.fill(TrackingState::kTracked);
  }
  if (const json* tracking = net_detail::optional(message, "tracking")) {
    array_of(*tracking, "tracking", kJointCount);
    for (int j = 0; j < kJointCount; ++j) {
      const json& s = (*tracking)[j];
      if (!s.is_number_integer() || s.get<long long>() < 0 || s.get<long long>() > 2) {
        fail(joint_where("tracking", j) +
             ": expected 0 (not tracked), 1 (inferred) or 2 (tracked)");
      }
      frame->tracking[j] = static_cast<TrackingState>(s.get<int>());
    }
  }
  if (const json* orientations = net_detail::optional(message, "orientations")) {
    array_of(*orientations, "orientations", kJointCount);
    for (int j = 0; j < kJointCount; ++j) {
      frame->orientations[j] = orientation_from((*orientations)[j], joint_where("orientations", j));
    }
    frame->has_orientations = true;
  }
  if (const json* hands = net_detail::optional(message, "hands")) {
    if (!hands->is_object())
      fail("hands: expected an object, got " + std::string(hands->type_name()));
    net_detail::check_known_fields(*hands, {"left", "right"});
    if (const json* left = net_detail::optional(*hands, "left")) {
      frame->hand_left = hand_from(*left, "hands.left");
    }
    if (const json* right = net_detail::optional(*hands, "right")) {
      frame->hand_right = hand_from(*right, "hands.right");
    }
  }
}

void read_blazepose_fields(const json& message, PersonFrame* frame) {
  net_detail::check_known_fields(message,
                                 {"type", "version", "format", "time", "body", "landmarks"});
  const json* landmarks = net_detail::optional(message, "landmarks");
  if (!landmarks && frame->body_present) fail("missing field 'landmarks'");
  if (!landmarks) return;
  array_of(*landmarks, "landmarks", kBlazePoseLandmarkCount);
  BlazePoseLandmarks points;
  for (int i = 0; i < kBlazePoseLandmarkCount; ++i) {
    const std::string where = "landmarks[" + std::to_string(i) + "]";
    const json& value = array_of((*landmarks)[i], where, 3, 4);
    for (int k = 0; k < 3; ++k) {
      points[i].position[k] = number_in(value[k], where + "[" + std::to_string(k) + "]",
                                        -kMaxPoseCoordinate_m, kMaxPoseCoordinate_m);
    }
    // no visibility given: the sender vouches for the point
    points[i].visibility = value.size() == 4 ? number_in(value[3], where + "[3]", 0.0, 1.0) : 1.0;
  }
  // the same mapping as BlazePose files (input/blazepose.h)
  const bool present = frame->body_present;
  *frame = kinect_frame_from_blazepose(points, frame->time_s);
  frame->body_present = present;
}

}  // namespace

PersonFrame pose_from_json(const json& message) {
  if (!message.is_object()) fail("expected a JSON object, got " + std::string(message.type_name()));
  PersonFrame frame;
  frame.time_s = number_in(net_detail::required(message, "time"), "time", 0.0, kMaxPoseTime_s);
  if (const json* body = net_detail::optional(message, "body")) {
    if (!body->is_boolean()) fail("body: expected true or false");
    frame.body_present = body->get<bool>();
  }
  std::string format = "kinect";
  if (const json* f = net_detail::optional(message, "format")) {
    format = net_detail::string_field(*f, "format", 16);
  }
  if (format == "kinect") {
    read_kinect_fields(message, &frame);
  } else if (format == "blazepose") {
    read_blazepose_fields(message, &frame);
  } else {
    fail("format: expected kinect or blazepose");
  }
  return frame;
}

namespace {

// the protocol's name of a hand state (hand_from's inverse)
const char* hand_name(HandState state) {
  switch (state) {
    case HandState::kNotTracked:
      return "not_tracked";
    case HandState::kOpen:
      return "open";
    case HandState::kClosed:
      return "closed";
    case HandState::kLasso:
      return "lasso";
    default:
      return "unknown";
  }
}

}  // namespace

json pose_message_json(const PersonFrame& frame, const PoseMessageParts& parts) {
  json m = {{"type", "pose"}, {"version", 1}, {"time", frame.time_s}};
  if (!frame.body_present) {
    m["body"] = false;
    return m;
  }
  json joints = json::array(), tracking = json::array(), orientations = json::array();
  for (int j = 0; j < kJointCount; ++j) {
    const Vec3& p = frame.positions[j];
    joints.push_back({p.x(), p.y(), p.z()});
    tracking.push_back(static_cast<int>(frame.tracking[j]));
    const Quat& q = frame.orientations[j];
    orientations.push_back({q.w(), q.x(), q.y(), q.z()});
  }
  m["joints"] = std::move(joints);
  if (parts.tracking) m["tracking"] = std::move(tracking);
  if (parts.orientations && frame.has_orientations) m["orientations"] = std::move(orientations);
  if (parts.hands) {
    json hands = json::object();
    if (frame.hand_left != HandState::kUnknown) hands["left"] = hand_name(frame.hand_left);
    if (frame.hand_right != HandState::kUnknown) hands["right"] = hand_name(frame.hand_right);
    if (!hands.empty()) m["hands"] = std::move(hands);
  }
  return m;
}

std::string write_pose_message(const PersonFrame& frame, const PoseMessageParts& parts) {
  return pose_message_json(frame, parts).dump();
}

PersonFrame parse_pose_message(std::string_view text) {
  const ClientMessage message = parse_client_message(text);
  if (message.kind != ClientMessage::Kind::kPose) fail("type: expected pose");
  return message.pose;
}

}  // namespace kw

#include "live/viewer_stream.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "kinematics/forward_kinematics.h"
#include "kinematics/heading.h"

namespace kw {
namespace {

nlohmann::json vec(const Vec3& v) {
  return {v.x(), v.y(), v.z()};
}

}  // namespace

ViewerStream::ViewerStream(const Skeleton& skeleton, std::string source) : skeleton_(skeleton) {
  state_.input.source = std::move(source);
  build_scene();
}

void ViewerStream::set_choices(std::vector<std::string> recordings,
                               std::vector<std::string> games) {
  recordings_ = std::move(recordings);
  games_ = std::move(games);
  build_scene();
}

void ViewerStream::set_source(std::string source) {
  state_.input.source = std::move(source);
  build_scene();
}

void ViewerStream::build_scene() {
  nlohmann::json bodies = nlohmann::json::array();
  for (const Body& b : skeleton_.bodies) {
    nlohmann::json g;
    g["shape"] = b.geom.shape == Shape::kCapsule ? "capsule"
                 : b.geom.shape == Shape::kBox   ? "box"
                                                 : "sphere";
    g["from"] = vec(b.geom.from);
    g["to"] = vec(b.geom.to);
    g["radius"] = b.geom.radius;
    g["half_size"] = vec(b.geom.half_size);
    bodies.push_back({{"name", b.name}, {"parent", b.parent}, {"geom", g}});
  }
  scene_ = nlohmann::json{{"type", "scene"},           {"version", 1},
                          {"bodies", bodies},          {"source", state_.input.source},
                          {"recordings", recordings_}, {"games", games_}}
               .dump();
  scene_changed_ = true;
}

void ViewerStream::set_game(std::string game, std::vector<std::pair<std::string, double>> score,
                            std::vector<StateObject> objects) {
  state_.game = std::move(game);
  state_.game_score = std::move(score);
  state_.objects = std::move(objects);
}

ViewerRequests ViewerStream::handle_commands(WebServer& server, PlaySession& session,
                                             bool& paused) {
  ViewerRequests requests;
  ControlCommand c;
  while (server.pop_command(&c)) {
    switch (c.kind) {
      case ControlKind::kPause:
        paused = true;
        break;
      case ControlKind::kResume:
        paused = false;
        break;
      case ControlKind::kReset:
        session.reset();
        break;
      case ControlKind::kController:
        session.theta_source().use_table(c.controller == ControllerChoice::kParameterized);
        break;
      case ControlKind::kPush: {
        // the direction in the character's heading frame (0 forward, 90 left)
        const double yaw = session.walker().heading_yaw() + c.push_direction_deg * M_PI / 180.0;
        session.walker().push_once(c.push_force_n * Vec3(std::cos(yaw), std::sin(yaw), 0.0),
                                   c.push_duration_s);
        break;
      }
      case ControlKind::kGame:
        requests.game = c.name;
        break;
      case ControlKind::kFire:
        requests.fire.push_back(c);
        break;
      case ControlKind::kRecording:
        requests.recording = c.name;
        break;
    }
  }
  return requests;
}

void ViewerStream::broadcast(WebServer& server, const PlaySession& session,
                             const PersonFrame* input, bool paused) {
  // the scene to newcomers at once (a state may overtake it for a busy client: the next
  // second's copy covers that) and to everyone about once a second
  const std::uint64_t clients = server.counters().clients_total;
  if (broadcasts_++ % 60 == 0 || clients != clients_seen_ || scene_changed_) {
    server.broadcast(scene_);
    clients_seen_ = clients;
    scene_changed_ = false;
  }
  const Simulation& sim = session.walker().simulation();
  if (input) last_input_time_s_ = sim.time();
  const GlobalPose g = forward_kinematics(skeleton_, sim.pose());
  state_.time_s = sim.time();
  state_.body_positions.assign(g.positions.begin(), g.positions.end());
  state_.body_orientations.assign(g.orientations.begin(), g.orientations.end());
  // the person's joints beside the character: 1 m to its left, in its heading
  state_.input_present = session.person().has_value();
  if (state_.input_present) {
    const PersonPose& p = *session.person();
    const HeadingFrame h = heading_frame(sim.root_position(), sim.body_orientation(0));
    const Quat person_heading = heading_rotation(p.orientation[0]);
    const Vec3 pelvis = p.joints[static_cast<int>(Joint::kSpineBase)];
    for (int j = 0; j < kJointCount; ++j) {
      const Vec3 local =
          person_heading.conjugate() * (p.joints[j] - Vec3(pelvis.x(), pelvis.y(), 0));
      state_.input_joints[j] =
          horizontal(sim.root_position()) + 1.0 * h.left() + h.rotation * local;
      state_.input_tracking[j] = input ? input->tracking[j] : TrackingState::kInferred;
    }
  }
  const ModulationParams& P = session.p();
  state_.p = {P.x, P.y, P.z};
  const auto th = session.theta().to_array();
  state_.theta.assign(th.begin(), th.end());
  state_.pelvis_height_m = sim.root_position().z();
  state_.falls = static_cast<int>(session.stats().falls);
  state_.paused = paused;
  state_.controller = session.theta_source().parameterized() ? ControllerChoice::kParameterized
                                                             : ControllerChoice::kBaseline;
  state_.input.frames = session.stats().input_frames;
  state_.input.reused = session.stats().input_frames_reused;
  state_.input.tracking = session.person_weight() >= 1.0;
  state_.input.rejected = status_.rejected;
  state_.input.seconds_since_frame = std::max(0.0, sim.time() - last_input_time_s_);
  state_.fps = status_.fps;
  state_.realtime_factor = status_.realtime_factor;
  server.broadcast(write_state_message(state_));
}

}  // namespace kw

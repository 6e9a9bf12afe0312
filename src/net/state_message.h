// The state the real-time loop streams to viewers (docs/protocol.md, "state"), ~60 times a second.
// The loop keeps one StateMessage, refills it each time (its vectors keep their capacity) and hands
// write_state_message()'s text to WebServer::broadcast().
//
// Numbers are rounded to what a viewer can show (positions 0.1 mm, quaternions 1e-5, other values
// 4-6 significant digits) to keep a message to a few kilobytes.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/conventions.h"
#include "input/person_frame.h"
#include "net/control_command.h"

namespace kw {

// How the person's input is doing, for the viewer's status line.
struct InputHealth {
  std::string source = "none";     // "ws", "kinect-csv", "recording:<name>", ... (loop's words)
  std::uint64_t frames = 0;        // input frames used so far
  std::uint64_t reused = 0;        // ticks that reused the previous frame (late or missing)
  std::uint64_t rejected = 0;      // frames or messages refused (malformed, NaN, absurd)
  bool tracking = false;           // a person is tracked now
  double seconds_since_frame = 0;  // age of the newest input frame, s
};

// A game object for viewers (docs/protocol.md, "objects"): a shape and its pose.
struct StateObject {
  std::string kind;  // "stone", "box", "bullet" (spheres and boxes), "stick", "gun" (held)
  Vec3 position = Vec3::Zero();  // the shape's centre, m, world
  Quat orientation = Quat::Identity();
  // MuJoCo geom size, m: stone, bullet: radius (first entry); box, gun: half sizes; stick:
  // radius and half length of a capsule along its local z
  Vec3 size = Vec3::Zero();
};

struct StateMessage {
  double time_s = 0.0;  // simulation time, s
  // the character's bodies in the world (MuJoCo frame: m, z up), in the order of the character
  // definition the viewer was sent; orientations as (w, x, y, z) when written
  std::vector<Vec3> body_positions;
  std::vector<Quat> body_orientations;
  // the person's pose as the loop places it in the world beside the character (m, z up)
  bool input_present = false;
  std::array<Vec3, kJointCount> input_joints{};
  std::array<TrackingState, kJointCount> input_tracking{};
  Vec3 p = Vec3::Zero();      // the paper's P = (P_x, P_y, P_z), m (§4.1)
  std::vector<double> theta;  // the blended controller parameters θ (§5)
  double pelvis_height_m = 0.0;
  double fps = 0.0;              // target poses per second achieved
  double realtime_factor = 0.0;  // simulated seconds per wall-clock second
  int falls = 0;
  bool paused = false;
  ControllerChoice controller = ControllerChoice::kParameterized;
  InputHealth input;
  // a game being played: its name and score fields (written only when game is not empty) and its
  // objects in play and held
  std::string game;
  std::vector<std::pair<std::string, double>> game_score;
  std::vector<StateObject> objects;
};

// The message's JSON text (one line, no trailing newline).
std::string write_state_message(const StateMessage& state);

}  // namespace kw

// The live loop's side of the browser viewer (docs/protocol.md): the scene (the character's
// bodies and shapes, and what the viewer may choose from), the state twice per 30 Hz frame, and
// the viewer's control commands applied to the session. Never blocks: the server drops states
// for slow clients.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "live/play_session.h"
#include "net/state_message.h"
#include "net/web_server.h"

namespace kw {

// The loop's own pace and input counts, for the viewer's status line.
struct StreamStatus {
  double fps = 0.0;              // target poses (30 Hz frames) per wall-clock second achieved
  double realtime_factor = 0.0;  // simulated seconds per wall-clock second
  std::uint64_t rejected = 0;    // input frames or messages refused so far
};

// What a viewer asked for that only the loop can do (it owns the sources and the games); empty
// strings: nothing asked.
struct ViewerRequests {
  std::string recording;             // a name from the scene's "recordings", or "live"
  std::string game;                  // a game's name, or "none"
  std::vector<ControlCommand> fire;  // the fire commands (boxes and guns), in order
};

class ViewerStream {
 public:
  ViewerStream(const Skeleton& skeleton, std::string source);

  // What the viewer's choosers offer (names as the loop knows them) and the input now playing;
  // the scene is sent again at once so that viewers see the change.
  void set_choices(std::vector<std::string> recordings, std::vector<std::string> games);
  void set_source(std::string source);
  void set_status(const StreamStatus& status) { status_ = status; }

  // {"type":"scene", ...}: bodies in the order of the state's body arrays, with their shapes
  const std::string& scene_message() const { return scene_; }
  // the game being played (empty: none), its score and objects, for the following states
  void set_game(std::string game, std::vector<std::pair<std::string, double>> score,
                std::vector<StateObject> objects);
  // applies the queued commands (pause/resume, reset, controller switch, push); returns the
  // requests for the loop (recording, game)
  ViewerRequests handle_commands(WebServer& server, PlaySession& session, bool& paused);
  // the state now (after a step, or halfway through one); the scene again to clients that just
  // joined and about once a second to all
  void broadcast(WebServer& server, const PlaySession& session, const PersonFrame* input,
                 bool paused);

 private:
  void build_scene();

  const Skeleton& skeleton_;
  StateMessage state_;
  long broadcasts_ = 0;
  std::uint64_t clients_seen_ = 0;  // clients_total at the last scene
  bool scene_changed_ = false;
  double last_input_time_s_ = 0.0;  // simulation time of the newest input frame
  std::vector<std::string> recordings_, games_;
  StreamStatus status_;
  std::string scene_;
};

}  // namespace kw

// The live loop's side of the browser viewer (docs/protocol.md): the scene (the character's
// bodies and shapes), the state after every step, and the viewer's control commands applied to
// the session. Never blocks: the server drops states for slow clients.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "live/play_session.h"
#include "net/state_message.h"
#include "net/web_server.h"

namespace kw {

class ViewerStream {
 public:
  ViewerStream(const Skeleton& skeleton, std::string source);

  // {"type":"scene", ...}: bodies in the order of the state's body arrays, with their shapes
  std::string scene_message() const;
  // applies the queued commands (pause/resume, reset, controller switch, push); the ones for the
  // loop that owns games and sources (game, recording, fire) go to `for_loop` if given
  void handle_commands(WebServer& server, PlaySession& session, bool& paused,
                       std::vector<ControlCommand>* for_loop = nullptr);
  // the game being played (empty: none), its score and objects, for the following states
  void set_game(std::string game, std::vector<std::pair<std::string, double>> score,
                std::vector<StateObject> objects);
  // the state after a step; the scene again about once a second for clients that joined late
  void broadcast(WebServer& server, const PlaySession& session, const PersonFrame* input,
                 bool paused);

 private:
  const Skeleton& skeleton_;
  StateMessage state_;
  long broadcasts_ = 0;
  std::string scene_;
};

}  // namespace kw

// Everything one play needs (docs/design.md §9, §11): the MuJoCo model, the live session on it
// and, for a game, the game's rules. The plain play world is built here; a game's world
// (games/game_world.h) is the same with its objects added to the model and its rules attached.
// The play loop (play_loop.h) knows a game only through PlayRules.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "character/mjcf.h"
#include "live/play_session.h"
#include "net/state_message.h"
#include "sim/mujoco_model.h"

namespace kw {

// What a game adds to the loop's 30 Hz frame (games/game.h implements it).
class PlayRules {
 public:
  virtual ~PlayRules() = default;

  // One frame: the rules' own doings around session.tick(input, mid_frame). Always the same
  // session.
  virtual void tick(PlaySession& session, const PersonFrame* input,
                    const std::function<void()>& mid_frame) = 0;
  // the viewer's fire key: a shot from that hand at the next frame
  virtual void fire(Side hand) = 0;
  // for the viewer and the result: the game's name, its score as (name, value) pairs, its objects
  virtual std::string name() const = 0;
  virtual std::vector<std::pair<std::string, double>> score() const = 0;
  virtual std::vector<StateObject> objects(const Simulation& sim) const = 0;
  // what the score alone would not say (a boxes game without a shot), for the result's "notes"
  virtual std::vector<std::string> notes() const { return {}; }
};

struct PlayWorld {
  ModelPtr model;
  std::unique_ptr<PlaySession> session;  // on `model`
  std::unique_ptr<PlayRules> rules;      // a game's, null without one; destroyed first
};

// The plain play world: the character's model from `mjcf` (a game passes its own, with its
// objects) and a session on it with θ from `theta`.
std::unique_ptr<PlayWorld> make_play_world(const Skeleton& skeleton,
                                           std::shared_ptr<const ReferenceMotion> walk,
                                           const ThetaSource& theta,
                                           const PlayOptions& options = {},
                                           const MjcfOptions& mjcf = default_mjcf_options());

}  // namespace kw

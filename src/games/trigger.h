// When a gun fires (docs/design.md §11, game 2): once each time the person closes that hand.
//
// Edge-triggered: a closing fires exactly one bullet, however long the hand stays closed.
// - Kinect hand state (PersonFrame::hand_left/right): "closed" closes the trigger, "open" and
//   "lasso" release it; "unknown" and "not tracked" change nothing (a flicker of lost tracking
//   between two closed frames is not a new closing).
// - Sources that never report a hand state (webcam/BlazePose, Kinect CSV files, the keyboard)
//   use a gesture instead: *pointing*, the arm straight (wrist to shoulder at least
//   point_straightness of the arm's length) with the wrist no lower than point_drop_m below the
//   shoulder. Pointing closes the trigger; bending the arm or lowering it (with some hysteresis)
//   releases it. So a player points at a box to shoot it, and points again to shoot again.
// - A key: fire() (the viewer's "fire" control message) fires one bullet at the next frame.
#pragma once

#include "character/skeleton.h"
#include "input/person_frame.h"

namespace kw {

struct TriggerOptions {
  double point_straightness = 0.95;    // |wrist − shoulder| / (upper arm + forearm) to point
  double release_straightness = 0.88;  // below this the pointing ends
  double point_drop_m = 0.15;          // m; the wrist may be this far below the shoulder and point
  double release_drop_m = 0.3;         // m; lower than this the pointing ends
};

inline TriggerOptions default_trigger_options() {
  return {};
}

class HandTrigger {
 public:
  explicit HandTrigger(Side hand, TriggerOptions options = default_trigger_options())
      : hand_(hand), options_(options) {}

  // The frame's trigger state; true when it fires (a new closing, or a key since the last frame).
  // A missing frame (nullptr) keeps the state and never fires except for a key.
  bool update(const PersonFrame* frame);
  // a key press: one shot at the next update
  void fire() { key_ = true; }
  bool closed() const { return closed_; }
  // whether the hand-state source has been seen (the gesture is not used then)
  bool uses_hand_state() const { return saw_hand_state_; }

 private:
  bool pointing(const PersonFrame& frame) const;

  Side hand_;
  TriggerOptions options_;
  bool closed_ = false;
  bool saw_hand_state_ = false;
  bool key_ = false;
};

}  // namespace kw

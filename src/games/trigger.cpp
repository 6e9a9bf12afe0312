#include "games/trigger.h"

namespace kw {

bool HandTrigger::pointing(const PersonFrame& f) const {
  const bool left = hand_ == Side::kLeft;
  const Joint shoulder = left ? Joint::kShoulderLeft : Joint::kShoulderRight;
  const Joint elbow = left ? Joint::kElbowLeft : Joint::kElbowRight;
  const Joint wrist = left ? Joint::kWristLeft : Joint::kWristRight;
  for (Joint j : {shoulder, elbow, wrist})
    if (f.state(j) == TrackingState::kNotTracked) return false;
  const Vec3 s = f.at(shoulder), e = f.at(elbow), w = f.at(wrist);
  const double arm = (e - s).norm() + (w - e).norm();
  if (!(arm > 0.0)) return false;
  const double straight = (w - s).norm() / arm;
  // camera space is y up (person_frame.h); calibration's tilt of a few degrees does not matter
  const double drop = s.y() - w.y();
  if (closed_) return straight >= options_.release_straightness && drop <= options_.release_drop_m;
  return straight >= options_.point_straightness && drop <= options_.point_drop_m;
}

bool HandTrigger::update(const PersonFrame* frame) {
  bool fire = key_;
  key_ = false;
  if (!frame || !frame->body_present) return fire;
  const HandState state = hand_ == Side::kLeft ? frame->hand_left : frame->hand_right;
  bool now = closed_;
  if (state == HandState::kClosed || state == HandState::kOpen || state == HandState::kLasso) {
    saw_hand_state_ = true;
    now = state == HandState::kClosed;
  } else if (!saw_hand_state_) {
    now = pointing(*frame);
  }
  fire = fire || (now && !closed_);
  closed_ = now;
  return fire;
}

}  // namespace kw

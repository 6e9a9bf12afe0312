// Pushes: the only outside force a reported run may see, always named and logged
// (docs/design.md §3).
#pragma once

#include <string>

#include "core/conventions.h"

namespace kw {

// A push of `force_n` newtons along `direction` (heading-free world axes: x forward, y left) at
// the chest's centre of mass, for `duration_s`, first at `first_s` and then every `every_s`.
struct PushSchedule {
  double force_n = 0.0;
  double duration_s = 0.2;
  double every_s = 4.0;
  double first_s = 2.0;
  Vec3 direction = kLeft;

  bool active() const { return force_n != 0.0; }
  // whether a push acts at time t
  bool acting(double t) const;
  // the force at the chest at time t (zero between pushes)
  Vec3 force_at(double t) const { return acting(t) ? Vec3(force_n * direction) : Vec3::Zero(); }
};

// "FORCE_N,DURATION_S,EVERY_S[,FIRST_S]" (the command line's --push; first at 2 s unless given);
// direction separately
PushSchedule parse_push(const std::string& text, const Vec3& direction);

}  // namespace kw

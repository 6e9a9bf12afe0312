// The character and its synthesised base walk as a reference, shared by the controller's tests.
#pragma once

#include <memory>

#include "character/character.h"
#include "controller/simulated_frame.h"
#include "kinematics/forward_kinematics.h"
#include "reference/base_walk.h"
#include "reference/reference_motion.h"

namespace kw::testing {

inline const Skeleton& character() {
  static const Skeleton sk = make_character();
  return sk;
}

inline std::shared_ptr<const ReferenceMotion> walk() {
  static auto r =
      std::make_shared<const ReferenceMotion>(character(), synthesize_base_walk(character()));
  return r;
}

// the simulation exactly on the reference at frame k, moving with the reference's horizontal
// velocity
inline SimulatedFrame on_reference(int k) {
  SimulatedFrame s;
  s.pose = walk()->frame(k);
  s.global = forward_kinematics(character(), s.pose);
  s.root_velocity = (walk()->frame(k).root_position - walk()->frame(k - 1).root_position) * 30.0;
  s.root_velocity.z() = 0;
  return s;
}

}  // namespace kw::testing

// The character and its synthesised base walk as a reference, shared by the controller's tests.
#pragma once

#include <memory>

#include "character/character.h"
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

}  // namespace kw::testing

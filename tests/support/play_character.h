// The character and the base walk that the play loop's and the games' tests play on, built once
// per test process.
#pragma once

#include <memory>
#include <string>

#include "character/character.h"
#include "motion/retarget.h"
#include "reference/reference_motion.h"

namespace kw::test {

struct PlayCharacter {
  Skeleton sk = make_character();
  std::shared_ptr<const ReferenceMotion> walk = std::make_shared<const ReferenceMotion>(
      sk, load_motion_bvh(sk, std::string(KW_DATA_DIR) + "/base_walk.bvh"));
};

inline const PlayCharacter& play_character() {
  static const PlayCharacter c;
  return c;
}

}  // namespace kw::test

// The character and the walk that the play loop's and the games' tests play on, built once per
// test process: the surging base walk (data/base_walk_surging.bvh), the walk the baseline θ these
// tests walk with and the shipped tables were made for.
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
      sk, load_motion_bvh(sk, std::string(KW_DATA_DIR) + "/base_walk_surging.bvh"));
};

inline const PlayCharacter& play_character() {
  static const PlayCharacter c;
  return c;
}

}  // namespace kw::test

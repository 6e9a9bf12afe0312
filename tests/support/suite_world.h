// The robustness suite's world as `kw robustness` sets it up without options: the character, the
// base walk, the default contacts and the legacy controller at Kt 120, the baseline θ.
#pragma once

#include <memory>

#include "character/character.h"
#include "motion/retarget.h"
#include "robustness/case_runner.h"
#include "support/test_data.h"

namespace kw::test {

inline SuiteWorld base_walk_suite_world() {
  SuiteWorld w;
  w.skeleton = make_character();
  w.model = load_model(make_mjcf(w.skeleton, w.world));
  w.base_walk = load_motion_bvh(w.skeleton, project_data("base_walk.bvh"));
  w.reference = std::make_shared<const ReferenceMotion>(w.skeleton, w.base_walk);
  w.theta = baseline_theta();
  return w;
}

}  // namespace kw::test

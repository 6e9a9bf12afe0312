// A robustness suite's world for the baseline: the character, the surging base walk the baseline θ
// was tuned on (data/base_walk_surging.bvh), the default contacts, the legacy controller at Kt 120
// and the baseline θ.
#pragma once

#include <memory>

#include "character/character.h"
#include "motion/retarget.h"
#include "params/theta_file.h"
#include "robustness/case_runner.h"
#include "support/test_data.h"

namespace kw::test {

inline SuiteWorld base_walk_suite_world() {
  SuiteWorld w;
  w.skeleton = make_character();
  w.model = load_model(make_mjcf(w.skeleton, w.world));
  w.base_walk = load_motion_bvh(w.skeleton, project_data("base_walk_surging.bvh"));
  w.reference = std::make_shared<const ReferenceMotion>(w.skeleton, w.base_walk);
  w.theta = baseline_theta();
  return w;
}

// The shipped default's world: data/base_walk.bvh, data/theta/default.json's θ and its controller
// block, the default contacts.
inline SuiteWorld default_suite_world() {
  SuiteWorld w;
  w.skeleton = make_character();
  w.model = load_model(make_mjcf(w.skeleton, w.world));
  w.base_walk = load_motion_bvh(w.skeleton, project_data("base_walk.bvh"));
  w.reference = std::make_shared<const ReferenceMotion>(w.skeleton, w.base_walk);
  const ThetaFile shipped = read_theta_file(project_data("theta/default.json"));
  w.theta = shipped.theta;
  apply_controller_block(shipped.controller, w.rollout);
  return w;
}

}  // namespace kw::test

// Robustness suites' worlds for tests: the character and the default contacts, on a base walk
// with a θ.
#pragma once

#include <memory>
#include <string>

#include "character/character.h"
#include "motion/retarget.h"
#include "params/theta_file.h"
#include "robustness/case_runner.h"
#include "support/test_data.h"

namespace kw::test {

// the character walking the project's `walk` (a file under data/), the baseline θ
inline SuiteWorld suite_world_on(const std::string& walk) {
  SuiteWorld w;
  w.skeleton = make_character();
  w.model = load_model(make_mjcf(w.skeleton, w.world));
  w.base_walk = load_motion_bvh(w.skeleton, project_data(walk));
  w.reference = std::make_shared<const ReferenceMotion>(w.skeleton, w.base_walk);
  w.theta = baseline_theta();
  return w;
}

// The baseline's: the surging base walk the baseline θ was tuned on (data/base_walk_surging.bvh),
// the legacy controller at Kt 120 and the baseline θ.
inline SuiteWorld base_walk_suite_world() {
  return suite_world_on("base_walk_surging.bvh");
}

// The shipped default's: data/base_walk.bvh, data/theta/default.json's θ and its controller block.
inline SuiteWorld default_suite_world() {
  SuiteWorld w = suite_world_on("base_walk.bvh");
  const ThetaFile shipped = read_theta_file(project_data("theta/default.json"));
  w.theta = shipped.theta;
  apply_controller_block(shipped.controller, w.rollout);
  return w;
}

}  // namespace kw::test

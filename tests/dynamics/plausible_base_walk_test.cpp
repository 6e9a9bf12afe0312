// The centre-of-mass base walk (reference/base_walk.h, RootPath::kCentreOfMass) against issue 16's
// goals for a walk a person could have walked, measured by inverse dynamics.
#include <gtest/gtest.h>

#include "character/character.h"
#include "dynamics/reference_dynamics.h"
#include "reference/base_walk.h"

namespace kw {
namespace {

const ReferenceDynamics& dynamics() {
  static const Skeleton sk = make_character();
  static const ReferenceDynamics r =
      reference_dynamics(sk, synthesize_base_walk(sk, plausible_gait()));
  return r;
}

TEST(PlausibleBaseWalk, CentreOfMassSpeedSwingsWithinTwentyPercent) {
  const ReferenceDynamics& r = dynamics();
  EXPECT_GE(r.cm_speed_min_mps, 0.8 * r.mean_speed_mps);
  EXPECT_LE(r.cm_speed_max_mps, 1.2 * r.mean_speed_mps);
  EXPECT_GE(r.mean_speed_mps, 1.2);
  EXPECT_LE(r.mean_speed_mps, 1.4);
}

TEST(PlausibleBaseWalk, FloorForcesAreAPersons) {
  const ReferenceDynamics& r = dynamics();
  EXPECT_LE(r.grf_horizontal_max_g, 0.25);
  EXPECT_GT(r.grf_vertical_min_bw, 0.0);
  EXPECT_LT(r.grf_vertical_max_bw, 1.5);
  EXPECT_LT(r.friction_needed, 0.3);
}

// Not met yet, so not asserted: the centre of pressure lies outside the support polygon in about
// two thirds of the frames (cop_outside_share 0.69, up to 0.44 m behind or ahead of the stance
// foot). The CM path is prescribed without regard to where the feet are, and the motion's rate of
// angular momentum moves the COP by up to ~0.3 m; a CM path solved from a COP path under the feet
// (ZMP-style, including the angular momentum) is the next step.

}  // namespace
}  // namespace kw

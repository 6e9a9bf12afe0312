// The centre-of-mass base walk (reference/base_walk.h, RootPath::kCentreOfMass) against issue 16's
// goals for a walk a person could have walked, measured by inverse dynamics.
#include <gtest/gtest.h>

#include "character/character.h"
#include "character/mjcf.h"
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

// The twist the walk asks of the floor (the moment about the vertical at the centre of pressure)
// is within what the soles' contact patch holds (character/mjcf.h, torsional_friction()).
TEST(PlausibleBaseWalk, TheSolesHoldItsTwist) {
  const ReferenceDynamics& r = dynamics();
  EXPECT_GT(r.free_moment_max_nm, 1.0);
  EXPECT_LE(r.torsion_needed_m, default_mjcf_options().torsional_friction());
}

// The centre of pressure stays under the feet: the support polygon is the sole corners on the
// floor (reference_dynamics.h), so a foot rolling on its heel or front edge supports only there.
TEST(PlausibleBaseWalk, CentreOfPressureStaysUnderTheFeet) {
  const ReferenceDynamics& r = dynamics();
  EXPECT_LE(r.cop_outside_share, 0.05);
  EXPECT_LE(r.cop_outside_max_m, 0.02);
}

}  // namespace
}  // namespace kw

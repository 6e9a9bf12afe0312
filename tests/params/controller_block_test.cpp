// Tests for the controller block (params/controller_block.h): read and written as θ files and
// tables carry it, applied onto the rollout options, and a table's block kept in its settings.
#include "params/controller_block.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "params/param_table.h"
#include "params/test_table.h"

namespace kw {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;

const json_fields::Where kWhere{"t.json", "controller"};

std::string error_of(const json& j, OtherFields others = OtherFields::kRefused) {
  try {
    controller_block_from_json(j, kWhere, others);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ControllerBlock, TheDefaultControllerIsKtAndHeadingGainAlone) {
  EXPECT_EQ(to_json(controller_block_of(RolloutOptions{})),
            (json{{"heading_gain", 0.0}, {"kt", 120.0}}));
  EXPECT_EQ(to_json(ControllerBlock{}), json::object());
}

TEST(ControllerBlock, RoundTripsThroughJsonAndTheRolloutOptions) {
  const json j = {{"kt", 400.0},
                  {"heading_gain", 0.1},
                  {"feedforward_mended", true},
                  {"compliance", {0.5, 0.5, 0.5, 0.05}},
                  {"compliance_swing_leg_only", true},
                  {"compliance_touchdown_s", 0.05},
                  {"compliance_before_touchdown_m", 0.01},
                  {"compliance_stance_ankle_pitch", 0.5},
                  {"flat_stance_foot", true},
                  {"extension_holds_swing_hip", true},
                  {"stance_height_servo", 0.5},
                  {"mean_step_velocity", true},
                  {"swing_lift_airborne", true},
                  {"early_coronal_placement", true}};
  const ControllerBlock b = controller_block_from_json(j, kWhere, OtherFields::kRefused);
  EXPECT_EQ(to_json(b), j);
  RolloutOptions rollout;
  apply_controller_block(b, rollout);
  EXPECT_EQ(rollout.gains.kt, 400.0);
  EXPECT_EQ(rollout.gains.dt, TrackingGains::critically_damped(400.0).dt);
  EXPECT_EQ(rollout.controller.heading_gain, 0.1);
  EXPECT_TRUE(rollout.controller.mends.any());
  EXPECT_EQ(rollout.compliance.knee, 0.5);
  EXPECT_EQ(rollout.compliance.touchdown_s, 0.05);
  EXPECT_EQ(rollout.compliance.before_touchdown_m, 0.01);
  EXPECT_EQ(rollout.compliance.stance_ankle_pitch, 0.5);
  EXPECT_TRUE(rollout.controller.flat_stance_foot);
  EXPECT_TRUE(rollout.controller.extension_holds_swing_hip);
  EXPECT_EQ(rollout.controller.stance_height_servo, 0.5);
  EXPECT_TRUE(rollout.controller.mean_step_velocity);
  EXPECT_TRUE(rollout.controller.swing_lift_airborne);
  EXPECT_TRUE(rollout.controller.early_coronal_placement);
  EXPECT_EQ(to_json(controller_block_of(rollout)), j);
}

// a θ tuned under one mend must come back under that mend alone, not all of them
TEST(ControllerBlock, SingleMendsAreNamed) {
  const json j = {{"feedforward_mends", {"extension_rates"}}, {"quadratic_target", true}};
  const ControllerBlock b = controller_block_from_json(j, kWhere, OtherFields::kRefused);
  EXPECT_EQ(to_json(b), j);
  RolloutOptions rollout;
  apply_controller_block(b, rollout);
  EXPECT_TRUE(rollout.controller.mends.extension_rates);
  EXPECT_FALSE(rollout.controller.mends.first_frame_rates);
  EXPECT_FALSE(rollout.controller.mends.stance_foot_weight);
  EXPECT_TRUE(rollout.quadratic_target);
  EXPECT_EQ(to_json(controller_block_of(rollout)), (json{{"feedforward_mends", {"extension_rates"}},
                                                         {"heading_gain", 0.0},
                                                         {"kt", 120.0},
                                                         {"quadratic_target", true}}));
  EXPECT_THAT(error_of({{"feedforward_mends", {"extension_rate"}}}),
              HasSubstr("controller.feedforward_mends[0]: 'extension_rate' is not a feed-forward"));
}

TEST(ControllerBlock, AbsentSettingsKeepTheirDefaults) {
  RolloutOptions rollout;
  apply_controller_block(ControllerBlock{.heading_gain = 0.2}, rollout);
  EXPECT_EQ(rollout.gains.kt, default_tracking_gains().kt);
  EXPECT_EQ(rollout.gains.dt, default_tracking_gains().dt);
  EXPECT_EQ(rollout.controller.heading_gain, 0.2);
  EXPECT_FALSE(rollout.compliance.enabled());
  EXPECT_FALSE(rollout.controller.mends.any());
}

TEST(ControllerBlock, RefusesBadSettingsNamingTheField) {
  EXPECT_THAT(error_of({{"kt", 0.5}}), HasSubstr("controller.kt: 0.5 is outside [1, 10000]"));
  EXPECT_THAT(error_of({{"heading_gain", "x"}}), HasSubstr("controller.heading_gain: expected a"));
  EXPECT_THAT(error_of({{"flat_stance_foot", 1}}),
              HasSubstr("controller.flat_stance_foot: expected true or false"));
  EXPECT_THAT(error_of({{"compliance", {1, 2, 3}}}),
              HasSubstr("controller.compliance: expected 4 elements, got 3"));
  EXPECT_THAT(error_of({{"compliance", {1, -2, 3, 0.05}}}),
              HasSubstr("controller.compliance[1]: -2 is outside"));
  EXPECT_THAT(error_of({{"compliance", {1, 1, 1, 0.05}}, {"compliance_before_touchdown_m", 0.5}}),
              HasSubstr("compliance_before_touchdown_m: 0.5 is outside"));
  EXPECT_THAT(error_of({{"compliance", {1, 1, 1, 0.05}}, {"compliance_stance_ankle_pitch", 0.5}}),
              HasSubstr("compliance_stance_ankle_pitch: needs compliance_swing_leg_only"));
  EXPECT_THAT(error_of({{"stance_height_servo", 2}}),
              HasSubstr("stance_height_servo: 2 is outside"));
  EXPECT_THAT(error_of({{"Kt", 400}}), HasSubstr("controller: unknown field 'Kt'"));
  // a table's settings hold the optimiser's settings beside the block's
  EXPECT_EQ(error_of({{"seed", 1}, {"kt", 400}}, OtherFields::kIgnored), "");
  EXPECT_THAT(error_of(json::array()), HasSubstr("controller: expected an object"));
}

TEST(ControllerBlock, ATableKeepsItsBlockInItsSettings) {
  ParamTable t = test::make_test_table();
  t.controller.kt = 400.0;
  t.controller.heading_gain = 0.1;
  const json j = to_json(t);
  EXPECT_EQ(j["settings"], (json{{"seed", 1}, {"kt", 400.0}, {"heading_gain", 0.1}}));
  const ParamTable r = param_table_from_json(j, "t.json");
  EXPECT_EQ(r.controller.kt, 400.0);
  EXPECT_EQ(r.controller.heading_gain, 0.1);
  EXPECT_EQ(to_json(r), j);
  // a table without them: the defaults, and the file as it was
  const ParamTable plain = test::make_test_table();
  EXPECT_FALSE(param_table_from_json(to_json(plain), "t.json").controller.kt.has_value());
  EXPECT_EQ(to_json(plain)["settings"], (json{{"seed", 1}}));
}

}  // namespace
}  // namespace kw

// The controller a θ belongs to besides its ten gains (docs/walking.md): θ files carry it as
// their "controller" block, parameter tables as the kt and heading_gain of their settings. A θ
// tuned under Kt 400 means nothing under Kt 120, so the commands that load one apply its block.
//
// JSON (every field optional; absent: the setting's default):
//   {"kt": 1/s² in [1, 1e4], "heading_gain": per rad in [0, 10],
//    "feedforward_mended": bool (every mend), "feedforward_mends": [names] (these mends),
//    "compliance": [hip, knee, ankle kg m² in [0, 1e4], T s in [0.001, 10]],
//    "compliance_swing_leg_only": bool, "compliance_touchdown_s": s in [0, 1],
//    "compliance_before_touchdown_m": m in [0, 0.1],
//    "compliance_stance_ankle_pitch": kg m² in [0, 1e4] (with compliance_swing_leg_only),
//    "flat_stance_foot": bool, "extension_holds_swing_hip": bool,
//    "stance_height_servo": fraction in [0, 1], "quadratic_target": bool,
//    "mean_step_velocity": bool, "swing_lift_airborne": bool, "early_coronal_placement": bool}
#pragma once

#include <optional>

#include <nlohmann/json.hpp>

#include "core/json_fields.h"
#include "rollout/rollout.h"

namespace kw {

struct ControllerBlock {
  std::optional<double> kt = std::nullopt;  // tracking stiffness Kt, 1/s² (TrackingGains)
  std::optional<double> heading_gain = std::nullopt;  // ControllerSettings::heading_gain
  // the feed-forward mends on (absent: none)
  std::optional<FeedforwardMends> mends = std::nullopt;
  // legs on the floor compliant (rollout/leg_compliance.h)
  std::optional<LegComplianceSettings> compliance = std::nullopt;
  // the stance and extension settings of ControllerSettings (docs/walking.md, "Loaded legs")
  std::optional<bool> flat_stance_foot = std::nullopt;
  std::optional<bool> extension_holds_swing_hip = std::nullopt;
  std::optional<double> stance_height_servo = std::nullopt;
  std::optional<bool> quadratic_target = std::nullopt;  // RolloutOptions::quadratic_target
  std::optional<bool> mean_step_velocity = std::nullopt;
  std::optional<bool> swing_lift_airborne = std::nullopt;
  std::optional<bool> early_coronal_placement = std::nullopt;
};

// Which fields a block's object may hold besides its own.
enum class OtherFields {
  kRefused,  // a θ file's block: any other field is a typo
  kIgnored,  // a table's settings: the optimiser's settings stand beside the block's
};

// Reads the block from `object` (at `where`); throws InputError naming the field for a wrong
// type, a value out of range or (kRefused) an unknown field.
ControllerBlock controller_block_from_json(const nlohmann::json& object,
                                           const json_fields::Where& where, OtherFields others);
// kt and heading_gain always; the other settings only when on, so that θ files and tables of the
// legacy controller stay byte for byte the same.
nlohmann::json to_json(const ControllerBlock& block);

// The block `rollout` runs under, every field as to_json() writes it.
ControllerBlock controller_block_of(const RolloutOptions& rollout);
// Each setting the block names onto `rollout` (absent mends: none).
void apply_controller_block(const ControllerBlock& block, RolloutOptions& rollout);

}  // namespace kw

#include "params/controller_block.h"

namespace kw {

namespace jf = json_fields;

namespace {

// the ranges a block's settings are refused outside of
constexpr double kMaxKt = 1e4;                   // 1/s²
constexpr double kMaxHeadingGain = 10.0;         // per rad of yaw error
constexpr double kMaxApparentInertia = 1e4;      // kg m²
constexpr double kMinTorqueTimeConstant = 1e-3;  // s
constexpr double kMaxTorqueTimeConstant = 10.0;  // s
constexpr double kMaxComplianceTouchdown = 1.0;  // s
constexpr double kMaxComplianceBefore = 0.1;     // m

std::optional<double> number(const nlohmann::json& c, const jf::Where& where, const char* name,
                             double min, double max) {
  const nlohmann::json* v = jf::find(c, name);
  if (!v) return std::nullopt;
  return jf::number_in(*v, where / name, min, max);
}

std::optional<bool> flag(const nlohmann::json& c, const jf::Where& where, const char* name) {
  const nlohmann::json* v = jf::find(c, name);
  if (!v) return std::nullopt;
  return jf::boolean(*v, where / name);
}

// "compliance": [hip, knee, ankle, T] and its three companions
std::optional<LegComplianceSettings> compliance(const nlohmann::json& c, const jf::Where& where) {
  const nlohmann::json* v = jf::find(c, "compliance");
  if (!v) return std::nullopt;
  const jf::Where w = where / "compliance";
  jf::array_of(*v, w, 4);
  LegComplianceSettings l;
  l.hip = jf::number_in((*v)[0], w[0], 0.0, kMaxApparentInertia);
  l.knee = jf::number_in((*v)[1], w[1], 0.0, kMaxApparentInertia);
  l.ankle = jf::number_in((*v)[2], w[2], 0.0, kMaxApparentInertia);
  l.torque_time_constant =
      jf::number_in((*v)[3], w[3], kMinTorqueTimeConstant, kMaxTorqueTimeConstant);
  l.swing_leg_only = flag(c, where, "compliance_swing_leg_only").value_or(false);
  l.touchdown_s =
      number(c, where, "compliance_touchdown_s", 0.0, kMaxComplianceTouchdown).value_or(0.0);
  l.before_touchdown_m =
      number(c, where, "compliance_before_touchdown_m", 0.0, kMaxComplianceBefore).value_or(0.0);
  l.stance_ankle_pitch =
      number(c, where, "compliance_stance_ankle_pitch", 0.0, kMaxApparentInertia).value_or(0.0);
  if (l.stance_ankle_pitch > 0.0 && !l.swing_leg_only)
    jf::fail(where / "compliance_stance_ankle_pitch",
             "needs compliance_swing_leg_only: without it the stance leg yields whole");
  return l;
}

// "feedforward_mended": true (all of them) and "feedforward_mends": [names]
std::optional<FeedforwardMends> mends(const nlohmann::json& c, const jf::Where& where) {
  const std::optional<bool> all = flag(c, where, "feedforward_mended");
  const nlohmann::json* named = jf::find(c, "feedforward_mends");
  if (!all && !named) return std::nullopt;
  FeedforwardMends m = all.value_or(false) ? FeedforwardMends::all() : FeedforwardMends{};
  if (named) {
    const jf::Where w = where / "feedforward_mends";
    const nlohmann::json& list = jf::array(*named, w);
    for (size_t i = 0; i < list.size(); ++i) {
      const std::string name = jf::string(list[i], w[i]);
      if (!set_mend(name, m)) jf::fail(w[i], "'" + name + "' is not a feed-forward mend");
    }
  }
  return m;
}

}  // namespace

ControllerBlock controller_block_from_json(const nlohmann::json& c, const jf::Where& where,
                                           OtherFields others) {
  if (!c.is_object()) jf::fail(where, "expected an object");
  ControllerBlock b;
  b.kt = number(c, where, "kt", 1.0, kMaxKt);
  b.heading_gain = number(c, where, "heading_gain", 0.0, kMaxHeadingGain);
  b.mends = mends(c, where);
  b.compliance = compliance(c, where);
  b.flat_stance_foot = flag(c, where, "flat_stance_foot");
  b.extension_holds_swing_hip = flag(c, where, "extension_holds_swing_hip");
  b.stance_height_servo = number(c, where, "stance_height_servo", 0.0, 1.0);
  b.quadratic_target = flag(c, where, "quadratic_target");
  b.mean_step_velocity = flag(c, where, "mean_step_velocity");
  b.swing_lift_airborne = flag(c, where, "swing_lift_airborne");
  b.early_coronal_placement = flag(c, where, "early_coronal_placement");
  if (others == OtherFields::kRefused)
    jf::known_fields(
        c, where,
        {"kt", "heading_gain", "feedforward_mended", "feedforward_mends", "compliance",
         "compliance_swing_leg_only", "compliance_touchdown_s", "compliance_before_touchdown_m",
         "compliance_stance_ankle_pitch", "flat_stance_foot", "extension_holds_swing_hip",
         "stance_height_servo", "quadratic_target", "mean_step_velocity", "swing_lift_airborne",
         "early_coronal_placement"});
  return b;
}

nlohmann::json to_json(const ControllerBlock& b) {
  nlohmann::json j = nlohmann::json::object();
  if (b.kt) j["kt"] = *b.kt;
  if (b.heading_gain) j["heading_gain"] = *b.heading_gain;
  // the research settings only when on
  if (b.mends && *b.mends == FeedforwardMends::all())
    j["feedforward_mended"] = true;
  else if (b.mends && b.mends->any())
    j["feedforward_mends"] = names_of(*b.mends);
  if (b.compliance && b.compliance->enabled()) {
    const LegComplianceSettings& l = *b.compliance;
    j["compliance"] = {l.hip, l.knee, l.ankle, l.torque_time_constant};
    if (l.swing_leg_only) j["compliance_swing_leg_only"] = true;
    if (l.swing_leg_only && l.touchdown_s > 0.0) j["compliance_touchdown_s"] = l.touchdown_s;
    if (l.before_touchdown_m > 0.0) j["compliance_before_touchdown_m"] = l.before_touchdown_m;
    if (l.swing_leg_only && l.stance_ankle_pitch > 0.0)
      j["compliance_stance_ankle_pitch"] = l.stance_ankle_pitch;
  }
  if (b.flat_stance_foot.value_or(false)) j["flat_stance_foot"] = true;
  if (b.extension_holds_swing_hip.value_or(false)) j["extension_holds_swing_hip"] = true;
  if (b.stance_height_servo.value_or(0.0) > 0.0) j["stance_height_servo"] = *b.stance_height_servo;
  if (b.quadratic_target.value_or(false)) j["quadratic_target"] = true;
  if (b.mean_step_velocity.value_or(false)) j["mean_step_velocity"] = true;
  if (b.swing_lift_airborne.value_or(false)) j["swing_lift_airborne"] = true;
  if (b.early_coronal_placement.value_or(false)) j["early_coronal_placement"] = true;
  return j;
}

ControllerBlock controller_block_of(const RolloutOptions& rollout) {
  const ControllerSettings& c = rollout.controller;
  ControllerBlock b;
  b.kt = rollout.gains.kt;
  b.heading_gain = c.heading_gain;
  b.mends = c.mends;
  b.compliance = rollout.compliance;
  b.flat_stance_foot = c.flat_stance_foot;
  b.extension_holds_swing_hip = c.extension_holds_swing_hip;
  b.stance_height_servo = c.stance_height_servo;
  b.quadratic_target = rollout.quadratic_target;
  b.mean_step_velocity = c.mean_step_velocity;
  b.swing_lift_airborne = c.swing_lift_airborne;
  b.early_coronal_placement = c.early_coronal_placement;
  return b;
}

void apply_controller_block(const ControllerBlock& b, RolloutOptions& rollout) {
  ControllerSettings& c = rollout.controller;
  c.mends = b.mends.value_or(FeedforwardMends{});
  if (b.kt) rollout.gains = TrackingGains::critically_damped(*b.kt);
  if (b.heading_gain) c.heading_gain = *b.heading_gain;
  if (b.compliance) rollout.compliance = *b.compliance;
  c.flat_stance_foot = b.flat_stance_foot.value_or(c.flat_stance_foot);
  c.extension_holds_swing_hip = b.extension_holds_swing_hip.value_or(c.extension_holds_swing_hip);
  c.stance_height_servo = b.stance_height_servo.value_or(c.stance_height_servo);
  rollout.quadratic_target = b.quadratic_target.value_or(rollout.quadratic_target);
  c.mean_step_velocity = b.mean_step_velocity.value_or(c.mean_step_velocity);
  c.swing_lift_airborne = b.swing_lift_airborne.value_or(c.swing_lift_airborne);
  c.early_coronal_placement = b.early_coronal_placement.value_or(c.early_coronal_placement);
}

}  // namespace kw

#include "app/walk_setup.h"

#include <fstream>
#include <sstream>

#include "app/cli_util.h"
#include "character/character.h"
#include "character/mjcf.h"
#include "core/error.h"
#include "core/file_io.h"
#include "core/number_list.h"
#include "core/text_split.h"
#include "params/idw.h"

#include <cmath>

namespace kw::app {

void add_walk_options(CLI::App* cmd, WalkArgs& a) {
  cmd->add_option("--reference", a.reference, "reference walk, BVH (default: data/base_walk.bvh)");
  cmd->add_option("--P", a.p, "modulate the reference: P_x,P_y,P_z in metres");
  cmd->add_option("--theta", a.theta_file, "θ as JSON (the ten named gains)");
  cmd->add_option("--params", a.params,
                  "parameter table (kw optimize): θ blended for --P from its nearest points");
  cmd->add_flag("--baseline", a.baseline, "the hand-tuned baseline θ (default)");
  cmd->add_flag("--mirror", a.mirror, "walk the mirrored reference");
  cmd->add_option("--push", a.push, "push at the chest: FORCE_N,DURATION_S,EVERY_S (first at 2 s)");
  cmd->add_option("--push-dir", a.push_dir, "push direction x,y: forward, left (default 0,1)");
  cmd->add_option("--kt", a.kt,
                  "joint tracking stiffness Kt, 1/s² (default: the θ file's, else 120)");
  cmd->add_option("--heading-gain", a.heading_gain,
                  "swing-hip turn toward the start heading, per rad of yaw error (default: the θ "
                  "file's, else 0)");
  cmd->add_option("--torque-limit", a.torque_limit, "joint torque limit, N m (default 2000)");
  cmd->add_option("--controller", a.controller,
                  "legacy (today's default), mended (every feed-forward mend of docs/walking.md) "
                  "or a list of mends: first_frame_rates,stance_foot_weight,extension_rates,"
                  "start_on_floor; default: the θ file's, else legacy");
  cmd->add_flag("--zero-feedback", a.zero_feedback,
                "every feedback gain zero: the reference tracked open loop");
  cmd->add_option("--stance-height", a.stance_height,
                  "stance leg for pelvis height: the fraction of the pelvis-height error the "
                  "stance leg's length corrects (0 off: the reference's knee angle)");
  cmd->add_flag("--flat-stance-foot", a.flat_stance_foot,
                "rule 1 aims the stance foot flat on the floor, not at the reference's heel rise");
  cmd->add_flag("--hold-swing-hip", a.hold_swing_hip,
                "a step extended past its reference end holds the swing hip's last angle");
  cmd->add_option(
      "--compliance", a.compliance,
      "legs on the floor compliant: apparent inertia of hip, knee, ankle in kg m² and "
      "optionally the slow torque's time constant in s; ',swing' for the swing leg "
      "only (the trailing foot in double support), ',swing:TD' and the stance leg for "
      "TD s after its touchdown, ',before:M' and the swing leg from M m above the floor "
      "(HIP,KNEE,ANKLE[,T][,swing[:TD]][,before:M]; default off: every "
      "joint prescribed)");
  cmd->add_option("--trace", a.trace,
                  "write a CSV line per 30 Hz frame (state of body and controller)");
}

SuiteWorld make_suite_world(WalkSetup& w, const WalkArgs& a) {
  SuiteWorld world;
  world.skeleton = w.skeleton;
  world.model = std::move(w.model);
  world.reference = w.reference;
  world.base_walk = load_base_walk(world.skeleton, a.reference);
  world.p = w.p;
  world.mirror = a.mirror;
  world.theta = w.theta;
  world.rollout = w.rollout;
  if (!a.params.empty() && !a.zero_feedback)
    world.table =
        std::make_shared<const ParamTable>(read_param_table_for(a.params, world.skeleton));
  return world;
}

namespace {

std::string format_number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

}  // namespace

ControllerChoice controller_from_json(const nlohmann::json& c, const std::string& source,
                                      const std::string& where, bool only_these) {
  if (!c.is_object()) throw InputError(source, 0, "\"" + where + "\" is not an object");
  // each setting: a finite number in its range
  const auto number = [&](const char* name, double lo, double hi) -> std::optional<double> {
    if (!c.contains(name)) return std::nullopt;
    const std::string field = where + "." + name;
    if (!c[name].is_number()) throw InputError(source, 0, field + " is not a number");
    const double v = c[name].get<double>();
    if (!(v >= lo && v <= hi))
      throw InputError(
          source, 0, field + " is outside [" + format_number(lo) + ", " + format_number(hi) + "]");
    return v;
  };
  ControllerChoice choice;
  choice.kt = number("kt", 1.0, 1e4);
  choice.heading_gain = number("heading_gain", 0.0, 10.0);
  const auto flag = [&](const char* name) -> std::optional<bool> {
    if (!c.contains(name)) return std::nullopt;
    if (!c[name].is_boolean())
      throw InputError(source, 0, where + "." + name + " is not true or false");
    return c[name].get<bool>();
  };
  choice.mended = flag("feedforward_mended");
  choice.flat_stance_foot = flag("flat_stance_foot");
  choice.extension_holds_swing_hip = flag("extension_holds_swing_hip");
  choice.stance_height_servo = number("stance_height_servo", 0.0, 1.0);
  if (c.contains("compliance")) {
    const nlohmann::json& v = c["compliance"];
    const auto in = [&](size_t i, double lo, double hi) {
      return v[i].is_number() && v[i].get<double>() >= lo && v[i].get<double>() <= hi;
    };
    if (!v.is_array() || v.size() != 4 || !in(0, 0, 1e4) || !in(1, 0, 1e4) || !in(2, 0, 1e4) ||
        !in(3, 1e-3, 10.0))
      throw InputError(source, 0,
                       where +
                           ".compliance is not [hip, knee, ankle, T] (kg m² in [0, 1e4], s in "
                           "[0.001, 10])");
    LegComplianceSettings l;
    l.hip = v[0].get<double>();
    l.knee = v[1].get<double>();
    l.ankle = v[2].get<double>();
    l.torque_time_constant = v[3].get<double>();
    l.swing_leg_only = flag("compliance_swing_leg_only").value_or(false);
    l.touchdown_s = number("compliance_touchdown_s", 0.0, 1.0).value_or(0.0);
    l.before_touchdown_m = number("compliance_before_touchdown_m", 0.0, 0.1).value_or(0.0);
    choice.compliance = l;
  }
  if (only_these)
    for (const auto& [key, value] : c.items())
      if (key != "kt" && key != "heading_gain" && key != "feedforward_mended" &&
          key != "compliance" && key != "compliance_swing_leg_only" &&
          key != "compliance_touchdown_s" && key != "compliance_before_touchdown_m" &&
          key != "flat_stance_foot" && key != "extension_holds_swing_hip" &&
          key != "stance_height_servo")
        throw InputError(source, 0, "unknown " + where + " field '" + key + "'");
  return choice;
}

FeedforwardMends parse_mends(const std::string& text) {
  if (text == "legacy") return {};
  if (text == "mended") return FeedforwardMends::all();
  // a comma-separated list of single mends, to measure each alone
  FeedforwardMends m;
  for (const std::string_view name : split_fields(text, ',')) {
    if (name == "first_frame_rates")
      m.first_frame_rates = true;
    else if (name == "stance_foot_weight")
      m.stance_foot_weight = true;
    else if (name == "extension_rates")
      m.extension_rates = true;
    else if (name == "start_on_floor")
      m.start_on_floor = true;
    else
      throw InputError("--controller", 0,
                       "'" + std::string(name) +
                           "' is not legacy, mended or a mend (first_frame_rates, "
                           "stance_foot_weight, extension_rates, start_on_floor)");
  }
  return m;
}

void apply_controller(const ControllerChoice& choice, double kt, double heading_gain,
                      RolloutOptions& rollout, const std::string& controller) {
  if (controller.empty())
    rollout.controller.mends =
        choice.mended.value_or(false) ? FeedforwardMends::all() : FeedforwardMends{};
  else
    rollout.controller.mends = parse_mends(controller);
  if (kt > 0)
    rollout.gains = TrackingGains::critically_damped(kt);
  else if (choice.kt)
    rollout.gains = TrackingGains::critically_damped(*choice.kt);
  if (heading_gain >= 0)
    rollout.controller.heading_gain = heading_gain;
  else if (choice.heading_gain)
    rollout.controller.heading_gain = *choice.heading_gain;
  if (choice.compliance) rollout.compliance = *choice.compliance;
  ControllerSettings& c = rollout.controller;
  c.flat_stance_foot = choice.flat_stance_foot.value_or(c.flat_stance_foot);
  c.extension_holds_swing_hip =
      choice.extension_holds_swing_hip.value_or(c.extension_holds_swing_hip);
  c.stance_height_servo = choice.stance_height_servo.value_or(c.stance_height_servo);
}

nlohmann::json controller_json(const RolloutOptions& rollout) {
  nlohmann::json j = {{"kt", rollout.gains.kt}, {"heading_gain", rollout.controller.heading_gain}};
  // only a mended controller says so, so legacy θ files and tables stay byte for byte the same
  if (rollout.controller.mends.any()) j["feedforward_mended"] = true;
  const LegComplianceSettings& l = rollout.compliance;
  if (l.enabled()) j["compliance"] = {l.hip, l.knee, l.ankle, l.torque_time_constant};
  if (l.enabled() && l.swing_leg_only) j["compliance_swing_leg_only"] = true;
  if (l.enabled() && l.swing_leg_only && l.touchdown_s > 0.0)
    j["compliance_touchdown_s"] = l.touchdown_s;
  if (l.enabled() && l.before_touchdown_m > 0.0)
    j["compliance_before_touchdown_m"] = l.before_touchdown_m;
  // the research settings only when on, as the mends
  const ControllerSettings& c = rollout.controller;
  if (c.flat_stance_foot) j["flat_stance_foot"] = true;
  if (c.extension_holds_swing_hip) j["extension_holds_swing_hip"] = true;
  if (c.stance_height_servo > 0.0) j["stance_height_servo"] = c.stance_height_servo;
  return j;
}

ThetaFile read_theta_file(const std::string& path) {
  const std::string text = read_text_file(path, 1 << 20);
  nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded()) throw InputError(path, 0, "not valid JSON");
  ThetaFile f;
  f.theta = theta_from_json(j.is_object() && j.contains("theta") ? j["theta"] : j, path);
  if (j.is_object() && j.contains("controller"))
    f.controller = controller_from_json(j["controller"], path, "controller", true);
  return f;
}

ControllerChoice table_controller(const ParamTable& table, const std::string& path) {
  return controller_from_json(table.settings, path, "settings", false);
}

WalkSetup make_walk_setup(const WalkArgs& a) {
  WalkSetup w;
  w.skeleton = make_character();
  std::string warning;
  w.model = load_model(make_mjcf(w.skeleton), &warning);
  w.p = parse_p(a.p);
  Motion base = load_base_walk(w.skeleton, a.reference);
  w.reference_name = a.reference.empty() ? default_base_walk_path() : a.reference;
  if (w.p.x != 0 || w.p.y != 0 || w.p.z != 0)
    base = modulate_reference(w.skeleton, base, w.p).motion;
  ReferenceMotion ref(w.skeleton, base);
  w.reference = std::make_shared<const ReferenceMotion>(a.mirror ? ref.mirrored(w.skeleton) : ref);
  w.theta = baseline_theta();
  ThetaFile file{w.theta, {}};
  if (!a.theta_file.empty()) file = read_theta_file(a.theta_file);
  w.theta = file.theta;
  if (!a.params.empty()) {
    if (!a.theta_file.empty()) throw InputError("--params", 0, "give either --params or --theta");
    const ParamTable table = read_param_table_for(a.params, w.skeleton);
    w.theta = blend_theta(table, w.p);
    file.controller = table_controller(table, a.params);
  }
  if (!a.push.empty()) {
    const std::vector<double> d = parse_number_list(a.push_dir, 2, "--push-dir", "x,y");
    if (std::hypot(d[0], d[1]) < 1e-9) throw InputError("--push-dir", 0, "the direction is zero");
    w.rollout.push = parse_push(a.push, Vec3(d[0], d[1], 0));
  }
  if (a.torque_limit > 0)
    w.rollout.hybrid.ball_torque_limit = w.rollout.hybrid.hinge_torque_limit = a.torque_limit;
  apply_controller(file.controller, a.kt, a.heading_gain, w.rollout, a.controller);
  if (a.zero_feedback) w.theta = Theta::from_array({});
  if (!a.compliance.empty()) w.rollout.compliance = parse_leg_compliance(a.compliance);
  if (a.stance_height >= 0) w.rollout.controller.stance_height_servo = a.stance_height;
  if (a.flat_stance_foot) w.rollout.controller.flat_stance_foot = true;
  if (a.hold_swing_hip) w.rollout.controller.extension_holds_swing_hip = true;
  if (!a.trace.empty()) {
    auto out = std::make_shared<std::ofstream>(a.trace);
    if (!*out) throw InputError(a.trace, 0, "cannot write the trace");
    *out << "time,root_x,root_y,root_z,pelvis_pitch,pelvis_roll,step,phase,ref_frame,timing_offset,"
            "extended,contact_l,contact_r,dv_sag,dv_cor,dd_sag,dd_cor,swing_lift\n";
    w.rollout.on_frame = [out](const Simulation& sim, const WalkingController& c) {
      const Vec3 r = sim.root_position();
      const Quat q = sim.body_orientation(kPelvis);
      const Vec3 up = q * kUp;
      const ControllerStatus& s = c.status();
      *out << sim.time() << ',' << r.x() << ',' << r.y() << ',' << r.z() << ',' << up.x() << ','
           << up.y() << ',' << step_type_name(s.step) << ',' << s.phase << ',' << s.reference_frame
           << ',' << s.timing_offset << ',' << s.extended_frames << ','
           << sim.foot_contact(Side::kLeft).touching << ','
           << sim.foot_contact(Side::kRight).touching << ',' << s.velocity_error.x() << ','
           << s.velocity_error.y() << ',' << s.position_error.x() << ',' << s.position_error.y()
           << ',' << s.swing_lift << '\n';
    };
  }
  return w;
}

namespace {

// fnv1a-64 input for a motion: its frame rate and every frame's numbers as raw doubles
std::string motion_bytes(const Motion& m) {
  std::string bytes;
  auto put = [&](double v) { bytes.append(reinterpret_cast<const char*>(&v), sizeof v); };
  put(m.fps);
  for (const Pose& p : m.frames) {
    for (int i = 0; i < 3; ++i) put(p.root_position[i]);
    for (const Quat& q : p.rotations)
      for (double c : {q.w(), q.x(), q.y(), q.z()}) put(c);
  }
  return bytes;
}

}  // namespace

GridWorld make_grid_world(const std::string& reference, double half_seconds,
                          const ControllerChoice& controller) {
  GridWorld g;
  apply_controller(controller, 0.0, -1.0, g.problem.objective.rollout);
  g.problem.skeleton = make_character();
  std::string warning;
  g.problem.model = load_model(make_mjcf(g.problem.skeleton), &warning);
  g.problem.base_walk = load_base_walk(g.problem.skeleton, reference);
  g.problem.objective.half_seconds = half_seconds;
  g.identity =
      make_table_identity(g.problem.skeleton, reference.empty() ? "data/base_walk.bvh" : reference,
                          motion_bytes(g.problem.base_walk));
  return g;
}

ParamTable read_param_table_for(const std::string& path, const Skeleton& skeleton) {
  ParamTable t = read_param_table(path);
  check_character(t.identity, make_table_identity(skeleton, "", ""), path);
  bool any = false;
  for (const TablePoint& p : t.points) any = any || p.success;
  if (!any) throw InputError(path, 0, "the table has no successful point to blend");
  return t;
}

}  // namespace kw::app

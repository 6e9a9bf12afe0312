#include "app/walk_setup.h"

#include <cmath>
#include <fstream>
#include <optional>

#include "app/cli_util.h"
#include "character/character.h"
#include "character/mjcf.h"
#include "core/error.h"
#include "core/number_list.h"
#include "core/text_split.h"
#include "kinematics/heading.h"
#include "params/idw.h"
#include "params/theta_file.h"

namespace kw::app {

void add_walk_options(CLI::App* cmd, WalkArgs& a) {
  cmd->add_option("--reference", a.reference, "reference walk, BVH (default: data/base_walk.bvh)");
  cmd->add_option("--P", a.p, "modulate the reference: P_x,P_y,P_z in metres");
  cmd->add_option("--theta", a.theta_file,
                  "θ file: the ten named gains and their controller (default: "
                  "data/theta/default.json)");
  cmd->add_option("--params", a.params,
                  "parameter table (kw optimize): θ blended for --P from its nearest points");
  cmd->add_flag("--baseline", a.baseline,
                "the hand-tuned θ under the legacy controller, Kt 120 (the default before "
                "data/theta/default.json)");
  cmd->add_flag("--mirror", a.mirror, "walk the mirrored reference");
  cmd->add_option(
      "--push", a.push,
      "push at the chest: FORCE_N,DURATION_S,EVERY_S[,FIRST_S] (first at 2 s unless given)");
  cmd->add_option("--push-dir", a.push_dir, "push direction x,y: forward, left (default 0,1)");
  cmd->add_option("--kt", a.kt,
                  "joint tracking stiffness Kt, 1/s² (default: the θ file's, else 120)");
  cmd->add_option("--heading-gain", a.heading_gain,
                  "swing-hip turn toward the start heading, per rad of yaw error (default: the θ "
                  "file's, else 0)");
  cmd->add_option("--friction", a.friction,
                  "sliding friction of the floor and every geom (default 1)");
  cmd->add_option("--contact-stiffness", a.contact_stiffness,
                  "contact stiffness as a factor on the default (time constant 0.02 s / sqrt(F))");
  cmd->add_option("--contact-patch", a.contact_patch,
                  "radius of the soles' contact patch, m: torsional friction (2/3) mu R (default "
                  "0.06; 0: point contacts without it, as measured before docs/walking.md's \"The "
                  "stance foot spins\")");
  cmd->add_option("--torque-limit", a.torque_limit, "joint torque limit, N m (default 2000)");
  cmd->add_option("--controller", a.controller,
                  "legacy (none of the mends), mended (every feed-forward mend of docs/walking.md) "
                  "or a list of mends: " +
                      join_fields(feedforward_mend_names(), ",") +
                      "; default: the θ file's (data/theta/default.json: extension_velocity), "
                      "else legacy");
  cmd->add_flag("--zero-feedback", a.zero_feedback,
                "every feedback gain zero: the reference tracked open loop");
  cmd->add_option("--stance-height", a.stance_height,
                  "stance leg for pelvis height: the fraction of the pelvis-height error the "
                  "stance leg's length corrects (0 off: the reference's knee angle)");
  cmd->add_flag("--flat-stance-foot", a.flat_stance_foot,
                "rule 1 aims the stance foot flat on the floor, not at the reference's heel rise");
  cmd->add_flag("--hold-swing-hip", a.hold_swing_hip,
                "a step extended past its reference end holds the swing hip's last angle");
  cmd->add_flag("--mean-step-velocity", a.mean_step_velocity,
                "the velocity error's sagittal part against the reference step's mean velocity, "
                "not the frame's");
  cmd->add_flag("--swing-lift-airborne", a.swing_lift_airborne,
                "rule 4 raises the swing ankle only once the swing foot has left the floor");
  cmd->add_flag("--early-coronal-placement", a.early_coronal_placement,
                "rule 3's sideways foot placement fades in over the swing as sqrt(h), not h: "
                "asked for early enough for the leg to reach it");
  cmd->add_flag("--quadratic-target", a.quadratic_target,
                "the target moves on within a 30 Hz frame with its feed-forward acceleration, "
                "reaching the next target at the frame's end (default: with its rate alone)");
  cmd->add_option(
      "--compliance", a.compliance,
      "legs on the floor compliant: apparent inertia of hip, knee, ankle in kg m² and "
      "optionally the slow torque's time constant in s; ',swing' for the swing leg "
      "only (the trailing foot in double support), ',swing:TD' and the stance leg for "
      "TD s after its touchdown, ',before:M' and the swing leg from M m above the floor, "
      "',stance-ankle-pitch:K' and the stance ankle's pitch on the floor with apparent inertia K "
      "(HIP,KNEE,ANKLE[,T][,swing[:TD]][,before:M][,stance-ankle-pitch:K]; default off: every "
      "joint prescribed)");
  cmd->add_option("--trace", a.trace,
                  "write a CSV line per 30 Hz frame (state of body and controller, each foot's "
                  "lowest sole corner above the floor)");
}

FeedforwardMends parse_mends(const std::string& text) {
  if (text == "legacy") return {};
  if (text == "mended") return FeedforwardMends::all();
  // a comma-separated list of single mends, to measure each alone
  FeedforwardMends m;
  for (const std::string_view name : split_fields(text, ','))
    if (!set_mend(name, m))
      throw InputError("--controller", 0,
                       "'" + std::string(name) + "' is not legacy, mended or a mend (" +
                           join_fields(feedforward_mend_names(), ", ") + ")");
  return m;
}

namespace {

// the (modulated, mirrored) reference of the walk options
// (a table's own base walk unless --reference names one)
void set_reference(const WalkArgs& a, const ParamTable* table, WalkSetup& w) {
  Motion base = table ? load_base_walk_for(w.skeleton, *table, a.reference)
                      : load_base_walk(w.skeleton, a.reference);
  w.reference_name = !a.reference.empty() ? a.reference
                     : table              ? table_base_walk_path(table->identity)
                                          : default_base_walk_path();
  if (w.p.x != 0 || w.p.y != 0 || w.p.z != 0)
    base = modulate_reference(w.skeleton, base, w.p).motion;
  ReferenceMotion ref(w.skeleton, base);
  w.reference = std::make_shared<const ReferenceMotion>(a.mirror ? ref.mirrored(w.skeleton) : ref);
}

// θ and the controller block it belongs to: the θ file's (the shipped one unless named), the
// table's blend at P, or the hand-tuned baseline's
ControllerBlock set_theta(const WalkArgs& a, const ParamTable* table, WalkSetup& w) {
  if (!a.theta_file.empty() + !a.params.empty() + a.baseline > 1)
    throw InputError("--theta", 0, "give one of --theta, --params or --baseline");
  ThetaFile file;  // the hand-tuned baseline θ under the legacy controller
  w.theta_file = a.theta_file;
  if (w.theta_file.empty() && a.params.empty() && !a.baseline) w.theta_file = default_theta_path();
  if (!w.theta_file.empty()) file = read_theta_file(w.theta_file);
  w.theta = file.theta;
  if (table) {
    w.theta = blend_theta(*table, w.p);
    file.controller = table->controller;
  }
  if (a.zero_feedback) w.theta = Theta::from_array({});
  return file.controller;
}

// the command line's settings over the block's
ControllerBlock with_overrides(ControllerBlock b, const WalkArgs& a) {
  if (a.kt && !(*a.kt > 0)) throw InputError("--kt", 0, "must be positive");
  if (a.heading_gain && !(*a.heading_gain >= 0))
    throw InputError("--heading-gain", 0, "must not be negative");
  if (a.stance_height && !(*a.stance_height >= 0))
    throw InputError("--stance-height", 0, "must not be negative");
  if (a.kt) b.kt = a.kt;
  if (a.heading_gain) b.heading_gain = a.heading_gain;
  if (!a.compliance.empty()) b.compliance = parse_leg_compliance(a.compliance);
  if (a.stance_height) b.stance_height_servo = a.stance_height;
  if (a.flat_stance_foot) b.flat_stance_foot = true;
  if (a.hold_swing_hip) b.extension_holds_swing_hip = true;
  if (a.quadratic_target) b.quadratic_target = true;
  if (a.mean_step_velocity) b.mean_step_velocity = true;
  if (a.swing_lift_airborne) b.swing_lift_airborne = true;
  if (a.early_coronal_placement) b.early_coronal_placement = true;
  return b;
}

// --trace: a CSV line per 30 Hz frame
void add_trace(const std::string& path, const mjModel* model, RolloutOptions& rollout) {
  auto out = std::make_shared<std::ofstream>(path);
  if (!*out) throw InputError(path, 0, "cannot write the trace");
  *out << "time,root_x,root_y,root_z,pelvis_pitch,pelvis_roll,step,phase,ref_frame,timing_offset,"
          "extended,contact_l,contact_r,dv_sag,dv_cor,dd_sag,dd_cor,swing_lift,sole_l,sole_r,"
          "peak_torque,peak_torque_joint,yaw_pelvis,yaw_foot_l,yaw_foot_r\n";
  rollout.on_frame = [out, model](const Simulation& sim, const WalkingController& c,
                                  const WalkerFrame& f) {
    const Vec3 r = sim.root_position();
    const Quat q = sim.body_orientation(kPelvis);
    const Vec3 up = q * kUp;
    const ControllerStatus& s = c.status();
    *out << sim.time() << ',' << r.x() << ',' << r.y() << ',' << r.z() << ',' << up.x() << ','
         << up.y() << ',' << step_type_name(s.step) << ',' << s.phase << ',' << s.reference_frame
         << ',' << s.timing_offset << ',' << s.extended_frames << ','
         << sim.foot_contact(Side::kLeft).touching << ',' << sim.foot_contact(Side::kRight).touching
         << ',' << s.velocity_error.x() << ',' << s.velocity_error.y() << ','
         << s.position_error.x() << ',' << s.position_error.y() << ',' << s.swing_lift << ','
         << sim.sole_height(Side::kLeft) << ',' << sim.sole_height(Side::kRight) << ','
         << f.peak_torque << ',' << dof_name(model, f.peak_torque_dof);
    // headings (rad): the feedback's frame is the stance foot's
    for (int b : {kPelvis, kFootL, kFootR}) *out << ',' << heading_angle(sim.body_orientation(b));
    *out << '\n';
  };
}

}  // namespace

WalkSetup make_walk_setup(const WalkArgs& a) {
  WalkSetup w;
  w.skeleton = make_character();
  std::string warning;
  w.world = default_mjcf_options();
  if (a.friction) {
    if (!(*a.friction > 0.0 && *a.friction < 100.0))
      throw InputError("--friction", 0, "need 0 < friction < 100");
    w.world.friction = *a.friction;
  }
  if (a.contact_stiffness) {
    if (!(*a.contact_stiffness > 0.0 && *a.contact_stiffness <= 100.0))
      throw InputError("--contact-stiffness", 0, "need 0 < factor <= 100");
    scale_contact_stiffness(w.world, *a.contact_stiffness);
  }
  if (a.contact_patch) {
    if (!(*a.contact_patch >= 0.0 && *a.contact_patch <= 0.5))
      throw InputError("--contact-patch", 0, "need 0 <= radius <= 0.5 m");
    set_contact_patch(w.world, *a.contact_patch);
  }
  w.model = load_model(make_mjcf(w.skeleton, w.world), &warning);
  w.p = parse_p(a.p);
  std::optional<ParamTable> table;
  if (!a.params.empty()) table = read_param_table_for(a.params, w.skeleton);
  const ParamTable* t = table ? &*table : nullptr;
  set_reference(a, t, w);
  const ControllerBlock block = with_overrides(set_theta(a, t, w), a);
  if (!a.push.empty()) {
    const std::vector<double> d = parse_number_list(a.push_dir, 2, "--push-dir", "x,y");
    if (std::hypot(d[0], d[1]) < 1e-9) throw InputError("--push-dir", 0, "the direction is zero");
    w.rollout.push = parse_push(a.push, Vec3(d[0], d[1], 0));
  }
  if (a.torque_limit > 0)
    w.rollout.hybrid.ball_torque_limit = w.rollout.hybrid.hinge_torque_limit = a.torque_limit;
  apply_controller_block(block, w.rollout);
  if (!a.controller.empty()) w.rollout.controller.mends = parse_mends(a.controller);
  if (!a.trace.empty()) add_trace(a.trace, w.model.get(), w.rollout);
  return w;
}

nlohmann::json floor_json(const MjcfOptions& world) {
  return {{"friction", world.friction},
          {"contact_time_constant_s", world.solref_timeconst},
          {"contact_patch_m", world.condim >= 4 ? world.contact_patch_radius : 0.0}};
}

nlohmann::json theta_file_json(const WalkSetup& w) {
  return w.theta_file.empty() ? nlohmann::json(nullptr) : nlohmann::json(w.theta_file);
}

}  // namespace kw::app

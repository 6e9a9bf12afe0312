#include "controller/walking_controller.h"

#include <algorithm>
#include <cmath>

#include "character/character.h"
#include "controller/phase_weights.h"
#include "kinematics/forward_kinematics.h"
#include "kinematics/heading.h"
#include "kinematics/leg_ik.h"

namespace kw {
namespace {

const Leg kLegs[2] = {kLeftLeg, kRightLeg};

}  // namespace

int swing_side(StepType type) {
  return type == StepType::kLeftSwing ? 0 : type == StepType::kRightSwing ? 1 : -1;
}

WalkingController::WalkingController(const Skeleton& skeleton,
                                     std::shared_ptr<const ReferenceMotion> reference,
                                     ControllerSettings settings)
    : skeleton_(skeleton), reference_(std::move(reference)), settings_(settings) {
  reset(0);
}

void WalkingController::reset(int reference_frame) {
  timing_offset_ = 0;
  have_heading_goal_ = false;
  fresh_ = true;
  have_prev_error_ = false;
  stitch_.assign(skeleton_.size(), Quat::Identity());
  begin_step(reference_frame);
  frame_ = reference_frame;
  status_ = {};
}

void WalkingController::begin_step(int frame) {
  // stitching (docs/design.md §5): the displacement between where the last target pose was heading
  // and the new step's first frame, per joint, faded out over the step. It is the feedback's offset
  // from the reference (target · ref⁻¹) plus the jump from the old step's next reference frame to
  // the new step's first (frames skipped by an early touchdown, or an extension cut short); the
  // reference's own motion over that frame is not a displacement.
  stitch_.assign(skeleton_.size(), Quat::Identity());
  if (!fresh_) {
    const Pose next = extended_ > 0 ? extended_pose(extended_ + 1) : reference_->frame(frame_);
    const Pose first = reference_->frame(frame);
    for (int b = 1; b < skeleton_.size(); ++b)
      stitch_[b] = target_.rotations[b] * reference_now_.rotations[b].conjugate() *
                   next.rotations[b] * first.rotations[b].conjugate();
  }
  step_ = reference_->step_at(frame);
  frame_ = frame;
  extended_ = 0;
  have_prev_error_ = false;
  // rule 5: sagittal root-to-stance-ankle distance at touchdown, reference and simulation
  touchdown_lead_ref_ = touchdown_lead_sim_ = 0.0;
}

Pose WalkingController::extended_pose(int n) const {
  // the step's last frame continued: root at constant velocity, joints at constant angular
  // velocity, the stance leg held (docs/design.md §5)
  const Pose last = reference_->frame(step_.end - 1);
  const Pose before = reference_->frame(step_.end - 2);
  Pose p = last;
  p.root_position += n * (last.root_position - before.root_position);
  const int stance = swing_side(step_.type) == 0 ? 1 : 0;
  const Leg& held = kLegs[stance];
  const Leg& swinging = kLegs[1 - stance];
  for (int b = 0; b < skeleton_.size(); ++b) {
    if (b == held.thigh || b == held.shin || b == held.foot) continue;
    if (b == swinging.thigh && settings_.extension_holds_swing_hip) continue;
    const Quat delta = last.rotations[b] * before.rotations[b].conjugate();
    const Eigen::AngleAxisd aa(delta);
    p.rotations[b] = Quat(Eigen::AngleAxisd(aa.angle() * n, aa.axis())) * last.rotations[b];
  }
  project_to_hinges(skeleton_, p);
  return p;
}

Pose WalkingController::timeline_frame(int k) const {
  if (k >= 0 || !settings_.mends.first_frame_rates) return reference_->frame(k);
  return extrapolate_before(reference_->frame(0), reference_->frame(1), reference_->frame(2));
}

void WalkingController::update_feedforward() {
  Feedforward& ff = feedforward_;
  const FeedforwardMends& m = settings_.mends;
  if (m.extension_rates) {
    // the controller's own timeline: an extended step continues as extended_pose, whose frame 0
    // is the step's last reference frame
    ff.prev = extended_ > 0 ? extended_pose(extended_ - 1) : timeline_frame(frame_ - 1);
    ff.cur = reference_now_;
    ff.next = extended_ > 0 ? extended_pose(extended_ + 1) : reference_->frame(frame_ + 1);
  } else {
    // legacy: the reference around the frame counter, frozen during an extension
    ff.prev = timeline_frame(frame_ - 1);
    ff.next = reference_->frame(frame_ + 1);
    if (extended_ > 0) {
      ff.cur = reference_->frame(frame_);
      edit_reference(ff.cur);
    } else {
      ff.cur = reference_now_;  // the frame counter's frame, edited
    }
  }
  // the live edit applies to the feed-forward as to the target, so its rates are those of the
  // motion tracked (a person's knee bend and still arms), not the walk's
  edit_reference(ff.prev);
  edit_reference(ff.next);
  ff.weight.assign(skeleton_.size(), 1.0);
  const int swing = swing_side(step_.type);
  if (m.stance_foot_weight) {
    // rule 1: a stance foot's target is slerp(simulated, reference, g) (both in double support)
    const double g = phase_g(status_.phase);
    if (swing >= 0)
      ff.weight[kLegs[swing == 0 ? 1 : 0].foot] = g;
    else
      for (const Leg& leg : kLegs) ff.weight[leg.foot] = g;
  }
}

Pose WalkingController::stitched(const Pose& base, double t) const {
  Pose p = base;
  const double fade = 1.0 - phase_h(t);
  if (fade <= 0.0) return p;
  for (int b = 1; b < skeleton_.size(); ++b)
    p.rotations[b] = Quat::Identity().slerp(fade, stitch_[b]) * p.rotations[b];
  project_to_hinges(skeleton_, p);
  return p;
}

const Pose& WalkingController::update(const SimulatedFrame& sim, const Theta& theta) {
  // contact-timing synchronisation: a swing ends at touchdown once past touchdown_phase, or when
  // the reference step has been extended too long; a STOP ends with the reference
  const double t_now = step_.phase(frame_);
  const int swing = swing_side(step_.type);
  const bool touchdown = swing >= 0 && t_now > settings_.touchdown_phase && sim.foot_contact[swing];
  const bool ended =
      swing < 0 ? frame_ >= step_.end : touchdown || extended_ >= settings_.max_extension_frames;
  if (ended && !fresh_) {
    timing_offset_ += step_.end - std::min(frame_, step_.end) - extended_;
    begin_step(step_.end);
  } else if (frame_ >= step_.end && swing >= 0) {
    ++extended_;
  }

  const double t = step_.phase(frame_);
  reference_now_ = extended_ > 0 ? extended_pose(extended_) : reference_->frame(frame_);
  if (edit_) edit_(reference_now_);
  target_ = stitched(reference_now_, t);
  apply_feedback(target_, sim, theta, t);
  project_to_hinges(skeleton_, target_);

  status_.step = step_.type;
  status_.phase = t;
  status_.reference_frame = frame_;
  status_.timing_offset = timing_offset_;
  status_.extended_frames = extended_;
  update_feedforward();
  fresh_ = false;
  if (extended_ == 0) ++frame_;
  return target_;
}

void WalkingController::apply_feedback(Pose& target, const SimulatedFrame& sim, const Theta& th,
                                       double t) {
  const int swing = swing_side(step_.type);
  const double h = phase_h(t), g = phase_g(t);
  const double fps = reference_->fps();

  // the reference and the simulation, each in its own heading frame; the target is built
  // turned into the simulation's heading so global orientations compare (docs/design.md §5)
  const GlobalPose ref = forward_kinematics(skeleton_, reference_now_);
  // headings from the stance foot, which is planted: the pelvis's own yaw oscillates with the
  // gait and is part of what the stance hip servoes
  const int planted = swing == 0 ? kFootR : kFootL;
  const int heading_body = planted;
  const HeadingFrame ref_heading =
      heading_frame(ref.positions[kPelvis], ref.orientations[heading_body]);
  const HeadingFrame sim_heading =
      heading_frame(sim.global.positions[kPelvis], sim.global.orientations[heading_body]);
  const Quat align = sim_heading.rotation * ref_heading.rotation.conjugate();
  target.rotations[kPelvis] = align * target.rotations[kPelvis];
  // the walking direction: references walk along +x, which `align` turns into the simulation's
  // (the stance foot's own yaw, toe-out included, cancels)
  const double walking_yaw = heading_angle(align);
  if (!have_heading_goal_) set_heading_goal(walking_yaw);
  // the yaw the swing leg adds toward the heading goal (below)
  const double yaw_error = std::remainder(heading_goal_ - walking_yaw, 2.0 * kPi);
  const double turn = std::clamp(settings_.heading_gain * yaw_error, -settings_.heading_max_turn,
                                 settings_.heading_max_turn);

  // feedback signals (docs/design.md §5): v, v_d root velocities; d, d_d root minus stance ankle.
  // v_d over the last frame like v: legacy, the forward difference at the reference's first frame
  // and the frame counter's predecessor in an extension (n frames back after n extended frames);
  // mended, the frame before on the controller's own timeline
  Vec3 v_d;
  const FeedforwardMends& m = settings_.mends;
  if (m.extension_velocity_mended() || m.first_frame_rates) {
    previous_ = extended_ > 0 && m.extension_velocity_mended() ? extended_pose(extended_ - 1)
                                                               : timeline_frame(frame_ - 1);
    const Pose& now = frame_ > 0 || m.first_frame_rates ? reference_now_ : reference_->frame(1);
    v_d = horizontal(now.root_position - previous_.root_position) * fps;
  } else {
    previous_ = reference_->frame(std::max(0, frame_ - 1));
    const Pose ref_b = frame_ > 0 ? reference_now_ : reference_->frame(1);
    v_d = horizontal(ref_b.root_position - previous_.root_position) * fps;
  }
  const int stance = swing == 0 ? 1 : 0;  // STOP: measure against the right foot
  const Leg& st = kLegs[stance];
  const Vec3 d_d = horizontal(ref.positions[kPelvis] - ref.positions[st.foot]);
  const Vec3 d = horizontal(sim.global.positions[kPelvis] - sim.global.positions[st.foot]);
  Vec3 v_d_local = ref_heading.to_local_vector(v_d);
  if (settings_.mean_step_velocity) {
    const Vec3 travel =
        reference_->frame(step_.end).root_position - reference_->frame(step_.start).root_position;
    v_d_local.x() =
        ref_heading.to_local_vector(horizontal(travel)).x() * fps / std::max(1, step_.length());
  }
  const Vec3 dv = sim_heading.to_local_vector(horizontal(sim.root_velocity)) - v_d_local;
  const Vec3 dd = sim_heading.to_local_vector(d) - ref_heading.to_local_vector(d_d);
  status_.velocity_error = dv;
  status_.position_error = dd;
  // world vectors (in the simulation's heading) of the sagittal and coronal parts
  const Vec3 f = sim_heading.forward(), l = sim_heading.left();
  const Vec3 dv_sag = dv.x() * f, dv_cor = dv.y() * l;
  const Vec3 dd_sag = dd.x() * f, dd_cor = dd.y() * l;

  // the reference's body orientations, turned into the simulation's heading
  const GlobalPose tg = forward_kinematics(skeleton_, target);

  if (swing < 0) {
    // double support: both feet settle to their reference orientation
    for (const Leg& leg : kLegs)
      set_world_orientation(target, leg.foot, sim.global.orientations[leg.shin],
                            sim.global.orientations[leg.foot].slerp(g, tg.orientations[leg.foot]));
    status_.swing_lift = 0.0;
    return;
  }
  const Leg& sw = kLegs[swing];

  // 2. stance hip: the stance thigh moves from its reference toward its simulated orientation,
  // under the reference pelvis, so the stance hip servoes the unactuated pelvis to the reference
  // pelvis orientation
  const double w_stance_hip = settings_.stance_hip_ramp ? h : 1.0;
  set_world_orientation(
      target, st.thigh, tg.orientations[kPelvis],
      tg.orientations[st.thigh].slerp(w_stance_hip, sim.global.orientations[st.thigh]));

  // 3. swing hip, the balance rule: foot placement from the velocity and position errors. The
  // thigh's world orientation is realised under the simulated pelvis, so a tilting pelvis does
  // not carry the foot placement with it
  const double k_pos = dd.x() < 0 ? th.swing_pos_sag : th.swing_pos_sag_faster;
  const Quat r_sag = exp_rotation(-h * th.swing_vel_sag * tilt_axis(dv_sag)) *
                     exp_rotation(-h * k_pos * tilt_axis(dd_sag));
  const double h_cor = settings_.early_coronal_placement ? std::sqrt(h) : h;
  const Quat r_cor = exp_rotation(-h_cor * th.swing_vel_cor * tilt_axis(dv_cor)) *
                     exp_rotation(-h_cor * th.swing_pos_cor * tilt_axis(dd_cor));
  // heading: the swing leg twists about its own axis toward the goal, so the foot lands turned
  // without moving sideways; the next stance foot carries the walk round
  const Quat twist(Eigen::AngleAxisd(h * turn, tg.orientations[sw.thigh] * -Vec3::UnitZ()));
  const Quat swing_thigh = r_cor * r_sag * twist * tg.orientations[sw.thigh];
  set_world_orientation(target, sw.thigh, sim.global.orientations[kPelvis], swing_thigh);

  // 1. stance foot toward its reference orientation; 6. stance ankle feedback on top; realised
  // under a shin halfway between the simulated and the reference one: under the reference shin
  // the ankle servoes the shank's lean so stiffly that the foot rolls onto its heel (the centre
  // of pressure sat at the heel edge through stance), under the simulated shin the shank's lean
  // is not servoed at all (docs/walking.md)
  const double s = settings_.stance_ankle_uses_g ? g : h;
  const Vec3 dv_h = dv.x() * f + dv.y() * l, dd_h = dd.x() * f + dd.y() * l;
  const Quat stance_aim = settings_.flat_stance_foot ? heading_rotation(tg.orientations[st.foot])
                                                     : tg.orientations[st.foot];
  const Quat stance_foot = exp_rotation(s * th.stance_vel * tilt_axis(dv_h)) *
                           exp_rotation(s * th.stance_pos * tilt_axis(dd_h)) *
                           sim.global.orientations[st.foot].slerp(g, stance_aim);
  set_world_orientation(target, st.foot,
                        sim.global.orientations[st.shin].slerp(settings_.stance_ankle_shin_blend,
                                                               tg.orientations[st.shin]),
                        stance_foot);

  // the swing foot keeps its reference orientation in the world, under the shin the swing hip
  // and knee targets will give
  Quat swing_foot = Quat(Eigen::AngleAxisd(h * turn, kUp)) * tg.orientations[sw.foot];
  // 5. push-off: the trailing foot rotates by K_stp_pos (L_ref - L_sim) early in the step
  if (settings_.push_off_gain != 0.0 && t < settings_.push_off_phase) {
    if (t == 0.0) {
      touchdown_lead_ref_ = ref_heading.to_local_vector(d_d).x();
      touchdown_lead_sim_ = sim_heading.to_local_vector(d).x();
    }
    swing_foot = exp_rotation(settings_.push_off_gain *
                              (touchdown_lead_ref_ - touchdown_lead_sim_) * tilt_axis(f)) *
                 swing_foot;
  }
  set_world_orientation(target, sw.foot, swing_thigh * target.rotations[sw.shin], swing_foot);

  // from here on the target pose hangs from the simulated pelvis
  target.root_position = sim.global.positions[kPelvis];
  target.rotations[kPelvis] = sim.global.orientations[kPelvis];

  // 4. swing-foot height: lift the swing ankle (or the stance ankle) by δ with leg IK, both feet
  // keeping their global orientation
  const double flat = flat_foot_ankle_height(skeleton_);
  const double e = (ref.positions[sw.foot].z() - flat) - (sim.global.positions[sw.foot].z() - flat);
  const double e_rate = have_prev_error_ ? (e - swing_error_prev_) * fps : 0.0;
  swing_error_prev_ = e;
  have_prev_error_ = true;
  double delta = h * (th.swing_height_pos * e + th.swing_height_vel * e_rate) +
                 th.swing_mid_lift * phase_sigma(t);
  if (settings_.swing_lift_airborne && delta > 0.0 && sim.foot_contact[swing]) delta = 0.0;
  status_.swing_lift = delta;
  if (settings_.stance_height_servo > 0.0) {
    // the pelvis as high above the stance ankle as the reference's: the ankle moves up in the
    // target (the leg shortens) by the excess height
    const GlobalPose cur = forward_kinematics(skeleton_, target);
    const double want = ref.positions[kPelvis].z() - ref.positions[st.foot].z();
    const double have = sim.global.positions[kPelvis].z() - sim.global.positions[st.foot].z();
    const double target_have = cur.positions[kPelvis].z() - cur.positions[st.foot].z();
    const double lift = settings_.stance_height_servo * (have - want) + (target_have - have);
    solve_leg_ik(skeleton_, target, st, cur.positions[st.foot] + lift * kUp,
                 cur.orientations[st.foot]);
  }
  const GlobalPose now = forward_kinematics(skeleton_, target);
  const Leg& lifted = delta > 0 ? sw : st;
  solve_leg_ik(skeleton_, target, lifted, now.positions[lifted.foot] + std::abs(delta) * kUp,
               now.orientations[lifted.foot]);
}

}  // namespace kw

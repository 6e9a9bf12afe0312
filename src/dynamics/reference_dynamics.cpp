#include "dynamics/reference_dynamics.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "character/character.h"
#include "character/mjcf.h"
#include "kinematics/center_of_mass.h"
#include "kinematics/foot_geometry.h"
#include "kinematics/forward_kinematics.h"
#include "kinematics/support_polygon.h"
#include "motion/steps.h"
#include "sim/mujoco_model.h"

namespace kw {
namespace {

// The character alone, without a floor and with every constraint (contacts, joint limits) off:
// inverse dynamics then gives the generalised force the motion needs, and the root's share of it
// is what the outside world (the floor) must supply.
ModelPtr free_model(const Skeleton& sk) {
  MjcfOptions o = default_mjcf_options();
  o.include_floor = false;
  ModelPtr m = load_model(make_mjcf(sk, o));
  m->opt.disableflags |= mjDSBL_CONSTRAINT | mjDSBL_CONTACT | mjDSBL_LIMIT;
  return m;
}

// The frames [first, last) of the steady steps: the swing steps, without the first and last one
// that the clip may cut short (as reference_summary.cpp measures speed and cadence).
std::pair<int, int> steady_frames(const FootContacts& contacts, const Motion& motion) {
  std::vector<Step> swings;
  for (const Step& st : segment_steps(contacts, motion.fps))
    if (st.type != StepType::kStop) swings.push_back(st);
  if (swings.size() >= 4) swings = std::vector<Step>(swings.begin() + 1, swings.end() - 1);
  if (swings.empty()) return {0, motion.size()};
  return {swings.front().start, swings.back().end};
}

}  // namespace

ReferenceDynamics reference_dynamics(const Skeleton& sk, const Motion& motion,
                                     const ReferenceDynamicsOptions& options) {
  const int n = motion.size();
  if (n < 3)
    throw std::invalid_argument(
        "reference_dynamics: needs at least 3 frames (central differences)");
  const ModelPtr model = free_model(sk);
  const mjModel* m = model.get();
  const DataPtr data = make_data(m);
  mjData* d = data.get();
  const BodyMap map = make_body_map(sk, m);
  const int nq = m->nq, nv = m->nv;
  const double dt = motion.frame_time();

  ReferenceDynamics r;
  r.mass_kg = sk.total_mass();
  const double weight = r.mass_kg * kGravity;

  // generalised positions of every frame, and the velocity between consecutive frames in MuJoCo's
  // conventions (root linear velocity world-frame, angular velocities in the child body's frame)
  std::vector<std::vector<double>> qpos(n, std::vector<double>(nq));
  for (int f = 0; f < n; ++f) {
    std::copy(m->qpos0, m->qpos0 + nq, qpos[f].begin());
    pose_to_qpos(sk, map, motion.frames[f], qpos[f].data());
  }
  std::vector<std::vector<double>> between(n - 1, std::vector<double>(nv));
  for (int f = 0; f + 1 < n; ++f)
    mj_differentiatePos(m, between[f].data(), dt, qpos[f].data(), qpos[f + 1].data());

  // the walk's forward direction and its positions per frame
  const Vec3 travel =
      horizontal(motion.frames[n - 1].root_position - motion.frames[0].root_position);
  r.forward = travel.norm() > 1e-6 ? Vec3(travel.normalized()) : kForward;
  std::vector<GlobalPose> global(n);
  std::vector<Vec3> com(n);
  for (int f = 0; f < n; ++f) {
    global[f] = forward_kinematics(sk, motion.frames[f]);
    com[f] = whole_body_com(sk, global[f]);
  }
  const FootContacts contacts = detect_foot_contacts(sk, motion, options.contacts);
  const auto [steady_first, steady_end] = steady_frames(contacts, motion);

  r.grf_vertical_min_bw = std::numeric_limits<double>::infinity();
  r.grf_vertical_max_bw = -std::numeric_limits<double>::infinity();
  r.pelvis_speed_min_mps = r.cm_speed_min_mps = std::numeric_limits<double>::infinity();
  r.pelvis_speed_max_mps = r.cm_speed_max_mps = -std::numeric_limits<double>::infinity();
  int outside = 0, steady_count = 0;
  const int root = map.dof_adr[0];
  for (int f = 1; f + 1 < n; ++f) {
    // central differences: the mean of the two neighbouring velocities, and their change
    std::copy(qpos[f].begin(), qpos[f].end(), d->qpos);
    for (int i = 0; i < nv; ++i) {
      d->qvel[i] = 0.5 * (between[f - 1][i] + between[f][i]);
      d->qacc[i] = (between[f][i] - between[f - 1][i]) / dt;
    }
    mj_inverse(m, d);

    // the root rows: force in the world frame; torque about the root's origin in the root frame
    FloorWrench w;
    w.frame = f;
    w.com = com[f];
    w.force = Vec3(d->qfrc_inverse[root], d->qfrc_inverse[root + 1], d->qfrc_inverse[root + 2]);
    const Quat root_orientation = motion.frames[f].rotations[0].normalized();
    const Vec3 torque_o =
        root_orientation *
        Vec3(d->qfrc_inverse[root + 3], d->qfrc_inverse[root + 4], d->qfrc_inverse[root + 5]);
    const Vec3 o = motion.frames[f].root_position;
    // the centre of pressure p on z = 0: the point about which the floor's moment
    // M_p = M_o + (o - p) x F has no horizontal part (a floor pushes and rubs, it cannot twist
    // about a horizontal axis)
    if (w.force.z() > 0) {
      w.cop = Vec3(o.x() - (torque_o.y() + o.z() * w.force.x()) / w.force.z(),
                   o.y() + (torque_o.x() - o.z() * w.force.y()) / w.force.z(), 0.0);
      w.free_moment = (torque_o + (o - w.cop).cross(w.force)).z();
    }

    // the support polygon: the sole corners on the floor (Support)
    std::vector<Vec2> sole;
    std::vector<Vec2> all_corners;
    for (int side = 0; side < 2; ++side) {
      const int foot = side == 0 ? kFootL : kFootR;
      const auto corners = box_corners(sk, global[f], foot);
      const auto before = box_corners(sk, global[f - 1], foot);
      const auto after = box_corners(sk, global[f + 1], foot);
      const bool detected = side == 0 ? contacts.left[f] : contacts.right[f];
      bool down = false;
      w.sole_height_m[side] = sole_heights(sk, global[f], foot).lowest();
      for (int i = 0; i < 4; ++i) {
        const Vec2 c(corners[i].x(), corners[i].y());
        all_corners.push_back(c);
        bool on = detected;
        if (options.support == ReferenceDynamicsOptions::Support::kSoleCorners) {
          // the slower of the two neighbouring intervals: a corner that touches down stays put
          // from then on, one that lifts off was still until then
          const double speed = std::min(horizontal(corners[i] - before[i]).norm(),
                                        horizontal(after[i] - corners[i]).norm()) /
                               dt;
          on = corners[i].z() <= options.sole_contact_height_m &&
               speed <= options.sole_contact_speed_mps;
        }
        if (on) sole.push_back(c);
        down = down || on;
      }
      if (down) ++w.feet_in_contact;
      (side == 0 ? w.left_down : w.right_down) = down;
    }
    const Vec2 cop2(w.cop.x(), w.cop.y());
    if (w.force.z() > 0) {
      w.cop_outside_m = sole.empty() ? distance_outside(convex_hull(all_corners), cop2)
                                     : distance_outside(convex_hull(sole), cop2);
      if (sole.empty()) w.cop_outside_m = std::max(w.cop_outside_m, options.cop_tolerance_m + 1e-9);
      w.cop_inside = w.cop_outside_m <= options.cop_tolerance_m;
      r.cop_outside_max_m = std::max(r.cop_outside_max_m, w.cop_outside_m);
    }
    if (!w.cop_inside) ++outside;

    // force figures
    const double fz = w.force.z() / weight;
    const double fh = horizontal(w.force).norm() / weight;
    r.grf_vertical_min_bw = std::min(r.grf_vertical_min_bw, fz);
    r.grf_vertical_max_bw = std::max(r.grf_vertical_max_bw, fz);
    if (fh > r.grf_horizontal_max_g) {
      r.grf_horizontal_max_g = fh;
      r.grf_horizontal_max_frame = f;
    }
    if (fz >= options.friction_min_vertical_bw) {
      r.friction_needed = std::max(r.friction_needed, fh / fz);
      r.torsion_needed_m = std::max(r.torsion_needed_m, std::abs(w.free_moment) / w.force.z());
    }
    r.free_moment_max_nm = std::max(r.free_moment_max_nm, std::abs(w.free_moment));

    // forward speeds over the steady steps (central differences of the positions)
    if (f >= steady_first && f < steady_end) {
      const double pelvis =
          (motion.frames[f + 1].root_position - motion.frames[f - 1].root_position).dot(r.forward) /
          (2 * dt);
      const double cm = (com[f + 1] - com[f - 1]).dot(r.forward) / (2 * dt);
      r.pelvis_speed_min_mps = std::min(r.pelvis_speed_min_mps, pelvis);
      r.pelvis_speed_max_mps = std::max(r.pelvis_speed_max_mps, pelvis);
      r.cm_speed_min_mps = std::min(r.cm_speed_min_mps, cm);
      r.cm_speed_max_mps = std::max(r.cm_speed_max_mps, cm);
      r.mean_speed_mps += cm;
      ++steady_count;
    }
    r.wrenches.push_back(w);
  }
  r.frames_evaluated = n - 2;
  r.cop_outside_share = static_cast<double>(outside) / r.frames_evaluated;
  if (steady_count > 0) {
    r.mean_speed_mps /= steady_count;
  } else {
    r.pelvis_speed_min_mps = r.pelvis_speed_max_mps = r.cm_speed_min_mps = r.cm_speed_max_mps = 0;
  }
  return r;
}

nlohmann::json to_json(const ReferenceDynamics& r) {
  return {{"body_mass_kg", r.mass_kg},
          {"dynamics_frames", r.frames_evaluated},
          {"mean_speed_mps", r.mean_speed_mps},
          {"pelvis_speed_min_mps", r.pelvis_speed_min_mps},
          {"pelvis_speed_max_mps", r.pelvis_speed_max_mps},
          {"cm_speed_min_mps", r.cm_speed_min_mps},
          {"cm_speed_max_mps", r.cm_speed_max_mps},
          {"grf_vertical_min_bw", r.grf_vertical_min_bw},
          {"grf_vertical_max_bw", r.grf_vertical_max_bw},
          {"grf_horizontal_max_g", r.grf_horizontal_max_g},
          {"grf_horizontal_max_frame", r.grf_horizontal_max_frame},
          {"cop_outside_share", r.cop_outside_share},
          {"cop_outside_max_m", r.cop_outside_max_m},
          {"friction_needed", r.friction_needed},
          {"free_moment_max_nm", r.free_moment_max_nm},
          {"torsion_needed_m", r.torsion_needed_m}};
}

nlohmann::json to_json(const FloorWrench& w) {
  return {{"frame", w.frame},
          {"force_n", {w.force.x(), w.force.y(), w.force.z()}},
          {"cop_m", {w.cop.x(), w.cop.y()}},
          {"cop_outside_m", w.cop_outside_m},
          {"cop_inside", w.cop_inside},
          {"free_moment_nm", w.free_moment},
          {"left_down", w.left_down},
          {"right_down", w.right_down},
          {"sole_height_m", {w.sole_height_m[0], w.sole_height_m[1]}},
          {"com_m", {w.com.x(), w.com.y(), w.com.z()}}};
}

}  // namespace kw

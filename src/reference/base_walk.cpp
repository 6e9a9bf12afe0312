#include "reference/base_walk.h"

#include <array>
#include <cmath>

#include "character/character.h"
#include "kinematics/center_of_mass.h"
#include "kinematics/foot_geometry.h"
#include "kinematics/forward_kinematics.h"
#include "kinematics/leg_ik.h"
#include "kinematics/support_polygon.h"
#include "reference/cart_table.h"
#include "reference/gait_curve.h"

namespace kw {
namespace {

Quat rot(const Vec3& axis, double degrees) {
  return Quat(Eigen::AngleAxisd(deg(degrees), axis));
}

// smooth 0 -> 1 over [0, 1]
double smoothstep(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * (3 - 2 * s);
}

struct Curves {
  GaitCurve hip, knee, ankle;
  double hip_mean;
};

// Sets the joint rotations of one frame from the curves; the root stays at the origin.
Pose curve_pose(const Skeleton& sk, const GaitDef& gait, const Curves& c, double phase_left) {
  const double two_pi = 2 * kPi;
  Pose p = Pose::rest(sk);
  const double phase[2] = {phase_left, phase_left + 0.5};  // left, right
  // pelvis: yaw puts the swing side forward; roll drops the swing side (docs/design.md §4)
  const double yaw = -gait.pelvis_rotation_amplitude * std::cos(two_pi * phase_left);
  const double tilt =
      gait.pelvis_mean_tilt + gait.pelvis_tilt_amplitude * std::cos(2 * two_pi * phase_left);
  const double roll = gait.pelvis_obliquity_amplitude * std::sin(two_pi * phase_left);
  const Quat pelvis = rot(kUp, yaw) * rot(Vec3::UnitY(), tilt) * rot(Vec3::UnitX(), roll);
  p.rotations[kPelvis] = pelvis;

  for (int side = 0; side < 2; ++side) {
    const Leg l = side == 0 ? kLeftLeg : kRightLeg;
    const double ph = phase[side] - std::floor(phase[side]);
    // the thigh's world orientation: hip flexion relative to the tilted pelvis; frontal lean over
    // the stance foot (hip adduction in stance)
    const double lateral = side == 0 ? 1.0 : -1.0;
    const double adduction =
        ph < gait.toe_off ? gait.stance_hip_adduction * std::sin(kPi * ph / gait.toe_off) : 0.0;
    const Quat thigh =
        rot(Vec3::UnitY(), -(c.hip(ph) - tilt)) * rot(Vec3::UnitX(), -lateral * adduction);
    p.rotations[l.thigh] = pelvis.conjugate() * thigh;
    p.rotations[l.shin] = hinge_rotation(sk[l.shin].hinge_axis, deg(c.knee(ph)));
    p.rotations[l.foot] = rot(Vec3::UnitY(), -c.ankle(ph));  // dorsiflexion lifts the toes
  }

  // trunk upright over the tilted pelvis, thorax counter-rotating, head level and looking ahead
  p.rotations[kAbdomen] = rot(Vec3::UnitY(), -gait.pelvis_mean_tilt);
  const Quat abdomen = pelvis * p.rotations[kAbdomen];
  const Quat chest = rot(kUp, (1.0 - gait.thorax_counter_rotation) * yaw);
  p.rotations[kChest] = abdomen.conjugate() * chest;
  p.rotations[kHead] = chest.conjugate();

  // arms swing opposite to the same-side leg
  for (int side = 0; side < 2; ++side) {
    const double ph = phase[side] - std::floor(phase[side]);
    const double lateral = side == 0 ? 1.0 : -1.0;
    const double flexion = -gait.arm_swing_gain * (c.hip(ph) - c.hip_mean);
    const int upper = side == 0 ? kUpperArmL : kUpperArmR;
    const int fore = side == 0 ? kForearmL : kForearmR;
    // shoulder flexion swings the arm forward: rotation about -y; abduction away from the trunk
    p.rotations[upper] =
        rot(Vec3::UnitY(), -flexion) * rot(Vec3::UnitX(), lateral * gait.shoulder_abduction);
    const double elbow =
        gait.elbow_mean + gait.elbow_amplitude * flexion / (gait.arm_swing_gain * 20.0);
    p.rotations[fore] = hinge_rotation(sk[fore].hinge_axis, deg(elbow));
  }
  return p;
}

double wrap(double phase) {
  return phase - std::floor(phase);
}

// A periodic path as harmonics per cycle of `per` frames: (cos, sin) coefficients of harmonic h.
using Harmonics = std::vector<std::array<Vec3, 2>>;

Vec3 evaluate(const Harmonics& h, double k, int per) {
  Vec3 r = Vec3::Zero();
  for (size_t j = 0; j < h.size(); ++j) {
    const double a = 2 * kPi * j * k / per;
    r += std::cos(a) * h[j][0] + std::sin(a) * h[j][1];
  }
  return r;
}

// least-squares harmonics 0..n of one cycle sampled at frames 0..per-1 (n <= per / 2; with
// n = per / 2 the harmonics interpolate the samples, the last one a cosine only)
Harmonics fit_harmonics(const std::vector<Vec3>& samples, int n) {
  const int per = static_cast<int>(samples.size());
  n = std::min(n, per / 2);
  Harmonics h(n + 1, {Vec3::Zero(), Vec3::Zero()});
  for (int j = 0; j <= n; ++j)
    for (int k = 0; k < per; ++k) {
      const double a = 2 * kPi * j * k / per;
      const double w = (j == 0 || 2 * j == per ? 1.0 : 2.0) / per;
      h[j][0] += w * std::cos(a) * samples[k];
      h[j][1] += w * std::sin(a) * samples[k];
    }
  return h;
}

// lowest point of a foot's box, m
double lowest_corner(const Skeleton& sk, const Pose& p, int foot) {
  double lowest = 1e9;
  for (const Vec3& c : box_corners(sk, forward_kinematics(sk, p), foot))
    lowest = std::min(lowest, c.z());
  return lowest;
}

// Stance of one foot (heel strike at phase 0, toe-off at gait.toe_off) on a footprint: the
// flat-foot ankle position F. The foot rolls about its heel, lies flat, then rolls about the ball
// of the foot; the pivot stays put on the floor.
class Stance {
 public:
  Stance(const Skeleton& sk, const GaitDef& gait, int foot, const Quat& strike, const Quat& lift)
      : gait_(gait), strike_(strike), lift_(lift) {
    const Geom& sole = sk[foot].geom;
    const double heel_x = sole.from.x() - sole.half_size.x();
    const double bottom = sole.from.z() - sole.half_size.z();
    heel_ = Vec3(heel_x, 0, bottom);
    ball_ = Vec3(heel_x + gait.ball_of_foot * 2 * sole.half_size.x(), 0, bottom);
  }

  Quat foot_orientation(double ph) const {
    if (ph < gait_.foot_flat)
      return strike_.slerp(smoothstep(ph / gait_.foot_flat), Quat::Identity());
    if (ph < gait_.heel_rise) return Quat::Identity();
    // the heel rises slowly in terminal stance and fast in pre-swing, once the other foot is
    // down (Perry & Burnfield ch. 4): ease in with the cube
    const double s = (ph - gait_.heel_rise) / (gait_.toe_off - gait_.heel_rise);
    return Quat::Identity().slerp(s * s * s, lift_);
  }

  // ankle position at phase ph on footprint F: pivot (fixed in the world) minus the rotated pivot
  Vec3 ankle(double ph, const Vec3& footprint) const {
    const Vec3& pivot = ph < 0.5 * (gait_.foot_flat + gait_.heel_rise) ? heel_ : ball_;
    return footprint + pivot - foot_orientation(ph) * pivot;
  }

  // the footprint whose stance at phase ph puts the ankle at `ankle`
  Vec3 footprint(double ph, const Vec3& ankle_position) const {
    return ankle_position - ankle(ph, Vec3::Zero());
  }

 private:
  const GaitDef& gait_;
  Quat strike_, lift_;  // the curves' foot orientations at heel strike and toe-off
  Vec3 heel_, ball_;    // pivots in the foot frame
};

}  // namespace

Motion synthesize_base_walk(const Skeleton& sk, const GaitDef& gait) {
  Curves c{GaitCurve(gait.hip), GaitCurve(gait.knee), GaitCurve(gait.ankle), 0.0};
  for (int k = 0; k < 100; ++k) c.hip_mean += c.hip(k / 100.0) / 100.0;
  const int per = gait.cycle_frames;
  const double flat = flat_foot_ankle_height(sk);
  const Leg legs[2] = {kLeftLeg, kRightLeg};
  const int strike_offset[2] = {0,
                                per / 2};  // heel strike frames: left at 0, right half a cycle on
  const auto phase_of = [&](double k) { return k / per; };
  // leg i's own phase at frame k (0 = its heel strike) and the frame of that heel strike
  const auto leg_phase = [&](int i, double k) { return wrap(phase_of(k - strike_offset[i])); };
  const auto strike_frame = [&](int i, int k) {
    return strike_offset[i] + per * static_cast<int>(std::floor(phase_of(k - strike_offset[i])));
  };
  const auto curve = [&](double k) { return curve_pose(sk, gait, c, phase_of(k)); };

  // the curves' foot orientations at heel strike and toe-off (the same for both legs, mirrored)
  std::vector<Stance> stance;
  for (int i = 0; i < 2; ++i) {
    const Quat strike = forward_kinematics(sk, curve(strike_offset[i])).orientations[legs[i].foot];
    const int lift_frame = strike_offset[i] + static_cast<int>(std::lround(gait.toe_off * per));
    const Quat lift = forward_kinematics(sk, curve(lift_frame)).orientations[legs[i].foot];
    stance.emplace_back(sk, gait, legs[i].foot, strike, lift);
  }
  // the curve pose of frame k with leg i's foot on its stance orientation, root at the origin
  const auto curve_on_stance = [&](double k, int i) {
    Pose p = curve(k);
    const int foot = legs[i].foot;
    p.rotations[foot] = forward_kinematics(sk, p).orientations[legs[i].shin].conjugate() *
                        stance[i].foot_orientation(leg_phase(i, k));
    return p;
  };
  const auto ankle_rel = [&](const Pose& p, int i) {
    return forward_kinematics(sk, p).positions[legs[i].foot];
  };

  // (1) one cycle of the root path with the last-struck foot's pivot pinned
  std::vector<Vec3> root1(per + 1);
  Vec3 print = Vec3::Zero();
  int primary = -1;
  for (int k = 0; k <= per; ++k) {
    const int now = leg_phase(0, k) < 0.5 ? 0 : 1;
    if (now != primary) {
      const Vec3 rel = ankle_rel(curve_on_stance(k, now), now);
      // the landing foot's footprint: where its ankle is with the previous root, on the floor
      const Vec3 root_prev =
          primary < 0 ? Vec3(0, 0, flat - rel.z() + stance[now].ankle(0, Vec3::Zero()).z())
                      : stance[primary].ankle(leg_phase(primary, k), print) -
                            ankle_rel(curve_on_stance(k, primary), primary);
      print = stance[now].footprint(0, root_prev + rel);
      print.z() = flat;
      primary = now;
    }
    root1[k] = stance[primary].ankle(leg_phase(primary, k), print) -
               ankle_rel(curve_on_stance(k, primary), primary);
  }

  // (2) smooth: linear progression plus a few harmonics of the periodic residual
  const Vec3 stride = horizontal(root1[per] - root1[0]);
  std::vector<std::array<Vec3, 2>> harmonics(gait.root_harmonics + 1, {Vec3::Zero(), Vec3::Zero()});
  for (int h = 0; h <= gait.root_harmonics; ++h)
    for (int k = 0; k < per; ++k) {
      const Vec3 e = root1[k] - root1[0] - stride * phase_of(k);
      const double a = 2 * kPi * h * k / per;
      const double w = (h == 0 ? 1.0 : 2.0) / per;
      harmonics[h][0] += w * std::cos(a) * e;
      harmonics[h][1] += w * std::sin(a) * e;
    }
  // the pelvis keeps a steady forward speed (its variation in human walking is a few per cent,
  // Winter ch. 4): the forward harmonics, which the pinned-foot pass exaggerates, are dropped
  // down to forward_speed_variation of their size
  const auto smooth_root = [&](double k) {
    Vec3 r = root1[0] + stride * phase_of(k);
    for (int h = 0; h <= gait.root_harmonics; ++h) {
      const double a = 2 * kPi * h * k / per;
      Vec3 d = std::cos(a) * harmonics[h][0] + std::sin(a) * harmonics[h][1];
      if (h > 0) d.x() *= gait.forward_speed_variation;
      r += d;
    }
    return r;
  };
  // where smoothing lifted the root so far that a stance leg cannot reach its pivot with the knee
  // bent by knee_reach_margin, lower it just enough; a tent-shaped envelope keeps that smooth
  const double thigh = -sk[legs[0].shin].offset.z(), shank = -sk[legs[0].foot].offset.z();
  const double reach = std::sqrt(thigh * thigh + shank * shank +
                                 2 * thigh * shank * std::cos(deg(gait.knee_reach_margin)));
  std::vector<double> drop(per, 0.0);
  for (int k = 0; k < per; ++k)
    for (int i = 0; i < 2; ++i) {
      const double ph = leg_phase(i, k);
      if (ph >= gait.toe_off) continue;
      Pose p = curve(k);
      p.root_position = smooth_root(k);
      const Vec3 hip = forward_kinematics(sk, p).positions[legs[i].thigh];
      // a first footprint guess from the unsmoothed pass is good enough to measure reach
      const Vec3 target = stance[i].ankle(ph, Vec3::Zero()) + Vec3(0, 0, flat);
      const Vec3 rel = ankle_rel(curve_on_stance(k, i), i);
      const Vec3 to_target(p.root_position.x() + rel.x() - hip.x(),
                           p.root_position.y() + rel.y() - hip.y(), 0);
      const double dz2 = reach * reach - to_target.squaredNorm();
      if (dz2 > 0) drop[k] = std::max(drop[k], hip.z() - (target.z() + std::sqrt(dz2)));
    }
  // RootPath::kCentreOfMass: the solved root's change of the pinned path (a periodic correction
  // and a longer stride); the swing foot's lift in mid-swing. Unused for kPinnedPivots.
  Harmonics correction;
  Vec3 extra_stride = Vec3::Zero();
  double swing_lift = 0.0;
  double print_shift = 0.0;  // m along x, the footprints' offset for cm_from_cop
  const auto root = [&](double k) {
    double d = 0.0;
    const int w = gait.drop_smoothing_frames;
    for (int j = -w; j <= w; ++j) {
      const int kk = ((static_cast<int>(std::lround(k)) + j) % per + per) % per;
      d = std::max(d, drop[kk] * (1.0 - std::abs(j) / (w + 1.0)));
    }
    Vec3 r = smooth_root(k) - (gait.root_drop + d) * kUp;
    if (!correction.empty()) r += evaluate(correction, k, per) + extra_stride * phase_of(k);
    return r;
  };
  // footprint of leg i's stance struck at frame `strike`: its mean foot-flat ankle position
  const auto footprint = [&](int i, int strike) {
    Vec3 sum = Vec3::Zero();
    int count = 0;
    for (int k = strike; k < strike + per; ++k) {
      const double ph = leg_phase(i, k);
      if (ph < gait.foot_flat || ph >= gait.heel_rise) continue;
      Pose p = curve_on_stance(k, i);
      p.root_position = root(k);
      sum += ankle_rel(p, i);
      ++count;
    }
    Vec3 f = sum / count;
    f.z() = flat;
    f.x() += print_shift;
    return f;
  };

  // the swing foot's lift: none at toe-off, all of it from the end of the lift fade to the start
  // of the landing, none again at heel strike
  const auto lift_window = [&](double ph) {
    if (ph < gait.toe_off) return 0.0;
    if (ph < gait.toe_off + gait.lift_fade) return smoothstep((ph - gait.toe_off) / gait.lift_fade);
    if (ph < gait.landing) return 1.0;
    return 1.0 - smoothstep((ph - gait.landing) / (1.0 - gait.landing));
  };

  // (3) a frame: curves, smoothed root, feet placed by leg IK
  const auto frame_at = [&](int k) {
    Pose p = curve(k);
    p.root_position = root(k);
    for (int i = 0; i < 2; ++i) {
      const Leg& leg = legs[i];
      const double ph = leg_phase(i, k);
      const int strike = strike_frame(i, k);
      const GlobalPose g = forward_kinematics(sk, p);
      const Vec3 curve_ankle = g.positions[leg.foot];
      const Quat curve_foot = g.orientations[leg.foot];
      // the curves' ankle at leg i's toe-off or heel strike near frame k (fractional frames)
      const auto curve_ankle_at = [&](double frame) {
        Pose q = curve(frame);
        q.root_position = root(frame);
        return ankle_rel(q, i);
      };
      // (kept apart so that without a lift the swing targets are the same numbers as ever)
      const auto lifted = [&](Vec3 target) {
        if (swing_lift > 0) target += swing_lift * lift_window(ph) * kUp;
        return target;
      };
      if (ph < gait.toe_off) {
        solve_leg_ik(sk, p, leg, stance[i].ankle(ph, footprint(i, strike)),
                     stance[i].foot_orientation(ph));
      } else if (ph < gait.toe_off + gait.lift_fade) {
        // from the toe-off pose into the curves: the offset at toe-off fades out
        const double s = smoothstep((ph - gait.toe_off) / gait.lift_fade);
        const Vec3 print = footprint(i, strike);
        const Vec3 offset =
            stance[i].ankle(gait.toe_off, print) - curve_ankle_at(strike + gait.toe_off * per);
        Vec3 target = curve_ankle + (1.0 - s) * offset;
        const Quat from_foot = stance[i].foot_orientation(gait.toe_off);
        solve_leg_ik(sk, p, leg, lifted(target), from_foot.slerp(s, curve_foot));
      } else if (ph >= gait.landing) {
        // from the curves onto the next heel strike: the offset at heel strike fades in
        const double s = smoothstep((ph - gait.landing) / (1.0 - gait.landing));
        const Vec3 offset =
            stance[i].ankle(0.0, footprint(i, strike + per)) - curve_ankle_at(strike + per);
        solve_leg_ik(sk, p, leg, lifted(curve_ankle + s * offset),
                     curve_foot.slerp(s, stance[i].foot_orientation(0.0)));
      } else if (swing_lift > 0) {
        solve_leg_ik(sk, p, leg, lifted(curve_ankle), curve_foot);
      }
    }
    return p;
  };

  if (gait.root_path == GaitDef::RootPath::kCentreOfMass) {
    // (4) the CM path: the pinned walk's, over a steady cycle (the walk is periodic up to the
    // stride, so any cycle will do), its lateral and vertical motion smoothed to a few harmonics,
    // its forward motion a steady speed with a dip at each mid-stance
    const int k0 = per;
    const auto cm_of = [&](int k) {
      return whole_body_com(sk, forward_kinematics(sk, frame_at(k)));
    };
    std::vector<Vec3> pinned_cm(per);
    for (int k = 0; k < per; ++k) pinned_cm[k] = cm_of(k0 + k);
    std::vector<Vec3> residual(per);
    for (int k = 0; k < per; ++k) residual[k] = pinned_cm[k] - pinned_cm[0] - stride * phase_of(k);
    Harmonics smooth_cm = fit_harmonics(residual, gait.cm_harmonics);
    for (size_t j = 1; j < smooth_cm.size(); ++j) smooth_cm[j][0].x() = smooth_cm[j][1].x() = 0;
    const Vec3 cm_stride = gait.cm_stride_scale * stride;
    const double cycle_s = per / gait.fps;
    const double mean_speed = cm_stride.x() / cycle_s;
    std::vector<double> cm_solved[2];  // cm_from_cop: the solved CM path over the cycle, x and y
    const auto cm_target = [&](int k) {
      Vec3 c = pinned_cm[0] + cm_stride * phase_of(k - k0) + evaluate(smooth_cm, k, per);
      if (!cm_solved[0].empty()) {
        for (int axis = 0; axis < 2; ++axis)
          c[axis] = cm_solved[axis][((k - k0) % per + per) % per];
        c.z() -= gait.cm_height_margin;
        return c;
      }
      // forward speed v (1 - e cos(4 pi (phase - slowest))): slowest at both mid-stances
      c.x() -= gait.cm_forward_speed_variation * mean_speed * cycle_s / (4 * kPi) *
               std::sin(4 * kPi * (phase_of(k) - gait.cm_slowest_phase));
      c.z() -= gait.cm_height_margin;
      return c;
    };

    // (5) the root that carries the CM along that path: fixed-point iterations, each adding the
    // remaining CM error (fitted as harmonics per cycle) to the root; the footprints follow the
    // root (they are where the curves put the flat foot), the stance legs are re-pinned every
    // time. The swing lift is updated alongside from the lowest sole corner in mid-swing.
    extra_stride = cm_stride - stride;
    correction.assign(gait.cm_root_harmonics + 1, {Vec3::Zero(), Vec3::Zero()});
    const double mid_swing_from = gait.toe_off + (1.0 - gait.toe_off) / 3.0;
    const double mid_swing_to = gait.toe_off + 2.0 * (1.0 - gait.toe_off) / 3.0;
    // cm_from_cop: the support polygon at frame k, from the walk's construction: the sole
    // corners on the floor of each stance footprint (the heel edge in the heel rocker, the front
    // edge in the forefoot rocker, all four when flat; a flat foot is aligned with the world)
    const auto support = [&](int k) {
      std::vector<Vec2> corners;
      for (int i = 0; i < 2; ++i) {
        const double ph = leg_phase(i, k);
        if (ph >= gait.toe_off) continue;
        const Vec3 print = footprint(i, strike_frame(i, k));
        const Geom& g = sk[legs[i].foot].geom;
        for (const double sx : {-1.0, 1.0}) {
          if ((sx < 0 && ph >= gait.heel_rise) || (sx > 0 && ph < gait.foot_flat)) continue;
          for (const double sy : {-1.0, 1.0})
            corners.emplace_back(print.x() + g.from.x() + sx * g.half_size.x(),
                                 print.y() + g.from.y() + sy * g.half_size.y());
        }
      }
      return convex_hull(corners);
    };
    const double mass = sk.total_mass();
    for (int it = 0; it < gait.cm_iterations; ++it) {
      // this pass's frames k0 - 1 .. k0 + per (the ends for central differences)
      std::vector<GlobalPose> global(per + 2);
      std::vector<Pose> poses(per + 2);
      for (int k = -1; k <= per; ++k) {
        poses[k + 1] = frame_at(k0 + k);
        global[k + 1] = forward_kinematics(sk, poses[k + 1]);
      }
      if (gait.cm_from_cop) {
        // the CM's height and vertical acceleration and the angular-momentum rate of this pass;
        // along x and y, the path whose cart-table COP is the no-force COP moved into the
        // support (GaitDef::cm_from_cop)
        CartTableCycle along[2];  // x, y
        along[0].advance = cm_stride.x();
        along[1].advance = cm_stride.y();
        std::vector<Vec3> cm(per + 2);
        for (int k = 0; k < per + 2; ++k) cm[k] = whole_body_com(sk, global[k]);
        const double dt = 1.0 / gait.fps;
        std::vector<double> cm_along[2];
        for (int k = 1; k <= per; ++k) {
          const Vec3 cm_acc = (cm[k + 1] - 2 * cm[k] + cm[k - 1]) / (dt * dt);
          // L' about the CM of point-mass segments: sum m_i (r_i - c) x (a_i - a_c)
          Vec3 rate = Vec3::Zero();
          if (gait.cop_angular_momentum)
            for (int b = 0; b < sk.size(); ++b) {
              const Vec3 r = body_com(sk, global[k], b);
              const Vec3 a =
                  (body_com(sk, global[k + 1], b) - 2 * r + body_com(sk, global[k - 1], b)) /
                  (dt * dt);
              rate += sk[b].mass * (r - cm[k]).cross(a - cm_acc);
            }
          for (int axis = 0; axis < 2; ++axis) {
            along[axis].dt = dt;
            along[axis].height.push_back(cm[k].z());
            along[axis].vertical_acceleration.push_back(cm_acc.z());
            // p_x moves back with L'_y, p_y forward with L'_x (cart_table.h)
            along[axis].moment_rate.push_back((axis == 0 ? -rate.y() : rate.x()) / mass);
            cm_along[axis].push_back(cm[k][axis]);
          }
        }
        // the COP that needs no horizontal force: below the CM, shifted by the moment
        for (int axis = 0; axis < 2; ++axis)
          for (int k = 0; k < per; ++k)
            along[axis].cop.push_back(cm_along[axis][k] +
                                      along[axis].moment_rate[k] /
                                          (along[axis].vertical_acceleration[k] + kGravity));
        for (int k = 0; k < per; ++k) {
          const Vec2 p = nearest_inside(support(k0 + k), Vec2(along[0].cop[k], along[1].cop[k]),
                                        gait.cop_edge_margin);
          along[0].cop[k] = p.x();
          along[1].cop[k] = p.y();
        }
        // the footprints follow the root, so the solved path's mean position along x cannot be
        // chased (the feet would move with it): the mean stays the current target's, and the
        // footprints move by the difference instead, to where the COP path needs them; along y
        // the mean stays put
        Vec3 target_mean = Vec3::Zero();
        for (int k = 0; k < per; ++k) target_mean += cm_target(k0 + k) / per;
        for (int axis = 0; axis < 2; ++axis) {
          std::vector<double> solved = solve_cart_table(along[axis]);
          double shift = target_mean[axis];
          for (int k = 0; k < per; ++k) shift -= solved[k] / per;
          for (double& x : solved) x += shift;
          if (axis == 0) print_shift += shift;
          cm_solved[axis] = solved;
        }
      }
      std::vector<Vec3> error(per);
      double lift_needed = -1e9;
      for (int k = 0; k < per; ++k) {
        const Pose& p = poses[k + 1];
        error[k] = cm_target(k0 + k) - whole_body_com(sk, global[k + 1]);
        for (int i = 0; i < 2; ++i) {
          const double ph = leg_phase(i, k0 + k);
          if (ph < mid_swing_from || ph > mid_swing_to) continue;
          const double deficit = gait.swing_clearance - lowest_corner(sk, p, legs[i].foot);
          lift_needed = std::max(lift_needed, deficit / lift_window(ph));
        }
      }
      const Harmonics update = fit_harmonics(error, gait.cm_root_harmonics);
      for (size_t j = 0; j < update.size(); ++j) {
        correction[j][0] += update[j][0];
        correction[j][1] += update[j][1];
      }
      if (gait.swing_clearance > 0 && lift_needed > -1e9)
        swing_lift = std::max(0.0, swing_lift + lift_needed);
    }
  }

  Motion m;
  m.fps = gait.fps;
  const int n = gait.cycles * per + 1;
  for (int k = 0; k < n; ++k) m.frames.push_back(frame_at(k));
  return m;
}

GaitDef plausible_gait() {
  GaitDef g;
  g.root_path = GaitDef::RootPath::kCentreOfMass;
  g.swing_clearance = 0.03;  // m: 2.5 cm in mid-swing (issue 16) with a few mm to spare
  g.cm_stride_scale = 1.03;  // 1.19 -> 1.23 m/s at the same cadence (docs/design.md §4: 1.2-1.4)
  g.cm_height_margin = 0.005;
  g.cm_from_cop = true;  // the CM path keeps the COP under the feet
  // the centre of pressure keeps 1 cm inside the support's edges (the solve models the segments
  // as point masses; reference_dynamics has their inertia)
  g.cop_edge_margin = 0.01;
  // the swing leg leaves toe-off over 13 % of the cycle rather than 12 %: a shorter fade jerks
  // the leg, and its angular-momentum rate throws the COP off the feet (longer ones bend the
  // swing knee past the norms' ~65 degrees)
  g.lift_fade = 0.13;
  return g;
}

}  // namespace kw

#include "motion/ground_feet.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

#include "character/character.h"
#include "kinematics/foot_geometry.h"
#include "kinematics/forward_kinematics.h"
#include "motion/foot_contact.h"

namespace kw {
namespace {

constexpr int kFeet[2] = {kFootL, kFootR};
constexpr double kFlatM = 0.01;    // heel and toe corners within this: the sole is flat
constexpr double kStillMps = 0.3;  // and the ankle slower than this: the foot stands
constexpr double kWindowS = 0.3;   // the floor is followed over +- this (about a step)
// a person's minimum toe clearance in mid-swing, m (Winter 1992, "Foot trajectory in human
// gait": 1.29 ± 0.45 cm); the box's toe end, turned about the ankle, stands in for the toes
constexpr double kMinToeClearance = 0.013;

// The floor's height at each frame: the median sole height of the feet that stand flat and still
// within the window, averaged over the window so the correction is smooth. Where no foot stands
// flat in a window (a clip of running on the toes), the 10th percentile of the lowest sole point
// there, which a few frames of capture noise below the floor do not move.
std::vector<double> floor_heights(const Skeleton& skeleton, const Motion& m) {
  const int n = m.size();
  std::vector<GlobalPose> g(n);
  for (int f = 0; f < n; ++f) g[f] = forward_kinematics(skeleton, m.frames[f]);
  std::vector<std::vector<double>> standing(n);  // sole heights of the feet standing in frame f
  std::vector<double> lowest(n);
  for (int f = 0; f < n; ++f) {
    lowest[f] = lowest_foot_point(skeleton, g[f]);
    for (int foot : kFeet) {
      const SoleHeights s = sole_heights(skeleton, g[f], foot);
      const int a = std::max(0, f - 1), b = std::min(n - 1, f + 1);
      const double speed =
          b > a ? (g[b].positions[foot] - g[a].positions[foot]).norm() * m.fps / (b - a) : 0.0;
      if (std::abs(s.heel - s.toe) <= kFlatM && speed <= kStillMps)
        standing[f].push_back(0.5 * (s.heel + s.toe));
    }
  }
  const int half = std::max(1, static_cast<int>(std::lround(kWindowS * m.fps)));
  const auto window = [&](int f) {
    return std::pair(std::max(0, f - half), std::min(n - 1, f + half));
  };
  std::vector<double> local(n);
  for (int f = 0; f < n; ++f) {
    const auto [a, b] = window(f);
    std::vector<double> w;
    for (int k = a; k <= b; ++k) w.insert(w.end(), standing[k].begin(), standing[k].end());
    if (w.empty()) {
      w.assign(lowest.begin() + a, lowest.begin() + b + 1);
      std::nth_element(w.begin(), w.begin() + w.size() / 10, w.end());
      local[f] = w[w.size() / 10];
    } else {
      std::nth_element(w.begin(), w.begin() + w.size() / 2, w.end());
      local[f] = w[w.size() / 2];
    }
  }
  std::vector<double> smooth(n);
  for (int f = 0; f < n; ++f) {
    const auto [a, b] = window(f);
    double sum = 0.0;
    for (int k = a; k <= b; ++k) sum += local[k];
    smooth[f] = sum / (b - a + 1);
  }
  return smooth;
}

// Turns the foot about its lateral axis through the ankle (toe up if the toe end is below
// `clearance` above the floor, heel up if the heel is) until that end is at it, or the sole is
// flat if the whole foot is below it (then the leg is too long there, which no turn of the foot
// mends).
void lift_sole(const Skeleton& skeleton, Pose& pose, int foot, double clearance) {
  GlobalPose g = forward_kinematics(skeleton, pose);
  const SoleHeights s0 = sole_heights(skeleton, g, foot);
  if (s0.lowest() >= clearance) return;
  const bool toe = s0.toe < s0.heel;
  const Quat global = g.orientations[foot];
  const Vec3 lateral = global * Vec3::UnitY();
  // the foot turns about its ankle, its frame's origin: only its orientation changes
  const auto turned = [&](double angle) {  // angle > 0 lifts the lower end
    return Quat(Eigen::AngleAxisd(toe ? -angle : angle, lateral)) * global;
  };
  // bisection: turning it up to a quarter turn, the lower end rises and the other sinks
  double lo = 0.0, hi = kPi / 2;
  for (int i = 0; i < 30; ++i) {
    const double mid = 0.5 * (lo + hi);
    g.orientations[foot] = turned(mid);
    const SoleHeights s = sole_heights(skeleton, g, foot);
    const double lower = toe ? s.toe : s.heel, other = toe ? s.heel : s.toe;
    (lower < clearance && lower < other ? lo : hi) = mid;
  }
  const Quat parent = g.orientations[skeleton[foot].parent];
  pose.rotations[foot] = (parent.conjugate() * turned(hi)).normalized();
}

// Levels the foot about its long axis: the heel-to-toe axis keeps its direction (yaw and pitch),
// the lateral axis is made horizontal. The box has no subtalar joint, so a captured foot's
// inversion or eversion (CMU 02_01: ~20 degrees in stance, one or the other) would stand it on
// one edge, where its centre of pressure has no width and one corner cannot hold its yaw.
// `g` is the pose's forward kinematics; levelling one foot leaves the other's frames as they are.
void level_sole(const Skeleton& skeleton, const GlobalPose& g, Pose& pose, int foot) {
  const Quat global = g.orientations[foot];
  const Vec3 x = global * Vec3::UnitX();
  const Vec3 lateral = kUp.cross(x);
  if (lateral.norm() < 1e-6) return;  // the foot points straight up or down: no roll to take
  const Vec3 y = lateral.normalized();
  Mat3 r;
  r.col(0) = x.normalized();
  r.col(1) = y;
  r.col(2) = r.col(0).cross(y);
  const Quat parent = g.orientations[skeleton[foot].parent];
  pose.rotations[foot] = (parent.conjugate() * Quat(r)).normalized();
}

// The clearance each foot's sole keeps above the floor in each frame: 0 on the floor, and over
// the middle half of a swing between two contacts a bump of kMinToeClearance · (1 − cos 2πu) / 2,
// u from 0 to 1 over that half (the bump of the controller's mid-swing lift, docs/design.md §5):
// the foot passes mid-swing as high as a person's toe, and leaves the floor (the toe's push-off
// goes on after the ankle's lift-off) and lands as captured.
std::vector<std::array<double, 2>> swing_clearances(const Skeleton& skeleton, const Motion& m) {
  const FootContacts contacts = detect_foot_contacts(skeleton, m);
  std::vector<std::array<double, 2>> clearance(m.size(), {0.0, 0.0});
  for (int side = 0; side < 2; ++side) {
    for (const auto& [a, b] : swings_between_contacts(side == 0 ? contacts.left : contacts.right))
      for (int k = a; k < b; ++k) {
        const double u = 2.0 * (k - a + 0.5) / (b - a) - 0.5;  // 0 at a quarter, 1 at three
        if (u > 0.0 && u < 1.0)
          clearance[k][side] = kMinToeClearance * 0.5 * (1.0 - std::cos(2.0 * kPi * u));
      }
  }
  return clearance;
}

}  // namespace

void ground_feet(const Skeleton& skeleton, Motion& motion) {
  if (motion.frames.empty()) return;
  for (Pose& p : motion.frames) {
    const GlobalPose g = forward_kinematics(skeleton, p);
    for (int foot : kFeet) level_sole(skeleton, g, p, foot);
  }
  const std::vector<double> floor = floor_heights(skeleton, motion);
  for (int f = 0; f < motion.size(); ++f) motion.frames[f].root_position.z() -= floor[f];
  const auto clearance = swing_clearances(skeleton, motion);
  for (int f = 0; f < motion.size(); ++f)
    for (int side = 0; side < 2; ++side)
      lift_sole(skeleton, motion.frames[f], kFeet[side], clearance[f][side]);
}

}  // namespace kw

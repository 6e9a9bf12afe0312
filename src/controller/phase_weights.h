// Smooth weights over a step's phase t in [0, 1] (Lee, Kim & Lee 2010; docs/design.md §5).
#pragma once

#include <algorithm>
#include <cmath>

#include "core/conventions.h"

namespace kw {

// h(t) = 3t² − 2t³: feedback fades in over the step
inline double phase_h(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}
// σ(t) = (1 − cos 2πt) / 2: a bump peaking mid-swing
inline double phase_sigma(double t) {
  return 0.5 * (1.0 - std::cos(2.0 * kPi * std::clamp(t, 0.0, 1.0)));
}
// g(t) = h(t / 0.2) for t < 0.2, else 1: fast fade-in after touchdown
inline double phase_g(double t) {
  return t < 0.2 ? phase_h(t / 0.2) : 1.0;
}

// ax(u) = up × u: the axis that tilts "toward" a horizontal vector u
inline Vec3 tilt_axis(const Vec3& u) {
  return kUp.cross(u);
}
// Exp of a rotation vector
inline Quat exp_rotation(const Vec3& w) {
  const double a = w.norm();
  return a < 1e-12 ? Quat::Identity() : Quat(Eigen::AngleAxisd(a, w / a));
}

}  // namespace kw

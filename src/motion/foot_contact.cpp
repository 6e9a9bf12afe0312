#include "motion/foot_contact.h"

#include "character/character.h"
#include "kinematics/forward_kinematics.h"

namespace kw {

std::vector<std::array<Vec3, 2>> ankle_trajectories(const Skeleton& skeleton,
                                                    const Motion& motion) {
  std::vector<std::array<Vec3, 2>> ankles;
  ankles.reserve(motion.frames.size());
  for (const Pose& p : motion.frames) {
    const GlobalPose g = forward_kinematics(skeleton, p);
    ankles.push_back({g.positions[kFootL], g.positions[kFootR]});
  }
  return ankles;
}

FootContacts detect_foot_contacts(const Skeleton& skeleton, const Motion& motion,
                                  const FootContactOptions& options) {
  const auto ankles = ankle_trajectories(skeleton, motion);
  const double flat = flat_foot_ankle_height(skeleton);
  const int n = motion.size();
  FootContacts c;
  c.left.resize(n);
  c.right.resize(n);
  for (int f = 0; f < n; ++f) {
    // central differences inside, one-sided at the ends
    const int a = std::max(0, f - 1), b = std::min(n - 1, f + 1);
    const double dt = (b - a) / motion.fps;
    for (int side = 0; side < 2; ++side) {
      const double speed = dt > 0 ? (ankles[b][side] - ankles[a][side]).norm() / dt : 0.0;
      const double height = ankles[f][side].z() - flat;
      const bool contact = height < options.height_threshold && speed < options.speed_threshold;
      (side == 0 ? c.left : c.right)[f] = contact;
    }
  }
  return c;
}

std::vector<std::pair<int, int>> swings_between_contacts(const std::vector<bool>& down) {
  std::vector<std::pair<int, int>> swings;
  const int n = static_cast<int>(down.size());
  for (int f = 0; f < n;) {
    if (down[f]) {
      ++f;
      continue;
    }
    const int a = f;
    while (f < n && !down[f]) ++f;
    if (a > 0 && f < n) swings.emplace_back(a, f);
  }
  return swings;
}

}  // namespace kw

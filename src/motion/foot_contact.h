// Foot contact from kinematics (docs/design.md §4): a foot touches the ground while its ankle is
// less than height_threshold above its flat-foot height and moves slower than speed_threshold.
#pragma once

#include <array>
#include <vector>

#include "motion/motion.h"

namespace kw {

struct FootContactOptions {
  double height_threshold = 0.1;  // m above the flat-foot ankle height (h_ref)
  double speed_threshold = 0.4;   // m/s, ankle speed (v_ref)
};

struct FootContacts {
  std::vector<bool> left, right;  // per frame
};

FootContacts detect_foot_contacts(const Skeleton& skeleton, const Motion& motion,
                                  const FootContactOptions& options = {});

// World positions of both ankles per frame (left, right).
std::vector<std::array<Vec3, 2>> ankle_trajectories(const Skeleton& skeleton, const Motion& motion);

}  // namespace kw

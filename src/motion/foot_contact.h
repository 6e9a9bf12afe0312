// Foot contact from kinematics (docs/design.md §4): a foot touches the ground while its ankle is
// less than height_threshold above its flat-foot height and moves slower than speed_threshold.
#pragma once

#include <array>
#include <utility>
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

// A foot's swings between two contacts: the [start, end) runs of frames with the foot up that have
// a contact before and after (a swing the clip cuts at either end is left out: its phase is
// unknown).
std::vector<std::pair<int, int>> swings_between_contacts(const std::vector<bool>& down);

// World positions of both ankles per frame (left, right).
std::vector<std::array<Vec3, 2>> ankle_trajectories(const Skeleton& skeleton, const Motion& motion);

}  // namespace kw

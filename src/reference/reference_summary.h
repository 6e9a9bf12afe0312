// Measured figures of a reference walk, printed by `kinectwalker reference --json`.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "motion/motion.h"
#include "motion/steps.h"

namespace kw {

struct ReferenceSummary {
  int frames = 0;
  double fps = 0.0;
  double duration_s = 0.0;
  double speed_mps = 0.0;    // forward root speed over the swing steps
  double cadence_spm = 0.0;  // swing steps per minute
  std::vector<Step> steps;
  Eigen::Vector2d upper_body_com_offset_m = Eigen::Vector2d::Zero();  // mean (P_x, P_z) vs base
  double pelvis_offset_m = 0.0;              // mean vertical root offset vs base
  double foot_slide_m = 0.0;                 // worst horizontal ankle travel within one stance
  double knee_flexion_max_deg = 0.0;         // swing peak
  double knee_flexion_stance_max_deg = 0.0;  // loading-response peak (first 40 % of a stance)
  double swing_clearance_min_m = 0.0;        // lowest sole corner in mid-swing (swing_clearance)
};

// `base` is the unmodulated walk the offsets are measured against (none: offsets are zero).
ReferenceSummary summarize_reference(const Skeleton& skeleton, const Motion& motion,
                                     const Motion* base = nullptr);

nlohmann::json to_json(const ReferenceSummary& summary);

// The swing foot's clearance: the lowest point of its sole above the floor (z = 0) over the middle
// third of each swing (the interval between two contacts, motion/foot_contact.h, that the clip
// does not cut), the lowest over all swings; m. In a gait cycle that third is mid-swing (~73–87 %,
// Perry & Burnfield ch. 4), where the toes pass the floor closest. 0 if there is no whole swing.
double swing_clearance(const Skeleton& skeleton, const Motion& motion);

// Worst horizontal travel of an ankle during one of its contact intervals, m.
double worst_foot_slide(const Skeleton& skeleton, const Motion& motion);

}  // namespace kw

#include "reference/reference_summary.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "character/character.h"
#include "kinematics/foot_geometry.h"
#include "kinematics/forward_kinematics.h"
#include "kinematics/pose.h"
#include "motion/foot_contact.h"
#include "reference/modulated_reference.h"

namespace kw {

double worst_foot_slide(const Skeleton& skeleton, const Motion& motion) {
  // A foot slides when the part of its sole on the floor moves. Per frame of a contact interval,
  // the slide is the smallest horizontal motion among the sole's bottom corners that touch the
  // floor (within 5 mm of the lowest) in both frames: a foot rolling about its heel or toes keeps
  // that corner still and does not slide. Summed over the interval; the worst interval counts.
  const FootContacts contacts = detect_foot_contacts(skeleton, motion);
  double worst = 0.0;
  for (int side = 0; side < 2; ++side) {
    const int foot = side == 0 ? kFootL : kFootR;
    const std::vector<bool>& c = side == 0 ? contacts.left : contacts.right;
    double slide = 0.0;
    std::array<Vec3, 8> prev;
    prev.fill(Vec3::Zero());
    for (int f = 0; f < motion.size(); ++f) {
      const auto now = box_corners(skeleton, forward_kinematics(skeleton, motion.frames[f]), foot);
      if (c[f] && f > 0 && c[f - 1]) {
        // the sole's corners (the first four) within 5 mm of its lowest
        const auto grounded = [](const std::array<Vec3, 8>& q, int i) {
          double lowest = q[0].z();
          for (int k = 1; k < 4; ++k) lowest = std::min(lowest, q[k].z());
          return q[i].z() < lowest + 0.005;
        };
        double step = 1e9;
        for (int i = 0; i < 4; ++i)
          if (grounded(now, i) && grounded(prev, i))
            step = std::min(step, horizontal(now[i] - prev[i]).norm());
        slide += step < 1e9 ? step : 0.0;
        worst = std::max(worst, slide);
      } else {
        slide = 0.0;
      }
      prev = now;
    }
  }
  return worst;
}

double swing_clearance(const Skeleton& skeleton, const Motion& motion) {
  const FootContacts contacts = detect_foot_contacts(skeleton, motion);
  double lowest = 1e9;
  for (int side = 0; side < 2; ++side) {
    const int foot = side == 0 ? kFootL : kFootR;
    const std::vector<bool>& c = side == 0 ? contacts.left : contacts.right;
    for (int f = 1; f < motion.size(); ++f) {
      if (c[f] || !c[f - 1]) continue;  // f: the first frame of a swing
      int e = f;
      while (e < motion.size() && !c[e]) ++e;
      if (e == motion.size()) break;  // the clip ends in this swing
      const int length = e - f;
      for (int k = f + length / 3; k < e - length / 3; ++k)
        for (const Vec3& corner :
             box_corners(skeleton, forward_kinematics(skeleton, motion.frames[k]), foot))
          lowest = std::min(lowest, corner.z());
      f = e;
    }
  }
  return lowest < 1e9 ? lowest : 0.0;
}

ReferenceSummary summarize_reference(const Skeleton& skeleton, const Motion& motion,
                                     const Motion* base) {
  ReferenceSummary s;
  s.frames = motion.size();
  s.fps = motion.fps;
  s.duration_s = motion.duration();
  const FootContacts contacts = detect_foot_contacts(skeleton, motion);
  s.steps = segment_steps(contacts, motion.fps);

  // speed and cadence over the swing steps, leaving out a first and last step that the clip may
  // cut short
  std::vector<Step> swings;
  for (const Step& st : s.steps)
    if (st.type != StepType::kStop) swings.push_back(st);
  if (swings.size() >= 4) swings = std::vector<Step>(swings.begin() + 1, swings.end() - 1);
  if (!swings.empty()) {
    const int a = swings.front().start, b = std::min(swings.back().end, motion.size() - 1);
    const double t = (b - a) / motion.fps;
    if (t > 0) {
      s.speed_mps =
          horizontal(motion.frames[b].root_position - motion.frames[a].root_position).norm() / t;
      s.cadence_spm = 60.0 * swings.size() / t;
    }
  }

  // knee flexion: the peak over the clip (swing), and the loading peak in the first 40 % of each
  // stance that the clip does not cut
  for (int side = 0; side < 2; ++side) {
    const int shin = side == 0 ? kShinL : kShinR;
    const std::vector<bool>& c = side == 0 ? contacts.left : contacts.right;
    const auto knee = [&](int f) {
      return to_deg(hinge_angle(motion.frames[f].rotations[shin], skeleton[shin].hinge_axis));
    };
    for (int f = 0; f < motion.size(); ++f)
      s.knee_flexion_max_deg = std::max(s.knee_flexion_max_deg, knee(f));
    for (int f = 1; f < motion.size(); ++f) {
      if (!c[f] || c[f - 1]) continue;
      int e = f;
      while (e < motion.size() && c[e]) ++e;
      for (int k = f; k < f + (e - f) * 2 / 5; ++k)
        s.knee_flexion_stance_max_deg = std::max(s.knee_flexion_stance_max_deg, knee(k));
    }
  }

  if (base && base->size() == motion.size() && motion.size() > 0) {
    for (int f = 0; f < motion.size(); ++f) {
      s.upper_body_com_offset_m +=
          upper_body_com_offset(skeleton, motion.frames[f], base->frames[f]);
      s.pelvis_offset_m += motion.frames[f].root_position.z() - base->frames[f].root_position.z();
    }
    s.upper_body_com_offset_m /= motion.size();
    s.pelvis_offset_m /= motion.size();
  }
  s.foot_slide_m = worst_foot_slide(skeleton, motion);
  s.swing_clearance_min_m = swing_clearance(skeleton, motion);
  return s;
}

nlohmann::json to_json(const ReferenceSummary& s) {
  nlohmann::json steps = nlohmann::json::array();
  for (const Step& st : s.steps)
    steps.push_back({{"type", step_type_name(st.type)}, {"start", st.start}, {"end", st.end}});
  return {
      {"frames", s.frames},
      {"fps", s.fps},
      {"duration_s", s.duration_s},
      {"speed_mps", s.speed_mps},
      {"cadence_spm", s.cadence_spm},
      {"steps", steps},
      {"upper_body_com_offset_m", {s.upper_body_com_offset_m.x(), s.upper_body_com_offset_m.y()}},
      {"pelvis_offset_m", s.pelvis_offset_m},
      {"foot_slide_m", s.foot_slide_m},
      {"knee_flexion_max_deg", s.knee_flexion_max_deg},
      {"knee_flexion_stance_max_deg", s.knee_flexion_stance_max_deg},
      {"swing_clearance_min_m", s.swing_clearance_min_m}};
}

}  // namespace kw

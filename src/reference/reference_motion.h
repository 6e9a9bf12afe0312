// The reference motion the controller tracks (docs/design.md §4; Lee, Kim & Lee 2010): a walk cut
// into steps, made endless by cycling its steady steps. After the clip's own frames it repeats a
// complete pair of swing steps (a left and a right, the steady gait): of the clip's pairs the one
// whose last pose is nearest its first, the later one on a tie, each repetition attached by a
// horizontal translation only.
#pragma once

#include <vector>

#include "motion/motion.h"
#include "motion/steps.h"

namespace kw {

class ReferenceMotion {
 public:
  // Segments the motion (foot contacts, steps) and picks the cycle. Throws std::invalid_argument
  // if it has no complete left and right swing steps to cycle.
  ReferenceMotion(const Skeleton& skeleton, Motion motion);

  // The reference pose at frame k >= 0, for any k.
  Pose frame(int k) const;
  // The step that contains frame k, with frame numbers of the endless timeline.
  Step step_at(int k) const;
  // The steps of the endless timeline from its start up to (and including) the one containing k.
  std::vector<Step> steps_until(int k) const;

  const Motion& motion() const { return motion_; }
  const std::vector<Step>& clip_steps() const { return steps_; }
  double fps() const { return motion_.fps; }
  int cycle_start() const { return cycle_start_; }
  int cycle_length() const { return cycle_end_ - cycle_start_; }
  // horizontal root displacement of one cycle, m
  const Vec3& cycle_displacement() const { return cycle_shift_; }

  // The same walk reflected in its sagittal plane, left and right swapped (docs/design.md §4).
  ReferenceMotion mirrored(const Skeleton& skeleton) const;

 private:
  ReferenceMotion(Motion motion, std::vector<Step> steps);
  void choose_cycle();

  Motion motion_;
  std::vector<Step> steps_;
  int cycle_start_ = 0, cycle_end_ = 0;  // [start, end) frames of the clip that repeat
  int cycle_first_step_ = 0;             // index in steps_ of the cycle's first step
  Vec3 cycle_shift_ = Vec3::Zero();
};

}  // namespace kw

// Step segmentation of a walk (docs/design.md §4; Lee, Kim & Lee 2010 §3): the motion is cut into
// steps at the swing foot's lift-off. Double support shorter than min_double_support joins the
// following single-support step; a longer one is a STOP step.
#pragma once

#include <string>
#include <vector>

#include "motion/foot_contact.h"

namespace kw {

enum class StepType { kStop, kLeftSwing, kRightSwing };

const char* step_type_name(StepType type);  // "STOP", "LSWING", "RSWING"
StepType mirrored(StepType type);           // LSWING <-> RSWING

struct Step {
  StepType type = StepType::kStop;
  int start = 0;  // first frame
  int end = 0;    // one past the last frame: the next step's start
  // frames of the step before `start` that the clip does not hold: a clip that begins partway
  // through a swing (its first step shorter than the next of its kind) has its phase counted from
  // where that swing would have begun
  int lead_in = 0;
  int length() const { return end - start; }
  // phase in [0, 1] of frame k (beyond the end: 1)
  double phase(int k) const;
};

struct StepOptions {
  double min_double_support = 0.5;  // s; shorter double support merges into the next step
};

std::vector<Step> segment_steps(const FootContacts& contacts, double fps,
                                const StepOptions& options = {});

}  // namespace kw

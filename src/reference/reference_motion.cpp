#include "reference/reference_motion.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "kinematics/mirror.h"

namespace kw {

ReferenceMotion::ReferenceMotion(const Skeleton& skeleton, Motion motion)
    : ReferenceMotion(motion, segment_steps(detect_foot_contacts(skeleton, motion), motion.fps)) {}

ReferenceMotion::ReferenceMotion(Motion motion, std::vector<Step> steps)
    : motion_(std::move(motion)), steps_(std::move(steps)) {
  choose_cycle();
}

namespace {

// How far a cycle's last pose is from its first: the bodies' rotation angles summed, rad. The
// cycle's next repetition starts from its first pose, so this is the jump the wrap makes.
double wrap_gap(const Motion& motion, int start, int end) {
  const Pose& a = motion.frames[start];
  const Pose& b = motion.frames[end];
  double gap = 0.0;
  for (std::size_t j = 0; j < a.rotations.size(); ++j)
    gap += a.rotations[j].angularDistance(b.rotations[j]);
  return gap;
}

}  // namespace

void ReferenceMotion::choose_cycle() {
  // Of the pairs of consecutive swing steps, left and right, that are followed by another step (so
  // both are complete: the clip's last step may be cut short), the one whose wrap jumps least; the
  // later one where the gaps tie (a synthesised walk's cycles are equal). A captured walk is not
  // periodic: its last pair may end as the person slows or turns (docs/design.md §4).
  constexpr double kTie = 1e-3;  // rad
  double best = std::numeric_limits<double>::infinity();
  for (int i = static_cast<int>(steps_.size()) - 3; i >= 0; --i) {
    const StepType a = steps_[i].type, b = steps_[i + 1].type;
    if (a == StepType::kStop || b == StepType::kStop || a == b) continue;
    const int start = steps_[i].start, end = steps_[i + 1].end;
    const double gap = wrap_gap(motion_, start, end);
    if (gap >= best - kTie) continue;
    best = gap;
    cycle_first_step_ = i;
    cycle_start_ = start;
    cycle_end_ = end;
  }
  if (!std::isfinite(best))
    throw std::invalid_argument(
        "reference motion needs at least two complete swing steps (left and right) to cycle; "
        "found " +
        std::to_string(steps_.size()) + " steps");
  cycle_shift_ = horizontal(motion_.frames[cycle_end_].root_position -
                            motion_.frames[cycle_start_].root_position);
}

Pose ReferenceMotion::frame(int k) const {
  if (k < cycle_end_) return motion_.frames[std::max(k, 0)];
  const int n = cycle_length();
  const int repeat = (k - cycle_start_) / n;
  Pose p = motion_.frames[cycle_start_ + (k - cycle_start_) % n];
  p.root_position += repeat * cycle_shift_;
  return p;
}

Step ReferenceMotion::step_at(int k) const {
  if (k < cycle_end_) {
    for (const Step& s : steps_)
      if (k < s.end) return s;
  }
  const int n = cycle_length();
  const int repeat = (k - cycle_start_) / n;
  const int offset = repeat * n;
  for (int i = cycle_first_step_; i < cycle_first_step_ + 2; ++i) {
    Step s = steps_[i];
    s.start += offset;
    s.end += offset;
    if (k < s.end) return s;
  }
  return steps_[cycle_first_step_ + 1];  // unreachable: the two steps cover the cycle
}

std::vector<Step> ReferenceMotion::steps_until(int k) const {
  std::vector<Step> out;
  for (int f = 0;;) {
    const Step s = step_at(f);
    out.push_back(s);
    if (k < s.end) return out;
    f = s.end;
  }
}

ReferenceMotion ReferenceMotion::mirrored(const Skeleton& skeleton) const {
  Motion m = motion_;
  for (Pose& p : m.frames) p = mirror_pose(skeleton, p);
  std::vector<Step> steps = steps_;
  for (Step& s : steps) s.type = kw::mirrored(s.type);
  return ReferenceMotion(std::move(m), std::move(steps));
}

}  // namespace kw

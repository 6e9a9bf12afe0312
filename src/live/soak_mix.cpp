#include "live/soak_mix.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace kw {

const char* soak_event_name(SoakEvent event) {
  switch (event) {
    case SoakEvent::kNone:
      return "none";
    case SoakEvent::kNanJoints:
      return "nan_joints";
    case SoakEvent::kTeleport:
      return "teleport";
    case SoakEvent::kGap:
      return "gap";
    case SoakEvent::kStall:
      return "stall";
    case SoakEvent::kGarbage:
      return "garbage";
    case SoakEvent::kFlood:
      return "flood";
    case SoakEvent::kControlReset:
      return "control_reset";
    case SoakEvent::kBlowUp:
      return "blow_up";
    case SoakEvent::kPush:
      return "push";
  }
  return "?";
}

SoakMix::SoakMix(std::vector<SoakPerformance> performances, SoakMixOptions options)
    : performances_(std::move(performances)), options_(options), random_(options.seed) {
  std::erase_if(performances_, [](const SoakPerformance& p) { return p.frames.empty(); });
  if (performances_.empty()) throw std::invalid_argument("SoakMix: no performance to play");
  start_segment();
}

void SoakMix::start_segment() {
  std::uniform_int_distribution<size_t> pick(0, performances_.size() - 1);
  std::uniform_real_distribution<double> length(options_.segment_min_s, options_.segment_max_s);
  std::bernoulli_distribution direct(options_.direct_share);
  current_ = pick(random_);
  frame_ = 0;
  left_ = std::lround(length(random_) * kPoseRateHz);
  direct_ = direct(random_);
  fresh_ = true;
  ++segments_;
}

SoakMix::Tick SoakMix::next() {
  if (left_ <= 0) start_segment();
  const SoakPerformance& p = performances_[current_];
  Tick t;
  t.frame = p.frames[frame_ % p.frames.size()];
  t.frame.time_s = ticks_ / kPoseRateHz;
  t.direct = direct_;
  t.new_segment = fresh_;
  fresh_ = false;
  ++frame_;
  ++ticks_;
  --left_;

  std::uniform_real_distribution<double> unit(0.0, 1.0);
  if (unit(random_) >= options_.event_probability) return t;
  // the events, roughly by how often a real session meets them
  static constexpr SoakEvent kEvents[] = {
      SoakEvent::kNanJoints, SoakEvent::kTeleport, SoakEvent::kTeleport,     SoakEvent::kGap,
      SoakEvent::kGap,       SoakEvent::kStall,    SoakEvent::kGarbage,      SoakEvent::kGarbage,
      SoakEvent::kGarbage,   SoakEvent::kFlood,    SoakEvent::kControlReset, SoakEvent::kBlowUp,
      SoakEvent::kPush};
  std::uniform_int_distribution<size_t> which(0, std::size(kEvents) - 1);
  t.event = kEvents[which(random_)];
  switch (t.event) {
    case SoakEvent::kNanJoints: {
      std::uniform_int_distribution<int> joint(0, kJointCount - 1);
      for (int i = 0; i < 5; ++i)
        t.frame.positions[joint(random_)].x() = std::numeric_limits<double>::quiet_NaN();
      break;
    }
    case SoakEvent::kTeleport: {
      std::uniform_int_distribution<int> joint(0, kJointCount - 1);
      for (int i = 0; i < 3; ++i) t.frame.positions[joint(random_)] += Vec3(2.0, -1.5, 3.0);
      break;
    }
    case SoakEvent::kGap:
      t.gap_frames = std::uniform_int_distribution<int>(3, 60)(random_);
      break;
    case SoakEvent::kStall:
      t.stall_s = std::uniform_real_distribution<double>(1.0, 4.0)(random_);
      break;
    default:
      break;
  }
  return t;
}

}  // namespace kw

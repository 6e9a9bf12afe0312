#include "input/frame_sanitizer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace kw {

namespace {

// times closer than this are the same time (a clock tick is 100 ns)
constexpr double kTimeEpsilon = 1e-9;  // s

// a frame between a and b (alpha 0 -> a, 1 -> b); a body seen in only one of them is not
// interpolated: the nearer frame is taken whole
PersonFrame interpolate(const PersonFrame& a, const PersonFrame& b, double alpha) {
  const PersonFrame& nearer = alpha < 0.5 ? a : b;
  if (!a.body_present || !b.body_present) return nearer;
  PersonFrame out = nearer;  // hand states from the nearer frame
  out.has_orientations = a.has_orientations && b.has_orientations;
  for (int j = 0; j < kJointCount; ++j) {
    out.positions[j] = a.positions[j] + alpha * (b.positions[j] - a.positions[j]);
    out.tracking[j] = std::min(a.tracking[j], b.tracking[j]);
    out.orientations[j] =
        out.has_orientations ? a.orientations[j].slerp(alpha, b.orientations[j]) : Quat::Identity();
  }
  return out;
}

}  // namespace

FrameSanitizerOptions default_frame_sanitizer_options() {
  return {};
}

FrameSanitizer::FrameSanitizer(const FrameSanitizerOptions& options) : options_(options) {
  if (!(options_.output_rate_hz > 0) || !(options_.max_distance_m > 0) ||
      !(options_.max_joint_speed_mps > 0) || !(options_.gap_factor >= 1) ||
      options_.rate_window < 1 || !(options_.max_gap_s > 0)) {
    throw std::invalid_argument("FrameSanitizer: rates, limits and the window must be positive");
  }
  reset();
}

void FrameSanitizer::reset() {
  stats_ = {};
  started_ = false;
  last_ = PersonFrame();
  grid_start_s_ = 0.0;
  next_grid_ = 0;
  intervals_.clear();
  held_.fill(Vec3::Zero());
  reference_.fill(Vec3::Zero());
  reference_time_s_.fill(0.0);
  has_reference_.fill(false);
}

void FrameSanitizer::clean_joints(PersonFrame& frame) {
  // values no joint can have: not tracked, held where it last was
  for (int j = 0; j < kJointCount; ++j) {
    Vec3& p = frame.positions[j];
    if (!p.allFinite()) {
      ++stats_.joints_not_finite;
      p = held_[j];
      frame.tracking[j] = TrackingState::kNotTracked;
    } else if (p.norm() > options_.max_distance_m) {
      ++stats_.joints_absurd;
      p = held_[j];
      frame.tracking[j] = TrackingState::kNotTracked;
    }
    if (!frame.orientations[j].coeffs().allFinite()) {
      ++stats_.orientations_not_finite;
      frame.orientations[j] = Quat::Identity();
    }
  }
  if (!frame.body_present) {
    frame.tracking.fill(TrackingState::kNotTracked);
  } else {
    // teleports: faster than a body moves since the joint was last accepted
    for (int j = 0; j < kJointCount; ++j) {
      if (frame.tracking[j] == TrackingState::kNotTracked) continue;
      Vec3& p = frame.positions[j];
      if (has_reference_[j]) {
        const double dt = frame.time_s - reference_time_s_[j];
        if ((p - reference_[j]).norm() > options_.max_joint_speed_mps * dt) {
          ++stats_.joints_teleported;
          p = reference_[j];
          frame.tracking[j] = TrackingState::kNotTracked;
          continue;
        }
      }
      reference_[j] = p;
      reference_time_s_[j] = frame.time_s;
      has_reference_[j] = true;
    }
  }
  // a frame without a body says nothing about where the joints are
  if (frame.body_present) held_ = frame.positions;
}

double FrameSanitizer::usual_interval(double fallback) const {
  if (intervals_.empty()) return fallback;
  std::vector<double> sorted(intervals_.begin(), intervals_.end());
  const auto middle = sorted.begin() + static_cast<long>(sorted.size() / 2);
  std::nth_element(sorted.begin(), middle, sorted.end());
  return *middle;
}

void FrameSanitizer::emit(const PersonFrame& frame, double time, bool missing,
                          std::vector<SanitizedFrame>& out) {
  SanitizedFrame s{frame, missing};
  s.frame.time_s = time;
  out.push_back(std::move(s));
  ++stats_.frames_out;
  if (missing) ++stats_.frames_missing;
}

int FrameSanitizer::push(const PersonFrame& input, std::vector<SanitizedFrame>& out) {
  ++stats_.frames_in;
  const size_t first_out = out.size();
  const double t = input.time_s;
  if (!std::isfinite(t)) {
    ++stats_.dropped_invalid_time;
    return 0;
  }
  if (started_) {
    if (std::abs(t - last_.time_s) <= kTimeEpsilon) {
      ++stats_.dropped_duplicate;
      return 0;
    }
    if (t < last_.time_s) {
      ++stats_.dropped_out_of_order;
      return 0;
    }
  }
  PersonFrame frame = input;
  clean_joints(frame);

  const double dt = t - last_.time_s;
  if (!started_ || dt > options_.max_gap_s) {
    // the output clock starts (again) at this frame
    if (started_) ++stats_.clock_restarts;
    started_ = true;
    grid_start_s_ = t;
    next_grid_ = 1;
    intervals_.clear();
    emit(frame, t, false, out);
    last_ = frame;
    return static_cast<int>(out.size() - first_out);
  }

  const bool gap = dt > options_.gap_factor * usual_interval(dt);
  if (gap) ++stats_.gaps;
  const double period = 1.0 / options_.output_rate_hz;
  while (true) {
    const double g = grid_start_s_ + static_cast<double>(next_grid_) * period;
    if (g > t + kTimeEpsilon) break;
    ++next_grid_;
    if (t - g <= kTimeEpsilon) {
      emit(frame, g, false, out);
    } else if (g - last_.time_s <= kTimeEpsilon) {
      emit(last_, g, false, out);
    } else if (gap) {
      // inside a gap only a frame near in time stands in; otherwise the caller reuses the pose
      if (g - last_.time_s <= 0.5 * period) {
        emit(last_, g, false, out);
      } else if (t - g <= 0.5 * period) {
        emit(frame, g, false, out);
      } else {
        emit(last_, g, true, out);
      }
    } else {
      ++stats_.frames_interpolated;
      emit(interpolate(last_, frame, (g - last_.time_s) / dt), g, false, out);
    }
  }
  intervals_.push_back(dt);
  if (static_cast<int>(intervals_.size()) > options_.rate_window) intervals_.pop_front();
  last_ = frame;
  return static_cast<int>(out.size() - first_out);
}

std::vector<SanitizedFrame> FrameSanitizer::push(const PersonFrame& frame) {
  std::vector<SanitizedFrame> out;
  push(frame, out);
  return out;
}

SanitizedPerformance sanitize_frames(const std::vector<PersonFrame>& frames,
                                     const FrameSanitizerOptions& options) {
  FrameSanitizer sanitizer(options);
  SanitizedPerformance result;
  result.frames.reserve(frames.size());
  for (const PersonFrame& frame : frames) sanitizer.push(frame, result.frames);
  result.stats = sanitizer.stats();
  return result;
}

}  // namespace kw

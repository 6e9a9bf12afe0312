#include "live/file_source.h"

#include <utility>

namespace kw {

FileSource::FileSource(const std::string& path, InputFormat format, bool loop)
    : FileSource(read_performance(path, format), loop) {}

FileSource::FileSource(Performance performance, bool loop)
    : performance_(std::move(performance)), loop_(loop) {
  SanitizedPerformance s = sanitize_frames(performance_.frames);
  frames_ = std::move(s.frames);
  stats_ = s.stats;
}

const PersonFrame* FileSource::next() {
  if (frames_.empty()) return nullptr;
  if (index_ >= frames_.size()) {
    if (!loop_) return nullptr;
    index_ = 0;
    ++loops_;
  }
  const SanitizedFrame& f = frames_[index_++];
  if (f.missing) return nullptr;
  // times run on across loops, so calibration and the sanitizer's clock see one stream
  current_ = f.frame;
  current_.time_s += loops_ * (duration_s() + 1.0 / kPoseRateHz);
  return &current_;
}

}  // namespace kw

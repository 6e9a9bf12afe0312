#include "live/file_source.h"

#include <stdexcept>
#include <utility>

#include "core/error.h"
#include "performer/performance_script.h"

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

std::unique_ptr<FileSource> open_performance_source(const Skeleton& skeleton,
                                                    const std::string& input, InputFormat format,
                                                    bool loop, const BvhImportOptions& bvh) {
  if (input.rfind(kRoutinePrefix, 0) != 0)
    return std::make_unique<FileSource>(read_performance(input, format, bvh), loop);
  const std::string name = input.substr(std::string(kRoutinePrefix).size());
  Performance p;
  try {
    p.frames = render_performance(skeleton, name);
  } catch (const std::invalid_argument& e) {
    throw InputError("--input", 0, e.what());
  }
  p.format = "routine";
  p.source = name;
  return std::make_unique<FileSource>(std::move(p), loop);
}

}  // namespace kw

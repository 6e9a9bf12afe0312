// A performance file as a 30 Hz input stream for the live loop: read by any reader, cleaned and
// resampled by the frame sanitizer, then handed out one frame per tick (a missing frame as none,
// so the loop reuses the previous pose). With `loop`, it starts over at the end.
#pragma once

#include <string>
#include <vector>

#include "input/frame_sanitizer.h"
#include "input/read_performance.h"

namespace kw {

class FileSource {
 public:
  FileSource(const std::string& path, InputFormat format, bool loop);
  // a performance already in memory (the project's scripted routines)
  FileSource(Performance performance, bool loop);

  // the frame for the next tick, or nullptr when it is missing (or the source has ended)
  const PersonFrame* next();
  bool ended() const { return !loop_ && index_ >= frames_.size(); }
  double duration_s() const { return frames_.size() / kPoseRateHz; }

  const Performance& performance() const { return performance_; }
  const FrameSanitizerStats& sanitizer_stats() const { return stats_; }
  // times the source started over
  int loops() const { return loops_; }

 private:
  Performance performance_;
  std::vector<SanitizedFrame> frames_;
  FrameSanitizerStats stats_;
  bool loop_;
  size_t index_ = 0;
  int loops_ = 0;
  PersonFrame current_;
};

}  // namespace kw

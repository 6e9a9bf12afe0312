// A performance file as a 30 Hz input stream for the live loop: read by any reader, cleaned and
// resampled by the frame sanitizer, then handed out one frame per tick (a missing frame as none,
// so the loop reuses the previous pose). With `loop`, it starts over at the end.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "bvh/bvh_import.h"
#include "character/skeleton.h"
#include "input/frame_sanitizer.h"
#include "input/read_performance.h"
#include "live/pose_source.h"

namespace kw {

// how the command line names one of the project's scripted routines as an input:
// "routine:NAME" (performer/performance_script.h)
inline constexpr const char* kRoutinePrefix = "routine:";

class FileSource : public PoseSource {
 public:
  FileSource(const std::string& path, InputFormat format, bool loop);
  // a performance already in memory (the project's scripted routines)
  FileSource(Performance performance, bool loop);

  // the frame for the next tick, or nullptr when it is missing (or the source has ended)
  const PersonFrame* next() override;
  bool ended() const override { return !loop_ && index_ >= frames_.size(); }
  // "FORMAT:SOURCE", e.g. "csv:data/performances/wave.csv"
  std::string name() const override { return performance_.format + ":" + performance_.source; }
  std::uint64_t rejected() const override {
    return stats_.dropped_duplicate + stats_.dropped_out_of_order;
  }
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

// A performance by its command-line name: a file (read as `format`, a BVH file as `bvh` says) or
// "routine:NAME", rendered for `skeleton`. Throws InputError for a bad file or an unknown routine.
std::unique_ptr<FileSource> open_performance_source(const Skeleton& skeleton,
                                                    const std::string& input, InputFormat format,
                                                    bool loop, const BvhImportOptions& bvh = {});

}  // namespace kw

// A performance: the person's body frames as one source delivered them (a file, a recording, a
// stream), before any cleaning. What every reader returns (read_performance.h picks the reader).
#pragma once

#include <string>
#include <vector>

#include "input/person_frame.h"

namespace kw {

struct Performance {
  std::vector<PersonFrame> frames;    // in source order (times as the source gave them)
  std::string format;                 // the reader's name: "kinect-csv", "keraal", "ntu", ...
  std::string source;                 // the file (or stream) read
  std::vector<std::string> warnings;  // what the reader tolerated and a user should hear about

  // seconds from the first frame to the last (0 for fewer than two frames)
  double duration_s() const {
    return frames.size() < 2 ? 0.0 : frames.back().time_s - frames.front().time_s;
  }
};

}  // namespace kw

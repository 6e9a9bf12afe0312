// Where the play loop's poses come from (docs/design.md §10): one 30 Hz frame per tick from a
// performance file, the WebSocket or the soak's noisy mix. A tick without a frame (none arrived,
// or the sanitizer found it missing) makes the loop reuse the previous pose.
#pragma once

#include <cstdint>
#include <string>

#include "input/person_frame.h"

namespace kw {

class PoseSource {
 public:
  virtual ~PoseSource() = default;

  // the frame for this tick, or nullptr when there is none; valid until the next call
  virtual const PersonFrame* next() = 0;
  // whether the source has nothing more (a file played to its end); never for live input
  virtual bool ended() const { return false; }
  // the input as the viewer names it (docs/protocol.md, "source"): "ws", "csv:wave.csv", ...
  virtual std::string name() const = 0;
  // input frames refused so far (duplicates, out of order), for the viewer's status line
  virtual std::uint64_t rejected() const { return 0; }
};

}  // namespace kw

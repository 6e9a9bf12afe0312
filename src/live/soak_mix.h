// The soak's input (issue 8, ./kw soak): a randomised, endless mix of performances — real
// recordings, the project's samples and synthetic routines — with bad input thrown in, one 30 Hz
// frame at a time. Deterministic for a seed. The soak command plays it through the live loop.
#pragma once

#include <random>
#include <string>
#include <vector>

#include "input/person_frame.h"

namespace kw {

// One performance of the mix, already at 30 Hz (body frames; times are replaced on the way).
struct SoakPerformance {
  std::string name;  // "file:<path>" or "synthetic:<routine>"
  std::vector<PersonFrame> frames;
};

// What happens at a tick besides the next frame.
enum class SoakEvent {
  kNone,
  kNanJoints,     // the frame's joints partly NaN (direct input: reaches the sanitizer)
  kTeleport,      // a few joints jump by metres for one frame
  kGap,           // frames left out (the loop reuses the previous pose)
  kStall,         // nothing for seconds, then what was held back all at once
  kGarbage,       // a malformed, binary or oversized WebSocket message
  kFlood,         // a second client floods, then vanishes mid-message
  kControlReset,  // the viewer's "reset" command
  kBlowUp,        // the simulation's velocities set to NaN (must be caught as a fall)
  kPush,          // a shove strong enough to fell the biped
};
const char* soak_event_name(SoakEvent event);

struct SoakMixOptions {
  unsigned seed = 1;
  double segment_min_s = 4.0;       // each performance plays this long at least,
  double segment_max_s = 20.0;      // and at most
  double event_probability = 0.02;  // per tick, that something besides the frame happens
  double direct_share = 0.3;        // segments fed in-process (NaN reaches the sanitizer) vs via ws
};

class SoakMix {
 public:
  SoakMix(std::vector<SoakPerformance> performances, SoakMixOptions options = {});

  struct Tick {
    PersonFrame frame;  // the next frame (its time is the mix's clock)
    SoakEvent event = SoakEvent::kNone;
    bool direct = false;       // this segment bypasses the WebSocket
    bool new_segment = false;  // the first frame of a segment
    double stall_s = 0.0;      // kStall: for how long
    int gap_frames = 0;        // kGap: how many
  };
  Tick next();

  const std::string& segment_name() const { return performances_[current_].name; }
  long segments() const { return segments_; }
  size_t performances() const { return performances_.size(); }

 private:
  void start_segment();

  std::vector<SoakPerformance> performances_;
  SoakMixOptions options_;
  std::mt19937 random_;
  size_t current_ = 0;
  size_t frame_ = 0;
  long left_ = 0;  // ticks left in this segment
  bool direct_ = false;
  bool fresh_ = false;
  long ticks_ = 0;
  long segments_ = 0;
};

}  // namespace kw

// ./kw soak (issue 8, docs/reliability.md): hours of noisy input through the play loop. A
// randomised mix of performances (the shared Kinect v2 recordings when present, the project's
// samples, synthetic routines) with bad input thrown in (soak_source.h) plays at 30 Hz with the
// pose WebSocket served and a client connected. The result counts frames, falls, resets, errors
// handled, memory (RSS) and the loop's step times; the soak fails when memory grew after the
// warm-up, the loop fell behind its pace, or the server stopped answering.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "character/skeleton.h"
#include "live/soak_mix.h"

namespace kw {

struct SoakOptions {
  double minutes = 2.0;  // of real time (of 30 Hz frames when not paced)
  unsigned seed = 1;     // seeds the mix of performances and faults
  bool paced = true;     // false: a quick check (the step times are then meaningless)
  // memory may grow by this much after the warm-up before the soak counts it as growth, kB
  // (allocator arenas and civetweb's per-connection threads wobble by a few hundred kB)
  long growth_tolerance_kb = 4096;
  bool progress = true;  // a line on stderr once a minute
};

struct SoakResult {
  nlohmann::json report;  // every count (docs/reliability.md); "ok" among them
  bool ok = false;
  std::string failure;  // why not ok
};

// Runs the soak. Throws InputError for bad options.
SoakResult run_soak(const SoakOptions& options);

// The performances of the mix: every readable file found (the base walk, the shared Kinect v2
// recordings), then the synthetic routines; the files that could not be read go to `skipped`.
std::vector<SoakPerformance> soak_performances(const Skeleton& skeleton,
                                               std::vector<std::string>* skipped);

}  // namespace kw

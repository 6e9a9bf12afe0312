// What a play did, as the JSON result line of `kw play` and `kw demo` (docs/live.md): the
// session's counts and errors, the input's repairs, the latency, the pace, the game's score and
// the viewer's share of the time.
#pragma once

#include <nlohmann/json.hpp>

#include "live/play_loop.h"

namespace kw {

// every field the loop knows (the command adds what it was asked: input, controller, seed)
nlohmann::json play_report_json(const PlayLoop& loop);

// the q-quantile (0..1) of `values`, the nearest sample; 0 for none
double percentile(std::vector<double> values, double q);

}  // namespace kw

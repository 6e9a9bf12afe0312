// KinectReader CSV (Microsoft's LabanotationSuite recorder, docs/design.md §10): one line per body
// frame, "timestamp, 25 x (x, y, z, state)," — the timestamp in 100 ns ticks, positions in Kinect
// v2 camera space (metres, y up), tracking state 0/1/2, joints in SDK order, a trailing comma.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "input/performance.h"

namespace kw {

inline constexpr double kKinectTicksPerSecond = 1e7;  // the SDK's RelativeTime unit is 100 ns

// Parses the text; times count from the first frame. A line whose joints are all untracked at
// the origin is a frame without a body (as format_kinect_csv writes one). Throws InputError
// naming source, line and field for anything malformed; never returns a partial performance.
Performance parse_kinect_csv(std::string_view text, const std::string& source);
Performance read_kinect_csv(const std::string& path);

// Writes frames in the same layout (ticks = round(time_s x 1e7); orientations and hand states
// are not part of the format). Throws std::invalid_argument for a frame the format cannot hold
// (a negative or non-finite time, a non-finite position).
std::string format_kinect_csv(const std::vector<PersonFrame>& frames);

}  // namespace kw

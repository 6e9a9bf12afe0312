// KERAAL text (Nguyen et al., IJCNN 2024; docs/design.md §10): one line per body frame of Kinect v2
// data, 25 x (x, y, z, qw, qx, qy, qz) separated by spaces, CRLF, no timestamps (30 Hz). The
// dataset's own readme says x, y, z, w; the data is w first (its unit quaternions have w in front).
#pragma once

#include <string>
#include <string_view>

#include "input/performance.h"

namespace kw {

inline constexpr double kKeraalRateHz = 30.0;

// Parses the text: frame i at i / 30 s; joints at the origin untracked, every other joint
// tracked (the format has no states); zero quaternions (leaf joints) become identity, others
// are normalised. Throws InputError naming source, line and field for anything malformed.
Performance parse_keraal(std::string_view text, const std::string& source);
Performance read_keraal(const std::string& path);

}  // namespace kw

// NTU RGB+D .skeleton files (Shahroudy et al., CVPR 2016; docs/design.md §10): Kinect v2 body
// frames of several people. The layout, one record per line (CRLF in the dataset):
//   frame count
//   per frame: body count (0 to 6)
//     per body: bodyID clippedEdges handLeftConfidence handLeftState handRightConfidence
//               handRightState isRestricted leanX leanY trackingState
//               joint count (25)
//               25 x: x y z depthX depthY colorX colorY orientW orientX orientY orientZ state
// Positions are Kinect v2 camera space (metres, y up); orientations w first; 30 Hz.
#pragma once

#include <string>
#include <string_view>

#include "input/performance.h"

namespace kw {

inline constexpr double kNtuRateHz = 30.0;
inline constexpr int kKinectMaxBodies = 6;  // the SDK's BODY_COUNT

// Parses the text and follows one person: the first body seen, by body ID, for as long as it is
// in view; when it is gone, the body nearest its last spine base (switches are reported in the
// warnings). A frame with no body has body_present false. Depth and colour pixel coordinates are
// checked to be numbers and dropped. Throws InputError naming source, line and field.
Performance parse_ntu_skeleton(std::string_view text, const std::string& source);
Performance read_ntu_skeleton(const std::string& path);

}  // namespace kw

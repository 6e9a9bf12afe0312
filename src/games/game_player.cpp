#include "games/game_player.h"

#include <algorithm>
#include <cmath>

#include "performer/performance_script.h"

namespace kw {

std::vector<PersonFrame> game_player_frames(const Skeleton& sk, GameKind game, double seconds) {
  const VirtualCamera camera;
  std::vector<PersonFrame> frames;
  const int n = static_cast<int>(std::lround(seconds * kPoseRateHz));
  for (int f = 0; f < n; ++f) {
    const double t = f / kPoseRateHz;
    // from standing into the game's stance over a second after calibration
    const double in = std::clamp(t - 1.5, 0.0, 1.0);
    const double w = in * in * (3.0 - 2.0 * in);
    PerformanceKey k;
    k.t = t;
    const bool playing = t >= 1.5;
    if (game == GameKind::kStones) {
      k.arm_forward_left = k.arm_forward_right = w * 30.0;
      k.elbow_left = k.elbow_right = w * 70.0;
      k.lean_left = playing ? w * 8.0 * std::sin(2.0 * kPi * 0.4 * (t - 1.5)) : 0.0;
    } else {
      k.arm_forward_left = k.arm_forward_right = w * 85.0;
      k.arm_raise_left = k.arm_raise_right = w * 10.0;
    }
    PersonFrame frame = kinect_frame(sk, performance_pose(sk, k), camera, t);
    frame.hand_left = frame.hand_right = HandState::kOpen;
    if (game == GameKind::kBoxes && t >= 2.5) {
      if (std::fmod(t - 2.5, 0.5) < 0.2) frame.hand_right = HandState::kClosed;
      if (std::fmod(t - 2.5, 0.7) < 0.2) frame.hand_left = HandState::kClosed;
    }
    frames.push_back(frame);
  }
  return frames;
}

}  // namespace kw

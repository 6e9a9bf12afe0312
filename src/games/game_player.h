// A scripted player for the games (tests, pictures, benchmarks): the character's own routine seen
// by the virtual Kinect (performance_script.h), with hand states.
//
// It stands still for 1.5 s (calibration), then
//   stones: holds both forearms forward (elbows bent ~70°, so the sticks point up and ahead)
//           and sways its trunk from side to side to block and dodge;
//   boxes:  points both arms forward and a little to each side and closes the right hand for
//           0.2 s every 0.5 s and the left hand every 0.7 s (Kinect "closed"; "open" otherwise).
// No sensor noise: the frames are exact.
#pragma once

#include <vector>

#include "games/game_model.h"
#include "input/person_frame.h"

namespace kw {

std::vector<PersonFrame> game_player_frames(const Skeleton& skeleton, GameKind game,
                                            double seconds);

}  // namespace kw

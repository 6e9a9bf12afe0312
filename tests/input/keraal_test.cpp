// KERAAL text: the real recordings (positions, w-first quaternions, 30 Hz) and their quirks.
#include "input/keraal.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "support/test_data.h"

namespace kw {
namespace {

const char* kCtk = "kinect2/keraal/G3-Kinect-CTK-P1T1-Unknown-C-0.txt";
const char* kRtk = "kinect2/keraal/G3-Kinect-RTK-P1T1-Unknown-C-0.txt";

TEST(Keraal, ReadsBothRecordings) {
  for (const auto& [file, frames] : {std::pair{kCtk, 197}, std::pair{kRtk, 193}}) {
    const std::string path = test::shared_data(file);
    KW_REQUIRE_FILE(path);
    SCOPED_TRACE(file);
    const Performance p = read_keraal(path);
    EXPECT_EQ(p.format, "keraal");
    ASSERT_EQ(static_cast<int>(p.frames.size()), frames);
    // no timestamps in the file: 30 Hz
    EXPECT_DOUBLE_EQ(p.frames[30].time_s, 1.0);
    EXPECT_DOUBLE_EQ(p.duration_s(), (frames - 1) / 30.0);
    for (const PersonFrame& f : p.frames) {
      EXPECT_TRUE(f.has_orientations);
      for (const Quat& q : f.orientations) EXPECT_NEAR(q.norm(), 1.0, 1e-12);
    }
  }
}

TEST(Keraal, ValuesMatchTheFileWithTheQuaternionWFirst) {
  const std::string path = test::shared_data(kCtk);
  KW_REQUIRE_FILE(path);
  const Performance p = read_keraal(path);
  const PersonFrame& f = p.frames.front();
  // line 1 begins: 0.314218 -0.552000 3.070075 -0.056832 0.036671 0.994682 -0.077671
  EXPECT_EQ(f.at(Joint::kSpineBase), Vec3(0.314218, -0.552, 3.070075));
  EXPECT_EQ(f.state(Joint::kSpineBase), TrackingState::kTracked);
  const Quat q = f.orientations[0];
  const double n = Quat(-0.056832, 0.036671, 0.994682, -0.077671).norm();
  EXPECT_NEAR(q.w(), -0.056832 / n, 1e-12);
  EXPECT_NEAR(q.x(), 0.036671 / n, 1e-12);
  EXPECT_NEAR(q.y(), 0.994682 / n, 1e-12);
  EXPECT_NEAR(q.z(), -0.077671 / n, 1e-12);
  // the spine base's y axis (along the spine, SDK convention) points up if w comes first; read
  // as x, y, z, w it would point elsewhere
  EXPECT_GT((q * Vec3::UnitY()).y(), 0.95);
  // leaf joints (head, feet, hand tips, thumbs) carry zero quaternions: identity
  for (Joint j : {Joint::kHead, Joint::kFootLeft, Joint::kFootRight, Joint::kHandTipLeft,
                  Joint::kThumbLeft, Joint::kHandTipRight, Joint::kThumbRight}) {
    EXPECT_EQ(f.orientations[static_cast<int>(j)].coeffs(), Quat::Identity().coeffs())
        << joint_name(j);
  }
  // the last line ends with ThumbRight 0.366832 -0.596287 2.639743 0 0 0 0
  EXPECT_EQ(p.frames.back().at(Joint::kThumbRight), Vec3(0.366832, -0.596287, 2.639743));
}

TEST(Keraal, AJointAtTheOriginIsNotTracked) {
  std::string line;
  for (int j = 0; j < kJointCount; ++j) {
    line += j == 5 ? "0 0 0 1 0 0 0 " : "0.1 0.2 2.5 1 0 0 0 ";
  }
  const Performance p = parse_keraal(line + "\r\n", "origin.txt");
  EXPECT_EQ(p.frames[0].state(Joint::kElbowLeft), TrackingState::kNotTracked);
  EXPECT_EQ(p.frames[0].state(Joint::kWristLeft), TrackingState::kTracked);
}

}  // namespace
}  // namespace kw

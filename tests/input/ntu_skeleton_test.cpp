// NTU RGB+D .skeleton on a synthetic fixture (no NTU file is available here):
// tests/data/input/ntu_two_bodies.skeleton was written from the public format for these tests,
// five frames: A; B then A; B; A then B; nobody. Body A: x from 0.3, z 2.5, hands open/closed;
// body B: x from -0.5, z 3.0, hands lasso/not tracked.
#include "input/ntu_skeleton.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "test_frames.h"

namespace kw {
namespace {

Performance read_fixture() {
  return read_ntu_skeleton(test::input_data("ntu_two_bodies.skeleton"));
}

bool is_body_a(const PersonFrame& f) {
  return std::abs(f.at(Joint::kSpineBase).z() - 2.5) < 1e-9;
}

TEST(NtuSkeleton, FollowsOneBodyAndSwitchesOnlyWhenItIsGone) {
  const Performance p = read_fixture();
  EXPECT_EQ(p.format, "ntu");
  ASSERT_EQ(p.frames.size(), 5u);
  // frame 1: A alone; frame 2: B listed first, but A is followed
  EXPECT_TRUE(is_body_a(p.frames[0]));
  EXPECT_TRUE(is_body_a(p.frames[1]));
  // frame 3: A gone, B taken; frame 4: A back, but B is kept
  EXPECT_FALSE(is_body_a(p.frames[2]));
  EXPECT_FALSE(is_body_a(p.frames[3]));
  EXPECT_EQ(p.frames[3].at(Joint::kSpineBase).z(), 3.0);
  // frame 5: nobody
  EXPECT_FALSE(p.frames[4].body_present);
  for (int f = 0; f < 4; ++f) EXPECT_TRUE(p.frames[f].body_present);
  ASSERT_EQ(p.warnings.size(), 1u);
  EXPECT_NE(p.warnings[0].find("1 times"), std::string::npos) << p.warnings[0];
}

TEST(NtuSkeleton, ValuesMatchTheFixture) {
  const Performance p = read_fixture();
  const PersonFrame& a = p.frames[1];  // body A in frame 2 (f = 1 in the generator)
  // joint j of A at (0.3 + 0.01 j + 0.001 f, 0.05 j - 0.6, 2.5 + 0.002 j), %.7g
  EXPECT_EQ(a.at(Joint::kElbowLeft), Vec3(0.351, -0.35, 2.51));
  EXPECT_NEAR(a.time_s, 1 / 30.0, 1e-15);
  EXPECT_EQ(a.hand_left, HandState::kOpen);
  EXPECT_EQ(a.hand_right, HandState::kClosed);
  EXPECT_EQ(a.state(Joint::kFootLeft), TrackingState::kInferred);
  EXPECT_EQ(a.state(Joint::kFootRight), TrackingState::kTracked);
  EXPECT_TRUE(a.has_orientations);
  // non-leaf joints: (0.7071068, 0, 0.7071068, 0) w first, normalised
  EXPECT_NEAR(a.orientations[1].w(), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(a.orientations[1].y(), std::sqrt(0.5), 1e-12);
  EXPECT_EQ(a.orientations[static_cast<int>(Joint::kHead)].coeffs(), Quat::Identity().coeffs());
  const PersonFrame& b = p.frames[2];
  EXPECT_EQ(b.hand_left, HandState::kLasso);
  EXPECT_EQ(b.hand_right, HandState::kNotTracked);
  EXPECT_EQ(b.state(Joint::kFootRight), TrackingState::kNotTracked);
  EXPECT_EQ(b.at(Joint::kSpineBase), Vec3(-0.498, -0.6, 3.0));
}

// a file of one frame with the given bodies (x of each spine base), ids as given
std::string frames_text(const std::vector<std::vector<std::pair<int, double>>>& frames) {
  std::string text = std::to_string(frames.size()) + "\n";
  for (const auto& bodies : frames) {
    text += std::to_string(bodies.size()) + "\n";
    for (const auto& [id, x] : bodies) {
      text += std::to_string(id) + " 0 0 0 0 0 0 0 0 2\n25\n";
      for (int j = 0; j < kJointCount; ++j) {
        text += std::to_string(x) + " 0 2.5 -inf 0 0 0 1 0 0 0 2\n";
      }
    }
  }
  return text;
}

TEST(NtuSkeleton, TheNearestBodyIsTakenWhenTheFollowedOneLeaves) {
  // body 1 at x 0; then bodies 2 (x 2) and 3 (x 0.2): body 3 is nearer where body 1 was
  const Performance p = parse_ntu_skeleton(
      frames_text({{{1, 0.0}}, {{2, 2.0}, {3, 0.2}}, {{2, 2.0}, {3, 0.25}}}), "nearest.skeleton");
  ASSERT_EQ(p.frames.size(), 3u);
  EXPECT_DOUBLE_EQ(p.frames[1].at(Joint::kSpineBase).x(), 0.2);
  EXPECT_DOUBLE_EQ(p.frames[2].at(Joint::kSpineBase).x(), 0.25);
}

TEST(NtuSkeleton, LinesAfterTheLastFrameAreReported) {
  const Performance p = parse_ntu_skeleton(frames_text({{{1, 0.0}}}) + "0\n0\n", "extra.skeleton");
  EXPECT_EQ(p.frames.size(), 1u);
  ASSERT_EQ(p.warnings.size(), 1u);
  EXPECT_NE(p.warnings[0].find("2 lines after the last of 1 frames"), std::string::npos);
}

TEST(NtuSkeleton, AFrameCountLargerThanTheFileIsATruncation) {
  try {
    parse_ntu_skeleton("900000\n0\n0\n", "short.skeleton");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(e.problem().find("file ends inside frame 3 of 900000"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace kw

// Tests for the named pushes (rollout/push.h): the schedule from the command line's text, with and
// without its first time, refused when out of range, and the force it puts at the chest.
#include "rollout/push.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace kw {
namespace {

TEST(Push, ThreeFieldsStartAtTwoSeconds) {
  const PushSchedule p = parse_push("100,0.2,4", kLeft);
  EXPECT_EQ(p.force_n, 100.0);
  EXPECT_EQ(p.duration_s, 0.2);
  EXPECT_EQ(p.every_s, 4.0);
  EXPECT_EQ(p.first_s, 2.0);
  EXPECT_FALSE(p.acting(1.99));
  EXPECT_TRUE(p.acting(2.1));
  EXPECT_FALSE(p.acting(2.3));
  EXPECT_TRUE(p.acting(6.1));
}

TEST(Push, AFourthFieldIsTheFirstPush) {
  const PushSchedule p = parse_push("200,0.2,100,3.2667", -kForward);
  EXPECT_EQ(p.first_s, 3.2667);
  EXPECT_FALSE(p.acting(3.26));
  EXPECT_TRUE(p.acting(3.3));
  EXPECT_TRUE(p.force_at(3.3).isApprox(Vec3(-200, 0, 0)));
  EXPECT_TRUE(p.force_at(3.5).isZero());
}

TEST(Push, OutOfRangeIsRefusedByName) {
  for (const char* bad : {"100,0.2", "100,0.2,4,-1", "100,0,4", "100,0.2,0.1", "1e6,0.2,4",
                          "100,0.2,4,1,2", "100,x,4"}) {
    try {
      parse_push(bad, kLeft);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--push"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace kw

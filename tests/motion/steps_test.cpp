#include "motion/steps.h"

#include <gtest/gtest.h>

namespace kw {
namespace {

// contacts from a string per foot: '1' down, '0' up
FootContacts contacts(const std::string& left, const std::string& right) {
  FootContacts c;
  for (char ch : left) c.left.push_back(ch == '1');
  for (char ch : right) c.right.push_back(ch == '1');
  return c;
}

TEST(Steps, ShortDoubleSupportJoinsTheNextStep) {
  // at 10 Hz, 2 frames of double support (0.2 s) < 0.5 s
  const auto steps = segment_steps(contacts("1111111100001111", "1100001111111111"), 10.0);
  ASSERT_EQ(steps.size(), 3u);
  EXPECT_EQ(steps[0].type, StepType::kRightSwing);
  EXPECT_EQ(steps[0].start, 0);
  EXPECT_EQ(steps[0].end, 6);
  EXPECT_EQ(steps[1].type, StepType::kLeftSwing);
  EXPECT_EQ(steps[1].start, 6);
  EXPECT_EQ(steps[1].end, 12);
  EXPECT_EQ(steps[2].type, StepType::kStop);  // trailing double support, nothing follows
}

TEST(Steps, LongDoubleSupportIsAStop) {
  const auto steps = segment_steps(contacts("111111110000", "111111111111"), 10.0);
  ASSERT_EQ(steps.size(), 2u);
  EXPECT_EQ(steps[0].type, StepType::kStop);
  EXPECT_EQ(steps[0].end, 8);
  EXPECT_EQ(steps[1].type, StepType::kLeftSwing);
}

TEST(Steps, FlightFramesKeepTheSwing) {
  const auto steps = segment_steps(contacts("111100", "100000"), 30.0);
  ASSERT_EQ(steps.back().type, StepType::kRightSwing);
  EXPECT_EQ(steps.back().end, 6);
}

TEST(Steps, AClipThatStartsAsAFootLandsCountsThatSwingsPhaseFromBeforeIt) {
  // 10 Hz: the left foot lands at frame 2 (the clip began late in its swing), then the right
  // swings 6 frames and the left 6
  const auto steps = segment_steps(contacts("0011111100000011", "1110000011111111"), 10.0);
  ASSERT_GE(steps.size(), 3u);
  EXPECT_EQ(steps[0].type, StepType::kLeftSwing);
  EXPECT_EQ(steps[0].length(), 2);
  EXPECT_EQ(steps[2].type, StepType::kLeftSwing);
  EXPECT_EQ(steps[2].length(), 6);
  EXPECT_EQ(steps[0].lead_in, 4);  // the rest of a 6-frame swing
  EXPECT_DOUBLE_EQ(steps[0].phase(0), 4.0 / 6.0);
  EXPECT_DOUBLE_EQ(steps[0].phase(1), 5.0 / 6.0);
  // full steps keep their own phase
  EXPECT_EQ(steps[1].lead_in, 0);
  EXPECT_DOUBLE_EQ(steps[1].phase(steps[1].start), 0.0);
  EXPECT_DOUBLE_EQ(steps[1].phase(steps[1].start + 3), 0.5);
  EXPECT_DOUBLE_EQ(steps[1].phase(steps[1].end + 2), 1.0);  // extended past its end
}

TEST(Steps, AFirstStepAsLongAsTheNextIsWhole) {
  const auto steps = segment_steps(contacts("11111100000011111111", "00000011111100000011"), 10.0);
  ASSERT_GE(steps.size(), 3u);
  EXPECT_EQ(steps[0].length(), steps[2].length());
  EXPECT_EQ(steps[0].lead_in, 0);
  EXPECT_DOUBLE_EQ(steps[0].phase(0), 0.0);
}

TEST(Steps, NamesAndMirror) {
  EXPECT_STREQ(step_type_name(StepType::kLeftSwing), "LSWING");
  EXPECT_EQ(mirrored(StepType::kLeftSwing), StepType::kRightSwing);
  EXPECT_EQ(mirrored(StepType::kStop), StepType::kStop);
}

}  // namespace
}  // namespace kw

// Tests for the end the line-per-frame readers share (input/performance_builder.h): frames in
// order, times going back counted in one warning, no frames refused.
#include "input/performance_builder.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"

namespace kw::input_detail {
namespace {

using ::testing::HasSubstr;

PersonFrame frame_at(double t) {
  PersonFrame f;
  f.time_s = t;
  return f;
}

TEST(PerformanceBuilder, KeepsFramesInOrderAndWarnsOfTimesGoingBack) {
  const std::string source = "p.csv";
  PerformanceBuilder b("kinect-csv", source);
  for (double t : {0.0, 0.5, 0.5, 0.25, 1.0}) b.add(frame_at(t));
  EXPECT_EQ(b.size(), 5);
  const Performance p = std::move(b).finish("text", "timestamp");
  EXPECT_EQ(p.format, "kinect-csv");
  EXPECT_EQ(p.source, "p.csv");
  ASSERT_EQ(p.frames.size(), 5u);
  EXPECT_EQ(p.frames[3].time_s, 0.25);
  EXPECT_EQ(p.warnings,
            (std::vector<std::string>{"2 frames with a timestamp not after the previous one"}));
}

TEST(PerformanceBuilder, RefusesAFileWithoutFrames) {
  const std::string source = "p.csv";
  try {
    PerformanceBuilder("rec", source).finish("");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "p.csv");
    EXPECT_THAT(e.what(), HasSubstr("empty file"));
  }
  EXPECT_THROW(PerformanceBuilder("rec", source).finish("# only a comment\n"), InputError);
  const Performance one = [&] {
    PerformanceBuilder b("rec", source);
    b.add(frame_at(0.0));
    return std::move(b).finish("x");
  }();
  EXPECT_TRUE(one.warnings.empty());
}

}  // namespace
}  // namespace kw::input_detail

// Converting between formats: kinect-csv -> rec -> read gives the same frames; rec -> kinect-csv
// keeps what a KinectReader line can hold.
#include "input/convert.h"

#include <gtest/gtest.h>

#include <filesystem>

#include <unistd.h>

#include "core/error.h"
#include "input/kinect_csv.h"
#include "input/recording.h"
#include "support/test_data.h"
#include "test_frames.h"

namespace kw {
namespace {

namespace fs = std::filesystem;

// a scratch file removed at the end of the test
class ScratchFile {
 public:
  explicit ScratchFile(const std::string& name)
      : path_((fs::temp_directory_path() /
               ("kw_convert_test_" + std::to_string(::getpid()) + "_" + name))
                  .string()) {}
  ~ScratchFile() { fs::remove(path_); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

void expect_same_frames(const Performance& a, const Performance& b) {
  ASSERT_EQ(a.frames.size(), b.frames.size());
  for (size_t f = 0; f < a.frames.size(); ++f) EXPECT_TRUE(a.frames[f] == b.frames[f]) << f;
}

TEST(Convert, FormatNames) {
  EXPECT_EQ(parse_output_format("rec"), OutputFormat::kRecording);
  EXPECT_EQ(parse_output_format("kinect-csv"), OutputFormat::kKinectCsv);
  EXPECT_EQ(parse_output_format("auto"), OutputFormat::kAuto);
  EXPECT_THROW(parse_output_format("bvh"), InputError);
  EXPECT_EQ(output_format_for_path("a/b.CSV"), OutputFormat::kKinectCsv);
  EXPECT_EQ(output_format_for_path("a/b.rec"), OutputFormat::kRecording);
  EXPECT_EQ(output_format_for_path("a/b"), OutputFormat::kRecording);
}

TEST(Convert, KinectCsvToRecordingAndBackGivesTheSameFrames) {
  const std::vector<std::string> inputs = {
      test::input_data("kinect_small.csv"),
      test::shared_data("kinect2/labanotation/Ges01_wavehand.csv"),
      test::shared_data("kinect2/labanotation/joints.csv")};
  for (const std::string& in : inputs) {
    if (!test::exists(in)) continue;  // the shared samples may be absent; the fixture is not
    SCOPED_TRACE(in);
    ScratchFile rec("a.rec"), csv("b.csv");
    const ConvertResult to_rec = convert_performance(in, rec.path());
    EXPECT_EQ(to_rec.output_format, OutputFormat::kRecording);
    EXPECT_TRUE(to_rec.dropped.empty());
    const Performance original = read_kinect_csv(in);
    const Performance recorded = read_performance(rec.path());
    EXPECT_EQ(recorded.format, "rec");
    expect_same_frames(original, recorded);
    // and back to a KinectReader file: the same frames again
    const ConvertResult to_csv = convert_performance(rec.path(), csv.path());
    EXPECT_EQ(to_csv.output_format, OutputFormat::kKinectCsv);
    expect_same_frames(original, read_performance(csv.path()));
  }
}

TEST(Convert, KeraalToKinectCsvDropsOrientations) {
  const std::string in = test::shared_data("kinect2/keraal/G3-Kinect-CTK-P1T1-Unknown-C-0.txt");
  KW_REQUIRE_FILE(in);
  ScratchFile csv("c.csv");
  const ConvertResult r = convert_performance(in, csv.path(), InputFormat::kKeraal);
  EXPECT_EQ(r.input.frames.size(), 197u);
  ASSERT_EQ(r.dropped.size(), 1u);
  EXPECT_EQ(r.dropped[0], "orientations");
  const Performance back = read_performance(csv.path());
  ASSERT_EQ(back.frames.size(), 197u);
  // 30 Hz on 100 ns ticks: times within a tick, positions exact
  for (size_t f = 0; f < back.frames.size(); ++f) {
    EXPECT_NEAR(back.frames[f].time_s, r.input.frames[f].time_s, 1e-7);
    EXPECT_EQ(back.frames[f].positions, r.input.frames[f].positions);
    EXPECT_EQ(back.frames[f].tracking, r.input.frames[f].tracking);
  }
}

TEST(Convert, NtuToRecordingKeepsEverything) {
  ScratchFile rec("d.rec");
  const ConvertResult r =
      convert_performance(test::input_data("ntu_two_bodies.skeleton"), rec.path());
  expect_same_frames(r.input, read_recording(rec.path()));
}

TEST(Convert, AnUnwritableOutputIsAnInputError) {
  EXPECT_THROW(convert_performance(test::input_data("kinect_small.csv"), "/nonexistent/dir/x.rec"),
               InputError);
}

}  // namespace
}  // namespace kw

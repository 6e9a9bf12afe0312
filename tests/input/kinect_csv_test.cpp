// KinectReader CSV: the real LabanotationSuite recordings, the small fixture, and writing.
#include "input/kinect_csv.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "support/test_data.h"
#include "test_frames.h"

namespace kw {
namespace {

struct CsvSample {
  const char* file;
  int frames;
  double duration_s;  // (last ticks - first ticks) / 1e7
};

TEST(KinectCsv, ReadsEveryLabanotationRecording) {
  const CsvSample samples[] = {
      {"Ges01_wavehand.csv", 154, 5.1669343},  {"Ges02_balancinghands.csv", 161, 5.3999273},
      {"Ges03_drawlines.csv", 213, 7.2339845}, {"Ges04_comehere.csv", 172, 5.865859},
      {"joints.csv", 371, 12.4000088},
  };
  for (const CsvSample& s : samples) {
    const std::string path = test::shared_data(std::string("kinect2/labanotation/") + s.file);
    KW_REQUIRE_FILE(path);
    SCOPED_TRACE(s.file);
    const Performance p = read_kinect_csv(path);
    EXPECT_EQ(p.format, "kinect-csv");
    EXPECT_EQ(p.source, path);
    ASSERT_EQ(static_cast<int>(p.frames.size()), s.frames);
    EXPECT_EQ(p.frames.front().time_s, 0.0);
    EXPECT_NEAR(p.duration_s(), s.duration_s, 1e-9);
    EXPECT_TRUE(p.warnings.empty());  // the samples' timestamps all increase
    for (const PersonFrame& f : p.frames) {
      EXPECT_TRUE(f.body_present);
      EXPECT_FALSE(f.has_orientations);
    }
  }
}

TEST(KinectCsv, ValuesMatchTheFile) {
  const std::string path = test::shared_data("kinect2/labanotation/Ges01_wavehand.csv");
  KW_REQUIRE_FILE(path);
  const Performance p = read_kinect_csv(path);
  // line 1: 89810293609,0.0111604,-0.367822,2.69467,2,0.000256572,-0.0594427,2.68357,2,...
  const PersonFrame& first = p.frames.front();
  EXPECT_EQ(first.at(Joint::kSpineBase), Vec3(0.0111604, -0.367822, 2.69467));
  EXPECT_EQ(first.at(Joint::kSpineMid), Vec3(0.000256572, -0.0594427, 2.68357));
  EXPECT_EQ(first.state(Joint::kSpineBase), TrackingState::kTracked);
  // the last line's HandRight: 0.208536,-0.367531,2.60785,2
  EXPECT_EQ(p.frames.back().at(Joint::kHandRight), Vec3(0.208536, -0.367531, 2.60785));
  // the person stands ~2.7 m away, facing the sensor (their left at -x)
  EXPECT_NEAR(first.at(Joint::kSpineBase).z(), 2.7, 0.1);
  EXPECT_LT(first.at(Joint::kShoulderLeft).x(), first.at(Joint::kShoulderRight).x());
}

TEST(KinectCsv, TrackingStatesMatchTheFile) {
  const std::string path = test::shared_data("kinect2/labanotation/joints.csv");
  KW_REQUIRE_FILE(path);
  const Performance p = read_kinect_csv(path);
  // counted with awk over the file's state columns: 6324 tracked, 2951 inferred, none untracked
  int tracked = 0, inferred = 0, not_tracked = 0;
  for (const PersonFrame& f : p.frames) {
    for (TrackingState s : f.tracking) {
      tracked += s == TrackingState::kTracked;
      inferred += s == TrackingState::kInferred;
      not_tracked += s == TrackingState::kNotTracked;
    }
  }
  EXPECT_EQ(tracked, 6324);
  EXPECT_EQ(inferred, 2951);
  EXPECT_EQ(not_tracked, 0);
  // line 11 (ticks 31870714675): AnkleLeft -0.159603,-0.613883,1.06343,1
  EXPECT_EQ(p.frames[10].at(Joint::kAnkleLeft), Vec3(-0.159603, -0.613883, 1.06343));
  EXPECT_EQ(p.frames[10].state(Joint::kAnkleLeft), TrackingState::kInferred);
  EXPECT_DOUBLE_EQ(p.frames[10].time_s, (31870714675.0 - 31867373716.0) / 1e7);
}

TEST(KinectCsv, SmallFixtureTimesAndStates) {
  const Performance p = read_kinect_csv(test::input_data("kinect_small.csv"));
  ASSERT_EQ(p.frames.size(), 4u);
  // ticks 1000000000, 1000333333, 1000666667, 1001333333 (a dropped frame before the last)
  EXPECT_EQ(p.frames[1].time_s, 333333 / 1e7);
  EXPECT_EQ(p.frames[2].time_s, 666667 / 1e7);
  EXPECT_EQ(p.frames[3].time_s, 1333333 / 1e7);
  EXPECT_EQ(p.frames[0].state(Joint::kFootLeft), TrackingState::kInferred);
  EXPECT_EQ(p.frames[1].state(Joint::kHandTipLeft), TrackingState::kNotTracked);
  EXPECT_EQ(p.frames[2].state(Joint::kHandTipLeft), TrackingState::kTracked);
  EXPECT_EQ(p.frames[3].at(Joint::kSpineBase), Vec3(-0.117, -0.6, 2.5));
}

TEST(KinectCsv, WriteThenReadIsExact) {
  std::vector<PersonFrame> frames;
  for (int f = 0; f < 5; ++f) {
    // times on the format's 100 ns ticks
    PersonFrame frame = test::standing_frame(f * 333333 / 1e7, Vec3(0.1 * f, 1.0 / 3.0, -0.0));
    frame.tracking[f] = TrackingState::kInferred;
    frame.tracking[20 - f] = TrackingState::kNotTracked;
    frames.push_back(frame);
  }
  const Performance back = parse_kinect_csv(format_kinect_csv(frames), "written.csv");
  ASSERT_EQ(back.frames.size(), frames.size());
  for (size_t f = 0; f < frames.size(); ++f) {
    SCOPED_TRACE(f);
    EXPECT_TRUE(back.frames[f] == frames[f]);
  }
}

TEST(KinectCsv, AFrameWithoutABodyIsWrittenAsUntrackedZerosAndReadBackAbsent) {
  std::vector<PersonFrame> frames = {test::standing_frame(0.0), test::standing_frame(0.1)};
  frames[1].body_present = false;
  const Performance back = parse_kinect_csv(format_kinect_csv(frames), "absent.csv");
  EXPECT_TRUE(back.frames[0].body_present);
  EXPECT_FALSE(back.frames[1].body_present);
  EXPECT_EQ(back.frames[1].at(Joint::kHead), Vec3::Zero());
}

TEST(KinectCsv, TimestampsThatDoNotAdvanceAreReportedNotDropped) {
  const std::string line = format_kinect_csv({test::standing_frame(0.0)});
  const Performance p = parse_kinect_csv(line + line + line, "repeated.csv");
  EXPECT_EQ(p.frames.size(), 3u);
  ASSERT_EQ(p.warnings.size(), 1u);
  EXPECT_NE(p.warnings[0].find("2 frames"), std::string::npos) << p.warnings[0];
}

TEST(KinectCsv, WriterRefusesWhatTheFormatCannotHold) {
  PersonFrame bad = test::standing_frame(-1.0);
  EXPECT_THROW(format_kinect_csv({bad}), std::invalid_argument);
  bad = test::standing_frame(0.0);
  bad.positions[4].x() = std::nan("");
  EXPECT_THROW(format_kinect_csv({bad}), std::invalid_argument);
}

TEST(KinectCsv, CrlfAndBlankLinesAreFine) {
  std::string text = format_kinect_csv({test::standing_frame(0.0), test::standing_frame(0.5)});
  std::string crlf;
  for (char c : text) crlf += c == '\n' ? std::string("\r\n\r\n") : std::string(1, c);
  const Performance p = parse_kinect_csv(crlf, "crlf.csv");
  EXPECT_EQ(p.frames.size(), 2u);
  EXPECT_EQ(p.frames[1].time_s, 0.5);
}

}  // namespace
}  // namespace kw

// The project's recording format: exact round trips, header and version checks.
#include "input/recording.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <limits>
#include <random>

#include <unistd.h>

#include "core/error.h"
#include "core/file_io.h"
#include "test_frames.h"

namespace kw {
namespace {

// frames that use every field, with numbers no short decimal holds exactly
std::vector<PersonFrame> varied_frames() {
  std::mt19937 random(2017);
  std::uniform_real_distribution<double> coordinate(-3.0, 3.0);
  std::uniform_int_distribution<int> state(0, 2), hand(0, 4);
  std::vector<PersonFrame> frames;
  for (int f = 0; f < 40; ++f) {
    PersonFrame frame;
    frame.time_s = f / 30.0 + (f == 7 ? 1e-13 : 0.0);
    frame.body_present = f % 11 != 5;
    frame.has_orientations = f % 3 != 0;
    frame.hand_left = static_cast<HandState>(hand(random));
    frame.hand_right = static_cast<HandState>(hand(random));
    for (int j = 0; j < kJointCount; ++j) {
      frame.positions[j] = Vec3(coordinate(random), coordinate(random), coordinate(random));
      frame.tracking[j] = static_cast<TrackingState>(state(random));
      if (frame.has_orientations) {
        frame.orientations[j] =
            Quat(coordinate(random), coordinate(random), coordinate(random), coordinate(random))
                .normalized();
      }
    }
    frames.push_back(frame);
  }
  // edge values: negative zero, a denormal, the smallest and largest accepted magnitudes
  frames[0].positions[0] = Vec3(-0.0, std::numeric_limits<double>::denorm_min(), 1000.0);
  frames[0].positions[1] = Vec3(-1000.0, 1e-300, 0.1);
  return frames;
}

TEST(Recording, RoundTripIsExact) {
  const std::vector<PersonFrame> frames = varied_frames();
  const std::string text = format_recording(frames);
  EXPECT_EQ(text.substr(0, 15), "kw-recording 1\n");
  const Performance back = parse_recording(text, "memory.rec");
  EXPECT_EQ(back.format, "rec");
  ASSERT_EQ(back.frames.size(), frames.size());
  for (size_t f = 0; f < frames.size(); ++f) {
    SCOPED_TRACE(f);
    EXPECT_TRUE(back.frames[f] == frames[f]);
    // bit for bit, the sign of zero included
    EXPECT_EQ(std::signbit(back.frames[f].positions[0].x()),
              std::signbit(frames[f].positions[0].x()));
  }
  EXPECT_TRUE(back.warnings.empty());
  // and the text of what was read is the same text
  EXPECT_EQ(format_recording(back.frames), text);
}

TEST(Recording, FileRoundTripIsExact) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("kw_recording_test_" + std::to_string(::getpid()) + ".rec"))
                               .string();
  const std::vector<PersonFrame> frames = varied_frames();
  write_recording(path, frames);
  const Performance back = read_recording(path);
  std::filesystem::remove(path);
  ASSERT_EQ(back.frames.size(), frames.size());
  for (size_t f = 0; f < frames.size(); ++f) EXPECT_TRUE(back.frames[f] == frames[f]) << f;
  EXPECT_EQ(back.source, path);
}

TEST(Recording, CommentsAndBlankLinesAreSkipped) {
  const std::vector<PersonFrame> frames = {test::standing_frame(0.0),
                                           test::oriented_frame(0.1, 0.3)};
  std::string text = format_recording(frames);
  text.insert(text.find('\n') + 1, "\n# a note\n   \n");
  text += "# the end\n";
  const Performance back = parse_recording(text, "notes.rec");
  ASSERT_EQ(back.frames.size(), 2u);
  EXPECT_TRUE(back.frames[1] == frames[1]);
}

TEST(Recording, FramesThatDoNotAdvanceAreKeptAndReported) {
  const std::vector<PersonFrame> frames = {test::standing_frame(0.2), test::standing_frame(0.1),
                                           test::standing_frame(0.1)};
  const Performance back = parse_recording(format_recording(frames), "jumbled.rec");
  ASSERT_EQ(back.frames.size(), 3u);
  EXPECT_EQ(back.frames[1].time_s, 0.1);
  ASSERT_EQ(back.warnings.size(), 1u);
  EXPECT_NE(back.warnings[0].find("2 frames"), std::string::npos);
}

TEST(Recording, WriterRefusesWhatTheReaderWouldRefuse) {
  PersonFrame frame = test::standing_frame(0.0);
  frame.positions[3].z() = std::numeric_limits<double>::infinity();
  EXPECT_THROW(format_recording({frame}), std::invalid_argument);
  frame = test::standing_frame(0.0);
  frame.positions[3].z() = 1000.5;
  EXPECT_THROW(format_recording({frame}), std::invalid_argument);
  frame = test::oriented_frame(0.0, 0.1);
  frame.orientations[2].coeffs() *= 2.0;
  EXPECT_THROW(format_recording({frame}), std::invalid_argument);
  frame = test::standing_frame(std::nan(""));
  EXPECT_THROW(format_recording({frame}), std::invalid_argument);
}

TEST(Recording, VersionErrorNamesBothVersions) {
  try {
    parse_recording("kw-recording 7\n", "future.rec");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 1);
    EXPECT_EQ(e.problem(), "unsupported kw-recording version 7 (this program reads version 1)");
  }
}

}  // namespace
}  // namespace kw

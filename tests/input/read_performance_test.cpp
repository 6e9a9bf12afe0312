// The one entry point: format names, detection by content and extension, and the broken-file
// corpus (tests/data/input/broken), every file refused with an error naming file, line and problem.
#include "input/read_performance.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <functional>
#include <map>
#include <random>

#include "core/error.h"
#include "core/file_io.h"
#include "input/blazepose.h"
#include "input/keraal.h"
#include "input/kinect_csv.h"
#include "input/ntu_skeleton.h"
#include "input/recording.h"
#include "support/test_data.h"
#include "test_frames.h"

namespace kw {
namespace {

namespace fs = std::filesystem;

const fs::path kBrokenDir = fs::path(KW_TEST_DATA_DIR) / "input" / "broken";

TEST(ReadPerformance, FormatNamesRoundTrip) {
  for (InputFormat f :
       {InputFormat::kAuto, InputFormat::kKinectCsv, InputFormat::kKeraal, InputFormat::kNtu,
        InputFormat::kBvh, InputFormat::kBlazePose, InputFormat::kRecording}) {
    EXPECT_EQ(parse_input_format(input_format_name(f)), f);
  }
  EXPECT_EQ(input_format_names(), "auto|kinect-csv|keraal|ntu|bvh|blazepose|rec");
  try {
    parse_input_format("kinect", "--format");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "--format");
    EXPECT_NE(e.problem().find("unknown input format 'kinect'"), std::string::npos);
  }
}

TEST(ReadPerformance, DetectsByHeaderThenExtensionThenShape) {
  const std::string rec = format_recording({test::standing_frame(0)});
  const std::string csv = format_kinect_csv({test::standing_frame(0)});
  // a header decides, whatever the extension
  EXPECT_EQ(detect_input_format("x.csv", rec), InputFormat::kRecording);
  EXPECT_EQ(detect_input_format("x.txt", "HIERARCHY\nROOT a\n"), InputFormat::kBvh);
  EXPECT_EQ(detect_input_format("x.txt", "\n{\"t\": 0}\n"), InputFormat::kBlazePose);
  // then the extension, in any case
  EXPECT_EQ(detect_input_format("x.CSV", "1,2"), InputFormat::kKinectCsv);
  EXPECT_EQ(detect_input_format("x.txt", "1 2"), InputFormat::kKeraal);
  EXPECT_EQ(detect_input_format("x.skeleton", "3"), InputFormat::kNtu);
  EXPECT_EQ(detect_input_format("x.bvh", ""), InputFormat::kBvh);
  EXPECT_EQ(detect_input_format("x.jsonl", ""), InputFormat::kBlazePose);
  EXPECT_EQ(detect_input_format("x.rec", ""), InputFormat::kRecording);
  // then the shape of the first line
  EXPECT_EQ(detect_input_format("x.dat", csv), InputFormat::kKinectCsv);
  std::string keraal;
  for (int i = 0; i < 175; ++i) keraal += "0.5 ";
  EXPECT_EQ(detect_input_format("x.dat", keraal), InputFormat::kKeraal);
  EXPECT_EQ(detect_input_format("x.dat", "\r\n12\r\n1\r\n"), InputFormat::kNtu);
  EXPECT_THROW(detect_input_format("x.dat", "1 2 3"), InputError);
}

TEST(ReadPerformance, ReadsEveryKindOfFile) {
  struct Case {
    std::string path;
    const char* format;
    size_t frames;
  };
  const Case cases[] = {
      {test::input_data("kinect_small.csv"), "kinect-csv", 4},
      {test::input_data("ntu_two_bodies.skeleton"), "ntu", 5},
      {test::input_data("blazepose_standing.jsonl"), "blazepose", 4},
      {test::project_data("base_walk.bvh"), "bvh", 129},
      {test::shared_data("kinect2/keraal/G3-Kinect-RTK-P1T1-Unknown-C-0.txt"), "keraal", 193},
      {test::shared_data("kinect2/labanotation/Ges04_comehere.csv"), "kinect-csv", 172},
      {test::shared_data("mocap/cmu_02_01_walk.bvh"), "bvh", 343},  // less its T-pose
  };
  for (const Case& c : cases) {
    KW_REQUIRE_FILE(c.path);
    SCOPED_TRACE(c.path);
    const Performance p = read_performance(c.path);
    EXPECT_EQ(p.format, c.format);
    EXPECT_EQ(p.source, c.path);
    EXPECT_EQ(p.frames.size(), c.frames);
  }
}

TEST(ReadPerformance, ANamedFormatOverridesDetection) {
  // the NTU fixture read as KERAAL is refused by the KERAAL reader
  try {
    read_performance(test::input_data("ntu_two_bodies.skeleton"), InputFormat::kKeraal);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 1);
    EXPECT_NE(e.problem().find("expected 175"), std::string::npos) << e.what();
  }
}

struct Expectation {
  int line;             // 0 where no line is meaningful
  const char* problem;  // a phrase the error must contain
};

// one entry per file in tests/data/input/broken
const std::map<std::string, Expectation>& expectations() {
  static const std::map<std::string, Expectation> table = {
      // KinectReader CSV
      {"csv_empty.csv", {0, "empty file"}},
      {"csv_truncated_line.csv", {2, "has 57 values, expected 101"}},
      {"csv_extra_values.csv", {1, "has 103 values, expected 101"}},
      {"csv_non_number.csv", {1, "'abc' is not a number (ElbowLeft y)"}},
      {"csv_nan.csv", {2, "'nan' is not finite (HandLeft x)"}},
      {"csv_huge_value.csv", {1, "absurd coordinate '1e300' (SpineBase z"}},
      {"csv_out_of_range.csv", {1, "'1e999' is out of range (SpineBase z)"}},
      {"csv_bad_state.csv", {2, "'3' is out of range (KneeLeft state: expected 0 to 2)"}},
      {"csv_negative_timestamp.csv", {1, "'-5' is out of range (timestamp"}},
      {"csv_binary_garbage.csv", {1, "binary data (byte 0x03 at column 12)"}},
      // KERAAL
      {"keraal_wrong_count.txt", {2, "has 174 values, expected 175"}},
      {"keraal_non_unit_quaternion.txt",
       {1, "SpineMid orientation is not a unit quaternion (norm 2)"}},
      {"keraal_inf.txt", {2, "'inf' is not finite (Neck y)"}},
      {"keraal_blank_lines_only.txt", {0, "no frames"}},
      // NTU RGB+D
      {"ntu_truncated.skeleton",
       {43, "file ends inside frame 2 of 2 (expected frame 2 body 1 HandRight)"}},
      {"ntu_wrong_joint_count.skeleton", {4, "joint count 24 of frame 1 body 1 (expected 25"}},
      {"ntu_too_many_bodies.skeleton",
       {2, "'7' is out of range (body count of frame 1: expected 0 to 6)"}},
      {"ntu_absurd_frame_count.skeleton", {1, "'5000000' is out of range (frame count"}},
      {"ntu_short_joint_line.skeleton", {6, "frame 1 body 1 SpineMid has 11 values, expected 12"}},
      {"ntu_bad_body_id.skeleton",
       {3, "'abc' is not an unsigned integer (bodyID of frame 1 body 1)"}},
      {"ntu_zero_frames.skeleton", {1, "frame count 0"}},
      // BlazePose JSON lines
      {"blazepose_invalid_json.jsonl", {2, "invalid JSON"}},
      {"blazepose_wrong_landmark_count.jsonl", {1, "has 32 points, expected 33"}},
      {"blazepose_missing_t.jsonl", {1, "missing \"t\""}},
      {"blazepose_nan.jsonl", {1, "invalid JSON"}},
      {"blazepose_visibility.jsonl", {2, "landmark 5 visibility is not in [0, 1]"}},
      {"blazepose_huge_value.jsonl", {1, "absurd landmark 12 value 2"}},
      {"blazepose_not_an_object.jsonl", {1, "expected a JSON object"}},
      // recordings
      {"rec_empty.rec", {0, "empty file"}},
      {"rec_wrong_header.rec", {1, "not a kinectwalker recording (expected 'kw-recording 1'"}},
      {"rec_wrong_version.rec", {1, "unsupported kw-recording version 2"}},
      {"rec_missing_version.rec", {1, "expected 'kw-recording 1' on the first line"}},
      {"rec_truncated_line.rec", {4, "has 60 values, expected 105 (without orientations)"}},
      {"rec_missing_orientations.rec", {4, "has 105 values, expected 205 (with orientations)"}},
      {"rec_bad_flag.rec", {3, "'2' is out of range (body_present"}},
      {"rec_no_frames.rec", {0, "no frames"}},
      {"rec_nan.rec", {4, "'nan' is not finite (ShoulderLeft z)"}},
      {"rec_huge_value.rec", {3, "absurd coordinate '-2e5' (ElbowRight x"}},
      {"rec_non_unit_orientation.rec", {3, "Neck orientation is not a unit quaternion"}},
      // BVH
      {"bvh_unknown_skeleton.bvh", {0, "cannot map this skeleton onto the character"}},
      {"bvh_truncated.bvh", {20, "file ends after 2 of 3 frames"}},
      // no format
      {"unknown_format.xyz", {0, "unknown input format (extension '.xyz'"}},
      {"empty_no_extension", {0, "empty file"}},
  };
  return table;
}

std::vector<std::string> broken_files() {
  std::vector<std::string> names;
  if (!fs::is_directory(kBrokenDir)) return names;
  for (const fs::directory_entry& entry : fs::directory_iterator(kBrokenDir)) {
    names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

class BrokenInput : public testing::TestWithParam<std::string> {};

TEST_P(BrokenInput, IsRefusedNamingFileLineAndProblem) {
  const std::string name = GetParam();
  const std::string path = (kBrokenDir / name).string();
  const auto expected = expectations().find(name);
  ASSERT_NE(expected, expectations().end()) << "add an expectation for " << name;
  try {
    const Performance p = read_performance(path);
    ADD_FAILURE() << name << " was accepted (" << p.frames.size() << " frames)";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_EQ(e.source(), path);
    EXPECT_NE(message.find(name), std::string::npos) << message;
    EXPECT_EQ(e.line(), expected->second.line) << message;
    if (e.line() > 0) {
      EXPECT_NE(message.find(":" + std::to_string(e.line()) + ": "), std::string::npos);
    }
    EXPECT_NE(e.problem().find(expected->second.problem), std::string::npos) << message;
  }
}

INSTANTIATE_TEST_SUITE_P(Corpus, BrokenInput, testing::ValuesIn(broken_files()),
                         [](const testing::TestParamInfo<std::string>& info) {
                           std::string id = info.param;
                           for (char& c : id) {
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           }
                           return id;
                         });

TEST(BrokenInputCorpus, EveryExpectationHasItsFile) {
  const std::vector<std::string> files = broken_files();
  ASSERT_FALSE(files.empty()) << kBrokenDir;
  for (const auto& [name, expectation] : expectations()) {
    EXPECT_NE(std::find(files.begin(), files.end(), name), files.end()) << name << " is missing";
  }
}

TEST(ReadPerformance, AMissingFileIsAnInputError) {
  EXPECT_THROW(read_performance((kBrokenDir / "no_such_file.csv").string()), InputError);
  EXPECT_THROW(read_performance(kBrokenDir.string()), InputError);  // a directory
}

// a reader either returns whole frames or throws InputError; anything else (or a crash) fails
template <typename Parse>
void expect_clean_outcome(const Parse& parse, const std::string& text, const std::string& what) {
  try {
    const Performance p = parse(text);
    ASSERT_FALSE(p.frames.empty()) << what;
    for (const PersonFrame& f : p.frames) {
      for (const Vec3& position : f.positions) ASSERT_TRUE(position.allFinite()) << what;
    }
  } catch (const InputError&) {
  } catch (const std::exception& e) {
    ADD_FAILURE() << what << ": " << e.what();
  }
}

// random byte edits and every truncation of a small valid file of each text format
TEST(ReadPerformance, RandomEditsAndTruncationsAreClean) {
  const std::vector<PersonFrame> frames = {test::oriented_frame(0.0, 0.1),
                                           test::oriented_frame(0.1, 0.2)};
  std::string keraal;
  for (const PersonFrame& f : frames) {
    for (int j = 0; j < kJointCount; ++j) {
      const Vec3& p = f.positions[j];
      const Quat& q = f.orientations[j];
      keraal += std::to_string(p.x()) + " " + std::to_string(p.y()) + " " + std::to_string(p.z()) +
                " " + std::to_string(q.w()) + " " + std::to_string(q.x()) + " " +
                std::to_string(q.y()) + " " + std::to_string(q.z()) + " ";
    }
    keraal += "\r\n";
  }
  const std::string ntu = read_text_file(test::input_data("ntu_two_bodies.skeleton"));
  const std::string blazepose = read_text_file(test::input_data("blazepose_standing.jsonl"));
  struct Format {
    const char* name;
    std::string text;
    std::function<Performance(const std::string&)> parse;
  };
  const Format formats[] = {
      {"kinect-csv", format_kinect_csv(frames),
       [](const std::string& t) { return parse_kinect_csv(t, "fuzz.csv"); }},
      {"keraal", keraal, [](const std::string& t) { return parse_keraal(t, "fuzz.txt"); }},
      {"ntu", ntu.substr(0, 4000),
       [](const std::string& t) { return parse_ntu_skeleton(t, "fuzz.skeleton"); }},
      {"blazepose", blazepose,
       [](const std::string& t) { return parse_blazepose_jsonl(t, "fuzz.jsonl"); }},
      {"rec", format_recording(frames),
       [](const std::string& t) { return parse_recording(t, "fuzz.rec"); }},
  };
  std::mt19937 random(2017);
  const std::string alphabet = ",. \r\n\t-+eE0123456789naif{}[]\":\x01\xff";
  for (const Format& format : formats) {
    SCOPED_TRACE(format.name);
    const std::string& valid = format.text;
    for (size_t length = 0; length < valid.size(); length += 7) {
      expect_clean_outcome(format.parse, valid.substr(0, length),
                           "prefix of " + std::to_string(length));
    }
    std::uniform_int_distribution<size_t> position(0, valid.size() - 1);
    std::uniform_int_distribution<size_t> pick(0, alphabet.size() - 1);
    for (int trial = 0; trial < 300; ++trial) {
      std::string text = valid;
      for (int e = 0; e <= trial % 3; ++e) {
        const size_t at = position(random) % text.size();
        switch (random() % 3) {
          case 0:
            text[at] = alphabet[pick(random)];
            break;
          case 1:
            text.insert(at, 1, alphabet[pick(random)]);
            break;
          default:
            text.erase(at, 1);
        }
      }
      expect_clean_outcome(format.parse, text, "trial " + std::to_string(trial));
    }
  }
}

}  // namespace
}  // namespace kw

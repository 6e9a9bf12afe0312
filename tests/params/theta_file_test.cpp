// Tests for θ files (params/theta_file.h): every shipped one read back to the same numbers, a
// round trip, the older formats still read, and bad files refused with an error naming the file
// and the field.
#include "params/theta_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "core/file_io.h"
#include "params/file_errors.h"
#include "support/scratch_dir.h"

namespace kw {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;

std::string temp_path(const std::string& name) {
  return (test::scratch_dir("theta_file_test", "files") / name).string();
}

// the error message of reading `text` as a θ file, "" if it was accepted
std::string read_error(const std::string& text) {
  return test::read_error("theta_file_test", text,
                          [](const std::string& path) { read_theta_file(path); });
}

// a version 2 document with every gain and a controller block
json good_document() {
  return {{"format", "kw-theta"},
          {"version", 2},
          {"theta", to_json(baseline_theta())},
          {"controller", {{"kt", 400.0}, {"heading_gain", 0.1}}},
          {"E", 215.8}};
}

TEST(ThetaFile, EveryShippedFileReadsBackToTheSameDocument) {
  int files = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(KW_DATA_DIR) + "/theta")) {
    const std::string path = entry.path().string();
    SCOPED_TRACE(path);
    const json document = json::parse(read_text_file(path));
    EXPECT_EQ(document["format"], "kw-theta");
    EXPECT_EQ(document["version"], 2);
    const ThetaFile file = read_theta_file(path);
    // the same numbers: the gains, the controller block and the record, to the last bit
    const auto gains = file.theta.to_array();
    for (int i = 0; i < Theta::kSize; ++i)
      EXPECT_EQ(gains[i], document["theta"][Theta::names()[i]].get<double>());
    ASSERT_TRUE(file.controller.kt.has_value());
    EXPECT_EQ(*file.controller.kt, document["controller"]["kt"].get<double>());
    EXPECT_EQ(to_json(file), document);
    ++files;
  }
  EXPECT_GE(files, 6);
}

TEST(ThetaFile, RoundTripsThroughItsFile) {
  ThetaFile f;
  f.theta.swing_pos_sag = 1.25;
  f.theta.swing_mid_lift = 0.0625;
  f.controller.kt = 400.0;
  f.controller.heading_gain = 0.1;
  LegComplianceSettings l;
  l.hip = l.knee = l.ankle = 0.5;
  l.swing_leg_only = true;
  l.touchdown_s = 0.05;
  f.controller.compliance = l;
  f.controller.flat_stance_foot = true;
  f.record = {{"E", 333.25}, {"tuned_with", {"./kw tune ..."}}};
  const std::string path = temp_path("theta.json");
  write_theta_file(path, f);
  const ThetaFile r = read_theta_file(path);
  EXPECT_EQ(r.theta.to_array(), f.theta.to_array());
  EXPECT_EQ(r.controller.kt, 400.0);
  EXPECT_EQ(r.controller.heading_gain, 0.1);
  ASSERT_TRUE(r.controller.compliance.has_value());
  EXPECT_EQ(r.controller.compliance->hip, 0.5);
  EXPECT_TRUE(r.controller.compliance->swing_leg_only);
  EXPECT_EQ(r.controller.compliance->touchdown_s, 0.05);
  EXPECT_EQ(r.controller.flat_stance_foot, true);
  EXPECT_FALSE(r.controller.stance_height_servo.has_value());
  EXPECT_EQ(r.record, f.record);
  EXPECT_EQ(to_json(r), to_json(f));
}

TEST(ThetaFile, ReadsTheOlderFormats) {
  const std::string path = temp_path("old.json");
  // version 1: some gains named, no controller block
  std::ofstream(path) << R"({"format": "kinectwalker-theta", "version": 1, "E": 225.8,
                             "theta": {"c5": 0.35}})";
  ThetaFile f = read_theta_file(path);
  EXPECT_EQ(f.theta.swing_height_pos, 0.35);
  EXPECT_EQ(f.theta.stance_pos, baseline_theta().stance_pos);
  EXPECT_FALSE(f.controller.kt.has_value());
  EXPECT_EQ(f.record, (json{{"E", 225.8}}));
  // no format: tune's output of old, and the named gains themselves
  std::ofstream(path) << R"({"theta": {"K_stb_pos": 0.7}, "controller": {"kt": 400}})";
  f = read_theta_file(path);
  EXPECT_EQ(f.theta.stance_pos, 0.7);
  EXPECT_EQ(f.controller.kt, 400.0);
  std::ofstream(path) << R"({"K_stb_pos": 0.7})";
  EXPECT_EQ(read_theta_file(path).theta.stance_pos, 0.7);
}

TEST(ThetaFile, RefusesBadFilesNamingTheField) {
  json v3 = good_document();
  v3["version"] = 3;
  EXPECT_THAT(read_error(v3.dump()),
              HasSubstr("unsupported kw-theta version 3; this program reads version 2"));
  json v1_as_2 = good_document();
  v1_as_2["format"] = "kinectwalker-theta";
  EXPECT_THAT(read_error(v1_as_2.dump()), HasSubstr("unsupported kinectwalker-theta version 2"));
  json other = good_document();
  other["format"] = "kw-param-table";
  EXPECT_THAT(read_error(other.dump()), HasSubstr("not a \"kw-theta\" file"));
  // version 2 names every gain and its controller
  json no_c5 = good_document();
  no_c5["theta"].erase("c5");
  EXPECT_THAT(read_error(no_c5.dump()), HasSubstr("theta: missing field 'c5'"));
  json no_controller = good_document();
  no_controller.erase("controller");
  EXPECT_THAT(read_error(no_controller.dump()), HasSubstr("missing field 'controller'"));
  // wrong types, values out of range, unknown fields
  json string_kt = good_document();
  string_kt["controller"]["kt"] = "400";
  EXPECT_THAT(read_error(string_kt.dump()),
              HasSubstr("controller.kt: expected a number, got string"));
  json string_gain = good_document();
  string_gain["theta"]["K_stb_vel"] = true;
  EXPECT_THAT(read_error(string_gain.dump()), HasSubstr("theta.K_stb_vel: expected a number"));
  json low_kt = good_document();
  low_kt["controller"]["kt"] = -5;
  EXPECT_THAT(read_error(low_kt.dump()), HasSubstr("controller.kt: -5 is outside [1, 10000]"));
  json typo = good_document();
  typo["controller"]["Kt"] = 400;
  EXPECT_THAT(read_error(typo.dump()), HasSubstr("controller: unknown field 'Kt'"));
  json bogus_gain = good_document();
  bogus_gain["theta"]["K_bogus"] = 1.0;
  EXPECT_THAT(read_error(bogus_gain.dump()), HasSubstr("theta: unknown field 'K_bogus'"));
  EXPECT_THAT(read_error(R"({"theta": {"c5": "x"}})"), HasSubstr("theta.c5: expected a number"));
  EXPECT_THAT(read_error("{\"theta\": "), HasSubstr("not valid JSON"));
  EXPECT_THAT(read_error("[1, 2]"), HasSubstr("expected a JSON object"));
}

}  // namespace
}  // namespace kw

// Tests for the parameter table file (params/param_table.h): an exact round trip, and every kind
// of bad file refused with an InputError that names the file and what is wrong.
#include "params/param_table.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>

#include "core/error.h"
#include "params/content_hash.h"
#include "params/file_errors.h"
#include "params/test_table.h"

namespace kw {
namespace {

using ::testing::HasSubstr;

std::string temp_path(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("kw_param_table_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

// the error message of reading `text` as a table file, "" if it was accepted
std::string read_error(const std::string& text) {
  return test::read_error("param_table_test", text,
                          [](const std::string& path) { read_param_table(path); });
}

// the test table's document after `edit`, re-checksummed so that only the edit is wrong
std::string edited(const std::function<void(nlohmann::json&)>& edit) {
  nlohmann::json j = to_json(test::make_test_table());
  edit(j);
  add_checksum(j);
  return j.dump();
}

// Written and read back, every field is the same, doubles bit for bit.
TEST(ParamTable, RoundTripThroughAFile) {
  const ParamTable t = test::make_test_table();
  const std::string path = temp_path("sub/table.json");
  write_param_table(path, t);
  const ParamTable r = read_param_table(path);
  EXPECT_EQ(r.identity, t.identity);
  EXPECT_EQ(r.grid.name, t.grid.name);
  EXPECT_EQ(r.grid.z, t.grid.z);
  EXPECT_EQ(r.settings, t.settings);
  ASSERT_EQ(r.points.size(), t.points.size());
  for (size_t i = 0; i < t.points.size(); ++i) {
    const TablePoint &a = t.points[i], &b = r.points[i];
    EXPECT_EQ(a.grid_index, b.grid_index);
    EXPECT_EQ(a.effective_P.vec(), b.effective_P.vec());
    EXPECT_EQ(a.theta.to_array(), b.theta.to_array());
    EXPECT_EQ(a.E, b.E);
    EXPECT_EQ(a.success, b.success);
    EXPECT_EQ(a.stage, b.stage);
    EXPECT_EQ(a.iterations, b.iterations);
    EXPECT_EQ(a.evaluations, b.evaluations);
    EXPECT_EQ(a.seconds, b.seconds);
    ASSERT_EQ(a.attempts.size(), b.attempts.size());
    EXPECT_EQ(a.attempts[0].E, b.attempts[0].E);
  }
  // and the file says what it is
  const nlohmann::json j = to_json(t);
  EXPECT_EQ(j["format"], "kw-param-table");
  EXPECT_EQ(j["version"], 1);
}

TEST(ParamTable, GridPointsAreTheAxisProduct) {
  const GridDefinition g = test::make_test_table().grid;
  EXPECT_EQ(g.size(), 45);
  EXPECT_EQ(g.point(0).vec(), Vec3(0.0, -0.2, -0.2));
  EXPECT_EQ(g.point(7).vec(), Vec3(0.0, -0.1, 0.0));
  EXPECT_EQ(g.point(44).vec(), Vec3(0.2, 0.0, 0.2));
}

// A flipped digit that still parses is caught by the checksum; truncation by the parser.
TEST(ParamTable, CorruptedFileIsRefused) {
  std::string text = to_json(test::make_test_table()).dump(1);
  EXPECT_EQ(read_error(text), "");
  const size_t e = text.find("\"E\": 1000.125");
  ASSERT_NE(e, std::string::npos);
  std::string flipped = text;
  flipped[e + 6] = '2';  // 1000.125 → 2000.125
  EXPECT_THAT(read_error(flipped), HasSubstr("checksum mismatch"));
  EXPECT_THAT(read_error(text.substr(0, text.size() / 2)), HasSubstr("not valid JSON"));
  EXPECT_THAT(read_error(""), HasSubstr("not valid JSON"));
  // without a checksum at all
  nlohmann::json j = nlohmann::json::parse(text);
  j.erase("checksum");
  EXPECT_THAT(read_error(j.dump()), HasSubstr("\"checksum\" is missing"));
}

TEST(ParamTable, WrongFormatOrVersionIsRefused) {
  EXPECT_THAT(read_error(edited([](nlohmann::json& j) { j["version"] = 2; })),
              HasSubstr("unsupported kw-param-table version 2"));
  EXPECT_THAT(read_error(edited([](nlohmann::json& j) { j["format"] = "kw-cmaes"; })),
              HasSubstr("not a \"kw-param-table\" file"));
  EXPECT_THAT(read_error("[1, 2, 3]"), HasSubstr("expected a JSON object"));
}

// Well-formed files with bad content name the field.
TEST(ParamTable, BadFieldsAreRefusedByName) {
  EXPECT_THAT(read_error(edited([](nlohmann::json& j) { j["points"][3].erase("theta"); })),
              HasSubstr("points[3]: missing field 'theta'"));
  EXPECT_THAT(read_error(edited([](nlohmann::json& j) { j["points"][2]["theta"].erase("c5"); })),
              HasSubstr("points[2].theta: missing field 'c5'"));
  EXPECT_THAT(read_error(edited([](nlohmann::json& j) { j["points"][1]["E"] = "low"; })),
              HasSubstr("points[1].E: expected a number"));
  EXPECT_THAT(read_error(edited([](nlohmann::json& j) {
                j["points"][4]["requested_P"] = {0.05, 0.0, 0.0};
              })),
              HasSubstr("points[4].requested_P: is not grid point"));
  EXPECT_THAT(read_error(edited([](nlohmann::json& j) { j["points"][5]["grid_index"] = 4; })),
              HasSubstr("listed twice"));
  EXPECT_THAT(read_error(edited([](nlohmann::json& j) { j["points"][0]["stage"] = 1; })),
              HasSubstr("disagree with the last attempt"));
  EXPECT_THAT(read_error(edited([](nlohmann::json& j) {
                j["grid"]["z"] = {0.1, 0.0};
              })),
              HasSubstr("grid.z: values must be strictly ascending"));
  EXPECT_THAT(read_error(edited([](nlohmann::json& j) { j["points"] = nlohmann::json::array(); })),
              HasSubstr("no points"));
}

// A table belongs to one character: another body count or mass is refused.
TEST(ParamTable, AnotherCharacterIsRefused) {
  const TableIdentity id = test::make_test_table().identity;
  EXPECT_NO_THROW(check_character(id, id, "t.json"));
  TableIdentity other = id;
  other.character_mass_kg += 1.0;
  EXPECT_THROW(check_character(id, other, "t.json"), InputError);
  other = id;
  other.character_bodies += 1;
  EXPECT_THROW(check_character(id, other, "t.json"), InputError);
}

}  // namespace
}  // namespace kw

// A user's name table reads, and anything but the documented form is refused naming the file.
#include "bvh/bvh_name_table.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace kw {
namespace {

std::string refusal(const std::string& text) {
  try {
    parse_bvh_name_table(text, "map.json");
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "map.json");
    return e.problem();
  }
  return "";
}

TEST(BvhNameTable, ReadsRolesInOrder) {
  const BvhNameTable t = parse_bvh_name_table(
      R"({"format": "kinectwalker-bvh-map", "version": 1, "comment": "my rig",
          "joints": {"thigh_l": "LThigh", "foot_l": "LAnkle"}})",
      "map.json");
  EXPECT_EQ(t.source, "map.json");
  ASSERT_EQ(t.roles.size(), 2u);
  EXPECT_EQ(t.roles[0].first, "foot_l");  // JSON objects come back sorted by key
  EXPECT_EQ(t.roles[1].second, "LThigh");
}

TEST(BvhNameTable, RefusesWhatItDoesNotUnderstand) {
  EXPECT_NE(refusal("{"), "");
  EXPECT_NE(refusal("[]").find("expected a JSON object"), std::string::npos);
  EXPECT_NE(refusal(R"({"version": 1, "joints": {}})").find("format"), std::string::npos);
  EXPECT_NE(
      refusal(R"({"format": "kinectwalker-bvh-map", "version": 2, "joints": {}})").find("version"),
      std::string::npos);
  EXPECT_NE(refusal(R"({"format": "kinectwalker-bvh-map", "version": 1})").find("joints"),
            std::string::npos);
  EXPECT_NE(refusal(R"({"format": "kinectwalker-bvh-map", "version": 1, "joints": {}, "x": 1})")
                .find("unknown field 'x'"),
            std::string::npos);
  EXPECT_NE(refusal(R"({"format": "kinectwalker-bvh-map", "version": 1,
                        "joints": {"tail": "Tail"}})")
                .find("unknown role \"tail\" (roles: pelvis, abdomen"),
            std::string::npos);
  EXPECT_NE(refusal(R"({"format": "kinectwalker-bvh-map", "version": 1,
                        "joints": {"head": 3}})")
                .find("must name a joint"),
            std::string::npos);
  EXPECT_NE(refusal(R"({"format": "kinectwalker-bvh-map", "version": 1,
                        "joints": {"head": "H", "neck": "H"}})")
                .find("given two roles"),
            std::string::npos);
}

TEST(BvhNameTable, AMissingFileIsAnInputError) {
  EXPECT_THROW(read_bvh_name_table("/nonexistent/map.json"), InputError);
}

}  // namespace
}  // namespace kw

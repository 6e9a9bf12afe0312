// Tests for the JSON field checker (core/json_fields.h): each check's error names the source and
// the field path, and a versioned format is refused when it does not match.
#include "core/json_fields.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <functional>

#include "core/error.h"

namespace kw::json_fields {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;

std::string error_of(const std::function<void()>& read) {
  try {
    read();
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "f.json");
    return e.what();
  }
  return "";
}

const Where kTop{"f.json", ""};

TEST(JsonFields, PathsNameMembersAndElements) {
  EXPECT_EQ((kTop / "points")[3].path, "points[3]");
  EXPECT_EQ(((kTop / "points")[3] / "E").path, "points[3].E");
}

TEST(JsonFields, EachCheckNamesTheFieldAndWhatIsWrong) {
  const json j = {{"n", 5}, {"s", "text"}, {"a", {1, 2}}, {"b", true}};
  EXPECT_THAT(error_of([&] { member(j["a"], kTop / "a", "m"); }),
              HasSubstr("a: expected an object, got array"));
  EXPECT_THAT(error_of([&] { member(j, kTop, "m"); }), HasSubstr("missing field 'm'"));
  EXPECT_THAT(error_of([&] { finite_number(j["s"], kTop / "s"); }),
              HasSubstr("s: expected a number, got string"));
  EXPECT_THAT(error_of([&] { number_in(j["n"], kTop / "n", 0, 1); }),
              HasSubstr("n: 5 is outside [0, 1]"));
  EXPECT_THAT(error_of([&] { integer(j["n"], kTop / "n", 0, 3); }),
              HasSubstr("n: 5 is outside [0, 3]"));
  EXPECT_THAT(error_of([&] { boolean(j["n"], kTop / "n"); }),
              HasSubstr("n: expected true or false, got number"));
  EXPECT_THAT(error_of([&] { short_string(j["s"], kTop / "s", 2); }),
              HasSubstr("s: expected 1 to 2 characters"));
  EXPECT_THAT(error_of([&] { array_of(j["a"], kTop / "a", 3); }),
              HasSubstr("a: expected 3 elements, got 2"));
  EXPECT_THAT(error_of([&] { array(j["a"], kTop / "a", 3); }),
              HasSubstr("a: expected at least 3 elements, got 2"));
  EXPECT_THAT(error_of([&] {
                known_fields(j, kTop, {"n", "s", "a"});
              }),
              HasSubstr("unknown field 'b'"));
  EXPECT_EQ(error_of([&] { known_fields(j, kTop, {"n", "s", "a", "b"}); }), "");
  EXPECT_EQ(find(j, "n"), &j["n"]);
  EXPECT_EQ(find(j, "m"), nullptr);
  EXPECT_EQ(number_array(j["a"], kTop / "a"), (std::vector<double>{1, 2}));
}

TEST(JsonFields, ParseAndFormatRefuseWhatTheyDoNotUnderstand) {
  EXPECT_THAT(error_of([] { parse("{\"a\": ", "f.json"); }), HasSubstr("not valid JSON"));
  const FileFormat format{"kw-test", 2};
  EXPECT_EQ(error_of([&] {
              expect_format({{"format", "kw-test"}, {"version", 2}}, "f.json", format);
            }),
            "");
  EXPECT_THAT(error_of([&] {
                expect_format({{"format", "kw-test"}, {"version", 3}}, "f.json", format);
              }),
              HasSubstr("unsupported kw-test version 3; this program reads version 2"));
  EXPECT_THAT(error_of([&] {
                expect_format({{"version", 2}}, "f.json", format);
              }),
              HasSubstr("not a \"kw-test\" file (format missing)"));
}

}  // namespace
}  // namespace kw::json_fields

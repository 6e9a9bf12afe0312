#include "core/text_split.h"

#include <gtest/gtest.h>

namespace kw {
namespace {

using Fields = std::vector<std::string_view>;

TEST(TextSplit, TrimRemovesSpacesAndTabsAtTheEndsOnly) {
  EXPECT_EQ(trim(" \t a b\t "), "a b");
  EXPECT_EQ(trim("   "), "");
  EXPECT_EQ(trim(""), "");
}

TEST(TextSplit, FieldsAreTrimmedAndEmptyOnesKept) {
  EXPECT_EQ(split_fields("trunk, arms ,knees", ','), (Fields{"trunk", "arms", "knees"}));
  EXPECT_EQ(split_fields("1,2,", ','), (Fields{"1", "2", ""}));
  EXPECT_EQ(split_fields(",", ','), (Fields{"", ""}));
  EXPECT_EQ(split_fields("", ','), (Fields{""}));
  EXPECT_EQ(split_fields("0,0.1,0;0,-0.1,0", ';'), (Fields{"0,0.1,0", "0,-0.1,0"}));
}

TEST(TextSplit, WordsAreRunsBetweenSpacesAndTabs) {
  using V = std::vector<std::string_view>;
  EXPECT_EQ(split_words("  OFFSET\t1.0 -2 "), (V{"OFFSET", "1.0", "-2"}));
  EXPECT_EQ(split_words(""), V{});
  // BVH braces are words of their own, also without spaces around them
  V words;
  EXPECT_TRUE(split_words("JOINT hip{ }x", words, "{}"));
  EXPECT_EQ(words, (V{"JOINT", "hip", "{", "}", "x"}));
  // more than the limit: false, and the words up to it
  EXPECT_FALSE(split_words("a b c d", words, {}, 3));
  EXPECT_EQ(words, (V{"a", "b", "c"}));
  EXPECT_TRUE(split_words("a b c", words, {}, 3));
}

TEST(TextSplit, JoinIsTheInverseOfSplit) {
  EXPECT_EQ(join_fields({"trunk", "arms", "knees"}, ","), "trunk,arms,knees");
  EXPECT_EQ(join_fields({"stand"}, ", "), "stand");
  EXPECT_EQ(join_fields({}, ", "), "");
  const std::string joined = join_fields({"a", "", "b"}, ",");
  const std::vector<std::string_view> back = split_fields(joined, ',');
  EXPECT_EQ(back, (std::vector<std::string_view>{"a", "", "b"}));
}

}  // namespace
}  // namespace kw

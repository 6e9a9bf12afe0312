// Tests for the line reader (core/line_reader.h): every line ending, the byte-order mark, blank
// lines, line numbers, and control bytes refused or passed on as asked.
#include "core/line_reader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <vector>

#include "core/error.h"

namespace kw {
namespace {

std::vector<std::string> lines_of(std::string_view text) {
  const std::string source = "t.txt";
  LineReader reader(text, source);
  std::vector<std::string> lines;
  std::string_view line;
  while (reader.next(line)) lines.emplace_back(line);
  return lines;
}

TEST(LineReader, EndsLinesAtLfCrlfAndALoneCr) {
  EXPECT_EQ(lines_of("a\nb\r\nc\rd"), (std::vector<std::string>{"a", "b", "c", "d"}));
  EXPECT_EQ(lines_of("a\n\nb\n"), (std::vector<std::string>{"a", "", "b"}));
  EXPECT_EQ(lines_of("\xEF\xBB\xBFhead\n"), (std::vector<std::string>{"head"}));
  EXPECT_TRUE(lines_of("").empty());
}

TEST(LineReader, SkipsBlankLinesCountingThem) {
  const std::string source = "t.txt";
  LineReader reader("\n  \t\nx\n\ny", source);
  std::string_view line;
  ASSERT_TRUE(reader.next_nonblank(line));
  EXPECT_EQ(line, "x");
  EXPECT_EQ(reader.line(), 3);
  ASSERT_TRUE(reader.next_nonblank(line));
  EXPECT_EQ(line, "y");
  EXPECT_EQ(reader.line(), 5);
  EXPECT_TRUE(reader.at_end());
  EXPECT_FALSE(reader.next_nonblank(line));
}

TEST(LineReader, RefusesControlBytesUnlessAllowed) {
  const std::string source = "t.txt";
  const std::string text = std::string("ok\nbad") + '\0' + "\n";
  LineReader refusing(text, source);
  std::string_view line;
  ASSERT_TRUE(refusing.next(line));
  try {
    refusing.next(line);
    FAIL() << "a NUL byte was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_THAT(e.what(), ::testing::HasSubstr("binary data (byte 0x00 at column 4)"));
  }
  LineReader allowing(text, source, ControlBytes::kAllowed);
  ASSERT_TRUE(allowing.next(line));
  ASSERT_TRUE(allowing.next(line));
  EXPECT_EQ(line.size(), 4u);
}

}  // namespace
}  // namespace kw

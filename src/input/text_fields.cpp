#include "input/text_fields.h"

#include <charconv>
#include <cmath>
#include <cstdio>

#include "core/error.h"

namespace kw::input_detail {

namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t';
}

enum class NumberStatus { kOk, kNotANumber, kOutOfRange };

// a whole word as a double; from_chars does not take a leading '+'
NumberStatus parse_double(std::string_view word, double& value) {
  const char* begin = word.data();
  const char* end = begin + word.size();
  if (begin != end && *begin == '+') {
    ++begin;
    if (begin != end && (*begin == '+' || *begin == '-')) return NumberStatus::kNotANumber;
  }
  if (begin == end) return NumberStatus::kNotANumber;
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec == std::errc::result_out_of_range) return NumberStatus::kOutOfRange;
  if (ec != std::errc() || ptr != end) return NumberStatus::kNotANumber;
  return NumberStatus::kOk;
}

}  // namespace

LineReader::LineReader(std::string_view text, const std::string& source)
    : text_(text), source_(source) {
  // a UTF-8 byte-order mark is not part of the first field
  if (text_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = 3;
}

bool LineReader::next(std::string_view& line) {
  if (pos_ >= text_.size()) return false;
  size_t end = pos_;
  while (end < text_.size() && text_[end] != '\n' && text_[end] != '\r') ++end;
  line = text_.substr(pos_, end - pos_);
  pos_ = end + 1;
  // CRLF is one line ending
  if (end < text_.size() && text_[end] == '\r' && pos_ < text_.size() && text_[pos_] == '\n') {
    ++pos_;
  }
  ++line_;
  // control bytes other than tab: not a text file
  for (size_t i = 0; i < line.size(); ++i) {
    const auto byte = static_cast<unsigned char>(line[i]);
    if ((byte < 0x20 && byte != '\t') || byte == 0x7f) {
      char shown[8];
      std::snprintf(shown, sizeof shown, "0x%02x", byte);
      throw InputError(source_, line_,
                       std::string("binary data (byte ") + shown + " at column " +
                           std::to_string(i + 1) + "): not a text file");
    }
  }
  return true;
}

bool LineReader::next_nonblank(std::string_view& line) {
  while (next(line)) {
    if (!trim(line).empty()) return true;
  }
  return false;
}

std::vector<std::string_view> split_words(std::string_view line) {
  std::vector<std::string_view> words;
  size_t i = 0;
  while (i < line.size()) {
    if (is_space(line[i])) {
      ++i;
      continue;
    }
    size_t end = i + 1;
    while (end < line.size() && !is_space(line[end])) ++end;
    words.push_back(line.substr(i, end - i));
    i = end;
  }
  return words;
}

std::string quote_word(std::string_view word) {
  constexpr size_t kMaxShown = 40;
  std::string shown(word.substr(0, kMaxShown));
  if (word.size() > kMaxShown) shown += "...";
  return "'" + shown + "'";
}

std::string format_double(double value) {
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, ec == std::errc() ? end : buffer);
}

void FieldParser::fail(const std::string& problem) const {
  throw InputError(source_, line_, problem);
}

double FieldParser::any_number(std::string_view word, const std::string& what) const {
  double value = 0.0;
  switch (parse_double(word, value)) {
    case NumberStatus::kOk:
      return value;
    case NumberStatus::kOutOfRange:
      fail(quote_word(word) + " is out of range (" + what + ")");
    case NumberStatus::kNotANumber:
      break;
  }
  if (word.empty()) fail("missing number (" + what + ")");
  fail(quote_word(word) + " is not a number (" + what + ")");
}

double FieldParser::number(std::string_view word, const std::string& what) const {
  const double value = any_number(word, what);
  if (!std::isfinite(value)) fail(quote_word(word) + " is not finite (" + what + ")");
  return value;
}

double FieldParser::coordinate(std::string_view word, const std::string& what) const {
  const double value = number(word, what);
  if (std::abs(value) > kMaxAbsCoordinate) {
    fail("absurd coordinate " + quote_word(word) + " (" + what + "; more than " +
         format_double(kMaxAbsCoordinate) + " m)");
  }
  return value;
}

std::int64_t FieldParser::integer(std::string_view word, std::int64_t low, std::int64_t high,
                                  const std::string& what) const {
  std::string_view digits = word;
  if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
  std::int64_t value = 0;
  const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (word.empty()) fail("missing integer (" + what + ")");
  if (ec == std::errc::result_out_of_range)
    fail(quote_word(word) + " is out of range (" + what + ")");
  if (ec != std::errc() || ptr != digits.data() + digits.size() || digits.empty() ||
      digits.front() == '+') {
    fail(quote_word(word) + " is not an integer (" + what + ")");
  }
  if (value < low || value > high) {
    fail(quote_word(word) + " is out of range (" + what + ": expected " + std::to_string(low) +
         " to " + std::to_string(high) + ")");
  }
  return value;
}

std::uint64_t FieldParser::unsigned_integer(std::string_view word, const std::string& what) const {
  std::uint64_t value = 0;
  const auto [ptr, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
  if (word.empty()) fail("missing integer (" + what + ")");
  if (ec == std::errc::result_out_of_range)
    fail(quote_word(word) + " is out of range (" + what + ")");
  if (ec != std::errc() || ptr != word.data() + word.size()) {
    fail(quote_word(word) + " is not an unsigned integer (" + what + ")");
  }
  return value;
}

}  // namespace kw::input_detail

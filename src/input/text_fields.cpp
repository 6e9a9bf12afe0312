#include "input/text_fields.h"

#include <charconv>
#include <cmath>

#include "core/error.h"
#include "core/number_list.h"

namespace kw::input_detail {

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
  switch (parse_number(word, value)) {
    case NumberStatus::kOk:
    case NumberStatus::kNotFinite:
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

Quat FieldParser::orientation(const Quat& q, const std::string& joint) const {
  const double norm = q.norm();
  if (norm < kZeroQuaternionNorm) return Quat::Identity();
  if (std::abs(norm - 1.0) > kUnitQuaternionTolerance) {
    fail(joint + " orientation is not a unit quaternion (norm " + format_double(norm) + ")");
  }
  return q.normalized();
}

}  // namespace kw::input_detail

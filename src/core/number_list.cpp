#include "core/number_list.h"

#include <charconv>
#include <cmath>

#include "core/error.h"
#include "core/text_split.h"

namespace kw {

NumberStatus parse_number(std::string_view word, double& value) {
  const char* begin = word.data();
  const char* end = begin + word.size();
  // from_chars does not take a leading '+'
  if (begin != end && *begin == '+') {
    ++begin;
    if (begin != end && (*begin == '+' || *begin == '-')) return NumberStatus::kNotANumber;
  }
  if (begin == end) return NumberStatus::kNotANumber;
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec == std::errc::result_out_of_range) return NumberStatus::kOutOfRange;
  if (ec != std::errc() || ptr != end) return NumberStatus::kNotANumber;
  if (!std::isfinite(value)) return NumberStatus::kNotFinite;
  return NumberStatus::kOk;
}

std::vector<double> parse_number_list(const std::string& text, int count, const std::string& option,
                                      const std::string& expected) {
  std::vector<double> v;
  for (const std::string_view field : split_fields(text, ',')) {
    const std::string item(field);
    double value = 0.0;
    const NumberStatus status = parse_number(field, value);
    if (status == NumberStatus::kNotFinite)
      throw InputError(option, 0, "'" + item + "' is not finite");
    if (status != NumberStatus::kOk)
      throw InputError(option, 0, "'" + item + "' is not a number (expected " + expected + ")");
    v.push_back(value);
  }
  if (static_cast<int>(v.size()) != count)
    throw InputError(option, 0, "expected " + expected + ", got '" + text + "'");
  return v;
}

}  // namespace kw

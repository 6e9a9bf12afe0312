// Numbers from text: the one number parser of the readers (BVH, the input formats) and of the
// command line's comma-separated lists ("0.1,-0.2,0" for --P, "100,0.2,4" for --push).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace kw {

enum class NumberStatus { kOk, kNotANumber, kOutOfRange, kNotFinite };

// A whole word as a double (std::from_chars: locale-free, exact shortest round trip), a leading
// '+' and a leading '.' accepted (older tools write CMU's ".0083333"). kNotFinite ("inf", "nan")
// still sets `value`, for the fields that are read and dropped.
NumberStatus parse_number(std::string_view word, double& value);

// Exactly `count` finite numbers; throws InputError naming `option` and `expected` (a short
// description such as "x,y,z in metres") otherwise.
std::vector<double> parse_number_list(const std::string& text, int count, const std::string& option,
                                      const std::string& expected);

}  // namespace kw

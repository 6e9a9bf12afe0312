// Internals shared by the text readers of the input layer: number fields with
// errors that name the file, line and field, and the limits beyond which an input is refused.
// Not part of the module's public interface.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/conventions.h"
#include "core/line_reader.h"
#include "core/text_split.h"

namespace kw::input_detail {

// limits beyond which an input is refused rather than allocated (STYLE: fail loudly at the edge)
inline constexpr size_t kMaxFileBytes = size_t{512} << 20;  // 512 MiB: hours of body frames
inline constexpr int kMaxFrames = 1'000'000;                // ~9 h at 30 Hz
inline constexpr double kMaxAbsCoordinate = 1000.0;         // m; a sensor sees < 10 m
inline constexpr double kMaxAbsTime = 1e9;                  // s (~32 years)
inline constexpr double kUnitQuaternionTolerance = 1e-3;    // |1 - |q|| beyond this: not unit
inline constexpr double kZeroQuaternionNorm = 1e-6;         // below: "no orientation" (leaf)

// the one line reader (core/line_reader.h), refusing control bytes (a binary file) with an
// error naming the line
using kw::LineReader;

// trim, split_fields, split_words and quote_word (core/text_split.h), as the readers have always
// called them
using kw::quote_word;
using kw::split_fields;
using kw::split_words;
using kw::trim;

// the shortest decimal form that reads back to the same double (std::to_chars)
std::string format_double(double value);

// Reads number fields of one line, throwing InputError(source, line, problem) where `what`
// names the field, e.g. "'abc' is not a number (ShoulderLeft y)".
class FieldParser {
 public:
  FieldParser(const std::string& source, int line) : source_(source), line_(line) {}

  [[noreturn]] void fail(const std::string& problem) const;

  // a finite number (a leading '+' or '.' accepted)
  double number(std::string_view word, const std::string& what) const;
  // a number, non-finite ones ("inf", "nan") accepted: for fields that are read and dropped
  double any_number(std::string_view word, const std::string& what) const;
  // a finite coordinate within kMaxAbsCoordinate
  double coordinate(std::string_view word, const std::string& what) const;
  // an integer in [low, high]
  std::int64_t integer(std::string_view word, std::int64_t low, std::int64_t high,
                       const std::string& what) const;
  // an unsigned integer of any size up to 2^64 - 1 (e.g. a Kinect body ID)
  std::uint64_t unsigned_integer(std::string_view word, const std::string& what) const;
  // a joint's orientation as a sensor gives it: the identity for a leaf joint (|q| below
  // kZeroQuaternionNorm: none), else q normalised; refuses a norm off 1 by more than
  // kUnitQuaternionTolerance
  Quat orientation(const Quat& q, const std::string& joint) const;

 private:
  const std::string& source_;
  int line_;
};

}  // namespace kw::input_detail

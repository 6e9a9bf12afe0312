// Internals shared by the text readers of the input layer: line splitting, number fields with
// errors that name the file, line and field, and the limits beyond which an input is refused.
// Not part of the module's public interface.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/text_split.h"

namespace kw::input_detail {

// limits beyond which an input is refused rather than allocated (STYLE: fail loudly at the edge)
inline constexpr size_t kMaxFileBytes = size_t{512} << 20;  // 512 MiB: hours of body frames
inline constexpr int kMaxFrames = 1'000'000;                // ~9 h at 30 Hz
inline constexpr double kMaxAbsCoordinate = 1000.0;         // m; a sensor sees < 10 m
inline constexpr double kMaxAbsTime = 1e9;                  // s (~32 years)
inline constexpr double kUnitQuaternionTolerance = 1e-3;    // |1 - |q|| beyond this: not unit
inline constexpr double kZeroQuaternionNorm = 1e-6;         // below: "no orientation" (leaf)

// splits a text into lines (LF, CRLF or a lone CR), counting them from 1; refuses control bytes
// (a binary file) with an error naming the line
class LineReader {
 public:
  LineReader(std::string_view text, const std::string& source);

  // the next line (without its ending); false at the end of the text
  bool next(std::string_view& line);
  // the next line with something other than spaces on it
  bool next_nonblank(std::string_view& line);
  int line() const { return line_; }
  bool at_end() const { return pos_ >= text_.size(); }

 private:
  std::string_view text_;
  const std::string& source_;
  size_t pos_ = 0;
  int line_ = 0;
};

// trim and split_fields (core/text_split.h), as the readers have always called them
using kw::split_fields;
using kw::trim;
// words separated by spaces or tabs
std::vector<std::string_view> split_words(std::string_view line);

// a word for a message, quoted and cut short so a binary blob does not flood the terminal
std::string quote_word(std::string_view word);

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

 private:
  const std::string& source_;
  int line_;
};

}  // namespace kw::input_detail

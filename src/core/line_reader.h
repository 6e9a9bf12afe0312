// Splitting a text file into numbered lines: the one line reader of every text reader (BVH, the
// Kinect CSV, NTU and KERAAL skeletons, recordings). LF, CRLF and a lone CR end a line; a UTF-8
// byte-order mark at the start is not part of the first line.
#pragma once

#include <string>
#include <string_view>

namespace kw {

// What a control byte (other than tab; e.g. NUL, DEL) in a line means.
enum class ControlBytes {
  kRefused,  // a binary file: InputError naming the line and column (the input readers)
  kAllowed,  // read as they are; the caller's parser refuses what it does not understand (BVH)
};

class LineReader {
 public:
  // `text` and `source` must outlive the reader
  LineReader(std::string_view text, const std::string& source,
             ControlBytes control_bytes = ControlBytes::kRefused);

  // the next line (without its ending); false at the end of the text
  bool next(std::string_view& line);
  // the next line with something other than white space (space, tab, \v, \f) on it
  bool next_nonblank(std::string_view& line);
  // the line last read, from 1 (0 before the first)
  int line() const { return line_; }
  bool at_end() const { return pos_ >= text_.size(); }

 private:
  std::string_view text_;
  const std::string& source_;
  ControlBytes control_bytes_;
  size_t pos_ = 0;
  int line_ = 0;
};

}  // namespace kw

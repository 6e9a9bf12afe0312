#include "core/line_reader.h"

#include <cstdio>

#include "core/error.h"

namespace kw {

namespace {

bool is_blank(std::string_view line) {
  for (char c : line)
    if (c != ' ' && c != '\t' && c != '\v' && c != '\f' && c != '\r') return false;
  return true;
}

}  // namespace

LineReader::LineReader(std::string_view text, const std::string& source, ControlBytes control_bytes)
    : text_(text), source_(source), control_bytes_(control_bytes) {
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
  if (control_bytes_ == ControlBytes::kAllowed) return true;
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
    if (!is_blank(line)) return true;
  }
  return false;
}

}  // namespace kw

#include "core/text_split.h"

namespace kw {

namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t';
}

}  // namespace

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split_fields(std::string_view line, char separator) {
  std::vector<std::string_view> fields;
  size_t start = 0;
  while (true) {
    const size_t at = line.find(separator, start);
    if (at == std::string_view::npos) {
      fields.push_back(trim(line.substr(start)));
      return fields;
    }
    fields.push_back(trim(line.substr(start, at - start)));
    start = at + 1;
  }
}

std::string join_fields(const std::vector<std::string>& fields, std::string_view separator) {
  std::string out;
  for (const std::string& f : fields) {
    if (&f != &fields.front()) out += separator;
    out += f;
  }
  return out;
}

std::string quote_word(std::string_view word) {
  constexpr size_t kMaxShown = 40;
  std::string shown(word.substr(0, kMaxShown));
  if (word.size() > kMaxShown) shown += "...";
  return "'" + shown + "'";
}

}  // namespace kw

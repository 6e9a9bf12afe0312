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

bool split_words(std::string_view line, std::vector<std::string_view>& words,
                 std::string_view singles, size_t max_words) {
  words.clear();
  const auto single = [&](char c) { return singles.find(c) != std::string_view::npos; };
  size_t i = 0;
  while (i < line.size()) {
    if (is_space(line[i])) {
      ++i;
      continue;
    }
    size_t end = i + 1;
    if (!single(line[i]))
      while (end < line.size() && !is_space(line[end]) && !single(line[end])) ++end;
    if (words.size() == max_words) return false;
    words.push_back(line.substr(i, end - i));
    i = end;
  }
  return true;
}

std::vector<std::string_view> split_words(std::string_view line) {
  std::vector<std::string_view> words;
  split_words(line, words);
  return words;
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

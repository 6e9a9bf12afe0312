// Splitting short texts into fields: the readers' lines ("1.0, 2.0") and the command line's lists
// ("trunk,arms", "0,0.1,0;0,-0.1,0"). Spaces and tabs around a field are not part of it.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace kw {

// the words of a line: runs of characters other than spaces and tabs, each character of
// `singles` a word of its own ("{" and "}" in a BVH hierarchy). False if the line has more than
// `max_words` words; `words` then holds the first max_words.
bool split_words(std::string_view line, std::vector<std::string_view>& words,
                 std::string_view singles = {}, size_t max_words = SIZE_MAX);
// the words of a line, however many
std::vector<std::string_view> split_words(std::string_view line);

// without the spaces and tabs at either end
std::string_view trim(std::string_view s);

// fields separated by `separator`, each trimmed; empty fields are kept, so "1,2," has three and
// "" has one (empty)
std::vector<std::string_view> split_fields(std::string_view line, char separator);

// the fields one after another with `separator` between them ("stand, wave"); "" for none
std::string join_fields(const std::vector<std::string>& fields, std::string_view separator);

// a word for a message, quoted and cut short so a binary blob does not flood the terminal
std::string quote_word(std::string_view word);

}  // namespace kw

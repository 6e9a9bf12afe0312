// Splitting short texts into fields: the readers' lines ("1.0, 2.0") and the command line's lists
// ("trunk,arms", "0,0.1,0;0,-0.1,0"). Spaces and tabs around a field are not part of it.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace kw {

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

#include "core/number_list.h"

#include <cmath>

#include "core/error.h"
#include "core/text_split.h"

namespace kw {

std::vector<double> parse_number_list(const std::string& text, int count, const std::string& option,
                                      const std::string& expected) {
  std::vector<double> v;
  for (const std::string_view field : split_fields(text, ',')) {
    const std::string item(field);
    try {
      size_t used = 0;
      v.push_back(std::stod(item, &used));
      if (used != item.size()) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw InputError(option, 0, "'" + item + "' is not a number (expected " + expected + ")");
    }
    if (!std::isfinite(v.back())) throw InputError(option, 0, "'" + item + "' is not finite");
  }
  if (static_cast<int>(v.size()) != count)
    throw InputError(option, 0, "expected " + expected + ", got '" + text + "'");
  return v;
}

}  // namespace kw

// Reading the fields of a client message (a parsed JSON object) with checks that name the field.
// Internal to src/net; every failure throws InputError with source "message".
#pragma once

#include <cmath>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "core/error.h"

namespace kw::net_detail {

inline constexpr const char* kMessageSource = "message";

[[noreturn]] inline void fail(const std::string& problem) {
  throw InputError(kMessageSource, 0, problem);
}

// the JSON type of a value, for error messages
inline std::string type_name(const nlohmann::json& value) {
  return value.type_name();
}

// Refuses any member of `object` not in `known` (a typo must not pass silently).
inline void check_known_fields(const nlohmann::json& object,
                               std::initializer_list<std::string_view> known) {
  for (auto it = object.begin(); it != object.end(); ++it) {
    bool found = false;
    for (std::string_view name : known) found = found || it.key() == name;
    if (!found) fail("unknown field '" + it.key().substr(0, 40) + "'");
  }
}

// The member `name`, or fail("missing field 'name'").
inline const nlohmann::json& required(const nlohmann::json& object, const char* name) {
  const auto it = object.find(name);
  if (it == object.end()) fail(std::string("missing field '") + name + "'");
  return *it;
}

// The member `name`, or nullptr when absent.
inline const nlohmann::json* optional(const nlohmann::json& object, const char* name) {
  const auto it = object.find(name);
  return it == object.end() ? nullptr : &*it;
}

// A finite number in [min, max]; `where` names it ("time", "joints[3][1]").
inline double number_in(const nlohmann::json& value, const std::string& where, double min,
                        double max) {
  if (!value.is_number()) fail(where + ": expected a number, got " + type_name(value));
  const double x = value.get<double>();
  if (!std::isfinite(x)) fail(where + ": not a finite number");
  if (x < min || x > max) {
    fail(where + ": " + std::to_string(x) + " is outside [" + std::to_string(min) + ", " +
         std::to_string(max) + "]");
  }
  return x;
}

// A string of 1..max_length characters.
inline const std::string& string_field(const nlohmann::json& value, const std::string& where,
                                       size_t max_length) {
  if (!value.is_string()) fail(where + ": expected a string, got " + type_name(value));
  const std::string& text = value.get_ref<const std::string&>();
  if (text.empty() || text.size() > max_length) {
    fail(where + ": expected 1 to " + std::to_string(max_length) + " characters");
  }
  return text;
}

// An array of exactly `count` elements (or, when count_alt > 0, of count_alt elements).
inline const nlohmann::json& array_of(const nlohmann::json& value, const std::string& where,
                                      size_t count, size_t count_alt = 0) {
  if (!value.is_array()) fail(where + ": expected an array, got " + type_name(value));
  if (value.size() != count && (count_alt == 0 || value.size() != count_alt)) {
    fail(where + ": expected " + std::to_string(count) +
         (count_alt ? " or " + std::to_string(count_alt) : std::string()) + " elements, got " +
         std::to_string(value.size()));
  }
  return value;
}

}  // namespace kw::net_detail

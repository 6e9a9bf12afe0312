// Reading the fields of a client message (a parsed JSON object): the one JSON field checker
// (core/json_fields.h) bound to the source "message", with the field named by a path string
// ("time", "joints[3][1]"). Internal to src/net; every failure throws InputError.
#pragma once

#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "core/json_fields.h"

namespace kw::net_detail {

inline constexpr const char* kMessageSource = "message";

inline json_fields::Where at(const std::string& where) {
  return {kMessageSource, where};
}

[[noreturn]] inline void fail(const std::string& problem) {
  json_fields::fail(at(""), problem);
}

// Refuses any member of `object` not in `known`: "unknown field 'name'".
inline void check_known_fields(const nlohmann::json& object,
                               std::initializer_list<std::string_view> known) {
  json_fields::known_fields(object, at(""), known);
}

// The member `name`, or fail("missing field 'name'").
inline const nlohmann::json& required(const nlohmann::json& object, const char* name) {
  return json_fields::member(object, at(""), name);
}

// The member `name`, or nullptr when absent.
inline const nlohmann::json* optional(const nlohmann::json& object, const char* name) {
  return json_fields::find(object, name);
}

// A finite number in [min, max]; `where` names it ("time", "joints[3][1]").
inline double number_in(const nlohmann::json& value, const std::string& where, double min,
                        double max) {
  return json_fields::number_in(value, at(where), min, max);
}

// A string of 1..max_length characters.
inline const std::string& string_field(const nlohmann::json& value, const std::string& where,
                                       size_t max_length) {
  return json_fields::short_string(value, at(where), max_length);
}

// An array of exactly `count` elements (or, when count_alt > 0, of count_alt elements).
inline const nlohmann::json& array_of(const nlohmann::json& value, const std::string& where,
                                      size_t count, size_t count_alt = 0) {
  return json_fields::array_of(value, at(where), count, count_alt);
}

}  // namespace kw::net_detail

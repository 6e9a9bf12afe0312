// Typed access to the fields of a JSON document being read, with errors that name the source and
// the field path (e.g. "table.json: points[3].E: expected a number, got string"). The one checker
// of every JSON reader: the parameter table, the optimiser checkpoint, θ files and the client
// messages of the WebSocket protocol (net/json_fields.h binds it to the source "message").
#pragma once

#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace kw::json_fields {

// Where in which document: `source` is the file (or "message"), `path` the field path inside it
// ("" for the document itself).
struct Where {
  std::string source;
  std::string path;
  Where operator/(const std::string& field) const;  // a member
  Where operator[](size_t index) const;             // an array element
};

// Throws InputError(source, 0, "path: problem"), or "problem" alone at the top.
[[noreturn]] void fail(const Where& where, const std::string& problem);

// The member `name` of the object at `where`; "expected an object" or "missing field 'name'".
const nlohmann::json& member(const nlohmann::json& object, const Where& where,
                             const std::string& name);
// The member `name`, or nullptr when `object` has none.
const nlohmann::json* find(const nlohmann::json& object, const std::string& name);
// Refuses any member of the object at `where` not in `known` (a typo must not pass silently).
void known_fields(const nlohmann::json& object, const Where& where,
                  std::initializer_list<std::string_view> known);

double finite_number(const nlohmann::json& j, const Where& where);
// a finite number in [min, max]
double number_in(const nlohmann::json& j, const Where& where, double min, double max);
long integer(const nlohmann::json& j, const Where& where, long min, long max);
bool boolean(const nlohmann::json& j, const Where& where);
std::string string(const nlohmann::json& j, const Where& where);
// a string of 1 to max_length characters
const std::string& short_string(const nlohmann::json& j, const Where& where, size_t max_length);
// an array of at least min_size elements
const nlohmann::json& array(const nlohmann::json& j, const Where& where, size_t min_size = 0);
// an array of exactly `count` elements (or, when count_alt > 0, of count_alt elements)
const nlohmann::json& array_of(const nlohmann::json& j, const Where& where, size_t count,
                               size_t count_alt = 0);
std::vector<double> number_array(const nlohmann::json& j, const Where& where, size_t min_size = 0);

// Parses `text` as JSON; throws InputError naming `source` (with the byte offset) if it is not.
nlohmann::json parse(const std::string& text, const std::string& source);

// A versioned file format (STYLE: files start with a format name and version and are refused
// when they do not match): the parameter table, the checkpoint, θ files.
struct FileFormat {
  const char* name;
  int version;
};
// Checks "format" and "version"; throws InputError naming both the found and the expected ones.
void expect_format(const nlohmann::json& document, const std::string& source,
                   const FileFormat& format);

}  // namespace kw::json_fields

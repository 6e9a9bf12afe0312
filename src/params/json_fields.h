// Typed access to the fields of a JSON file being read, with errors that name the file and the
// field path (e.g. "table.json: points[3].E: expected a finite number"). Shared by the readers of
// the parameter table and of the optimiser checkpoint.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "reference/modulated_reference.h"

namespace kw::json_fields {

// Where in which file: `source` is the file, `path` the field path inside it.
struct Where {
  std::string source;
  std::string path;
  Where operator/(const std::string& field) const;  // a member
  Where operator[](size_t index) const;             // an array element
};

// Throws InputError "source: path: problem".
[[noreturn]] void fail(const Where& where, const std::string& problem);

// The member `name` of the object at `where`; throws if `object` is not an object or lacks it.
const nlohmann::json& member(const nlohmann::json& object, const Where& where,
                             const std::string& name);

double finite_number(const nlohmann::json& j, const Where& where);
long integer(const nlohmann::json& j, const Where& where, long min, long max);
bool boolean(const nlohmann::json& j, const Where& where);
std::string string(const nlohmann::json& j, const Where& where);
const nlohmann::json& array(const nlohmann::json& j, const Where& where, size_t min_size = 0);
std::vector<double> number_array(const nlohmann::json& j, const Where& where, size_t min_size = 0);
// [x, y, z] in metres, each within [-1, 1]
ModulationParams p_vector(const nlohmann::json& j, const Where& where);
nlohmann::json to_json(const ModulationParams& p);

// Parses `text` as JSON; throws InputError naming `source` (with the byte offset) if it is not.
nlohmann::json parse(const std::string& text, const std::string& source);
// Checks "format" and "version"; throws InputError naming both the found and the expected ones.
void expect_format(const nlohmann::json& document, const std::string& source,
                   const std::string& format, int version);

}  // namespace kw::json_fields

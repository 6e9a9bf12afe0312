#include "core/json_fields.h"

#include <cmath>
#include <sstream>
#include <utility>

#include "core/error.h"

namespace kw::json_fields {

namespace {

// the JSON type of a value, for messages ("expected a number, got string")
std::string got(const nlohmann::json& j) {
  return std::string(", got ") + j.type_name();
}

// a number as a person writes it (400, 0.05, 1e+04)
std::string shown(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

}  // namespace

Where Where::operator/(const std::string& field) const {
  return {source, path.empty() ? field : path + "." + field};
}

Where Where::operator[](size_t index) const {
  return {source, path + "[" + std::to_string(index) + "]"};
}

void fail(const Where& where, const std::string& problem) {
  throw InputError(where.source, 0, where.path.empty() ? problem : where.path + ": " + problem);
}

const nlohmann::json& member(const nlohmann::json& object, const Where& where,
                             const std::string& name) {
  if (!object.is_object()) fail(where, "expected an object" + got(object));
  const auto it = object.find(name);
  if (it == object.end()) fail(where, "missing field '" + name + "'");
  return *it;
}

const nlohmann::json* find(const nlohmann::json& object, const std::string& name) {
  if (!object.is_object()) return nullptr;
  const auto it = object.find(name);
  return it == object.end() ? nullptr : &*it;
}

void known_fields(const nlohmann::json& object, const Where& where,
                  std::initializer_list<std::string_view> known) {
  if (!object.is_object()) fail(where, "expected an object" + got(object));
  for (auto it = object.begin(); it != object.end(); ++it) {
    bool found = false;
    for (std::string_view name : known) found = found || it.key() == name;
    // cut short: a key may be anything a client sent
    if (!found) fail(where, "unknown field '" + it.key().substr(0, 40) + "'");
  }
}

double finite_number(const nlohmann::json& j, const Where& where) {
  if (!j.is_number()) fail(where, "expected a number" + got(j));
  const double v = j.get<double>();
  if (!std::isfinite(v)) fail(where, "expected a finite number");
  return v;
}

double number_in(const nlohmann::json& j, const Where& where, double min, double max) {
  const double v = finite_number(j, where);
  if (v < min || v > max)
    fail(where, shown(v) + " is outside [" + shown(min) + ", " + shown(max) + "]");
  return v;
}

long integer(const nlohmann::json& j, const Where& where, long min, long max) {
  if (!j.is_number_integer()) fail(where, "expected an integer" + got(j));
  // an unsigned value beyond long's range would wrap into it
  if (j.is_number_unsigned() && std::cmp_greater(j.get<unsigned long>(), max))
    fail(where, std::to_string(j.get<unsigned long>()) + " is above " + std::to_string(max));
  const long v = j.get<long>();
  if (v < min || v > max)
    fail(where, std::to_string(v) + " is outside [" + std::to_string(min) + ", " +
                    std::to_string(max) + "]");
  return v;
}

bool boolean(const nlohmann::json& j, const Where& where) {
  if (!j.is_boolean()) fail(where, "expected true or false" + got(j));
  return j.get<bool>();
}

std::string string(const nlohmann::json& j, const Where& where) {
  if (!j.is_string()) fail(where, "expected a string" + got(j));
  return j.get<std::string>();
}

const std::string& short_string(const nlohmann::json& j, const Where& where, size_t max_length) {
  if (!j.is_string()) fail(where, "expected a string" + got(j));
  const std::string& text = j.get_ref<const std::string&>();
  if (text.empty() || text.size() > max_length)
    fail(where, "expected 1 to " + std::to_string(max_length) + " characters");
  return text;
}

const nlohmann::json& array(const nlohmann::json& j, const Where& where, size_t min_size) {
  if (!j.is_array()) fail(where, "expected an array" + got(j));
  if (j.size() < min_size)
    fail(where, "expected at least " + std::to_string(min_size) + " elements, got " +
                    std::to_string(j.size()));
  return j;
}

const nlohmann::json& array_of(const nlohmann::json& j, const Where& where, size_t count,
                               size_t count_alt) {
  if (!j.is_array()) fail(where, "expected an array" + got(j));
  if (j.size() != count && (count_alt == 0 || j.size() != count_alt))
    fail(where, "expected " + std::to_string(count) +
                    (count_alt ? " or " + std::to_string(count_alt) : std::string()) +
                    " elements, got " + std::to_string(j.size()));
  return j;
}

std::vector<double> number_array(const nlohmann::json& j, const Where& where, size_t min_size) {
  array(j, where, min_size);
  std::vector<double> v;
  for (size_t i = 0; i < j.size(); ++i) v.push_back(finite_number(j[i], where[i]));
  return v;
}

nlohmann::json parse(const std::string& text, const std::string& source) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(source, 0,
                     "not valid JSON (truncated or corrupted?) at byte " + std::to_string(e.byte));
  } catch (const nlohmann::json::exception& e) {
    // a number too large for a double (e.g. 1e99999) is out_of_range, not a parse_error
    std::string what = e.what();
    const size_t close = what.find("] ");
    throw InputError(
        source, 0,
        "not valid JSON: " + (close == std::string::npos ? what : what.substr(close + 2)));
  }
}

void expect_format(const nlohmann::json& document, const std::string& source,
                   const FileFormat& format) {
  const Where top{source, ""};
  const std::string name = format.name;
  if (!document.is_object()) fail(top, "expected a JSON object (a \"" + name + "\" file)");
  const auto f = document.find("format");
  if (f == document.end() || !f->is_string() || f->get<std::string>() != name)
    fail(top, "not a \"" + name + "\" file (format " +
                  (f == document.end() ? std::string("missing") : f->dump()) + ")");
  const auto v = document.find("version");
  if (v == document.end() || !v->is_number_integer() || v->get<long>() != format.version)
    fail(top, "unsupported " + name + " version " +
                  (v == document.end() ? std::string("(missing)") : v->dump()) +
                  "; this program reads version " + std::to_string(format.version));
}

}  // namespace kw::json_fields

#include "params/json_fields.h"

#include <cmath>
#include <utility>

#include "core/error.h"

namespace kw::json_fields {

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
  if (!object.is_object()) fail(where, "expected an object");
  const auto it = object.find(name);
  if (it == object.end()) fail(where / name, "missing");
  return *it;
}

double finite_number(const nlohmann::json& j, const Where& where) {
  if (!j.is_number()) fail(where, "expected a number");
  const double v = j.get<double>();
  if (!std::isfinite(v)) fail(where, "expected a finite number");
  return v;
}

long integer(const nlohmann::json& j, const Where& where, long min, long max) {
  if (!j.is_number_integer()) fail(where, "expected an integer");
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
  if (!j.is_boolean()) fail(where, "expected true or false");
  return j.get<bool>();
}

std::string string(const nlohmann::json& j, const Where& where) {
  if (!j.is_string()) fail(where, "expected a string");
  return j.get<std::string>();
}

const nlohmann::json& array(const nlohmann::json& j, const Where& where, size_t min_size) {
  if (!j.is_array()) fail(where, "expected an array");
  if (j.size() < min_size)
    fail(where, "expected at least " + std::to_string(min_size) + " elements, got " +
                    std::to_string(j.size()));
  return j;
}

std::vector<double> number_array(const nlohmann::json& j, const Where& where, size_t min_size) {
  array(j, where, min_size);
  std::vector<double> v;
  for (size_t i = 0; i < j.size(); ++i) v.push_back(finite_number(j[i], where[i]));
  return v;
}

ModulationParams p_vector(const nlohmann::json& j, const Where& where) {
  const std::vector<double> v = number_array(j, where, 3);
  if (v.size() != 3) fail(where, "expected [P_x, P_y, P_z]");
  for (double x : v)
    if (std::abs(x) > 1.0) fail(where, "each component must be within [-1, 1] m");
  return {v[0], v[1], v[2]};
}

nlohmann::json to_json(const ModulationParams& p) {
  return nlohmann::json::array({p.x, p.y, p.z});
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
                   const std::string& format, int version) {
  const Where top{source, ""};
  if (!document.is_object()) fail(top, "expected a JSON object (a \"" + format + "\" file)");
  const auto f = document.find("format");
  if (f == document.end() || !f->is_string() || f->get<std::string>() != format)
    fail(top, "not a \"" + format + "\" file (format " +
                  (f == document.end() ? std::string("missing") : f->dump()) + ")");
  const auto v = document.find("version");
  if (v == document.end() || !v->is_number_integer() || v->get<long>() != version)
    fail(top, "unsupported " + format + " version " +
                  (v == document.end() ? std::string("(missing)") : v->dump()) +
                  "; this program reads version " + std::to_string(version));
}

}  // namespace kw::json_fields

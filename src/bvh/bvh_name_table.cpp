#include "bvh/bvh_name_table.h"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/file_io.h"

namespace kw {
namespace {

constexpr const char* kFormat = "kinectwalker-bvh-map";
constexpr int kVersion = 1;
constexpr size_t kMaxTableBytes = 1 << 20;  // a table names a few dozen joints

}  // namespace

BvhNameTable parse_bvh_name_table(const std::string& text, const std::string& source) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(source, 0, std::string("not JSON: ") + e.what());
  }
  const auto fail = [&](const std::string& problem) { throw InputError(source, 0, problem); };
  if (!j.is_object()) fail("expected a JSON object");
  if (!j.contains("format") || j["format"] != kFormat)
    fail(std::string("expected \"format\": \"") + kFormat + "\"");
  if (!j.contains("version") || !j["version"].is_number_integer() || j["version"] != kVersion)
    fail("expected \"version\": " + std::to_string(kVersion));
  if (!j.contains("joints") || !j["joints"].is_object())
    fail("expected \"joints\": {role: joint name, ...}");
  for (const auto& [key, value] : j.items()) {
    if (key != "format" && key != "version" && key != "joints" && key != "comment")
      fail("unknown field \"" + key + "\"");
  }
  BvhNameTable table;
  table.source = source;
  const std::vector<std::string>& roles = bvh_table_roles();
  for (const auto& [role, joint] : j["joints"].items()) {
    if (std::find(roles.begin(), roles.end(), role) == roles.end()) {
      std::string known;
      for (const std::string& r : roles) known += (known.empty() ? "" : ", ") + r;
      fail("unknown role \"" + role + "\" (roles: " + known + ")");
    }
    if (!joint.is_string() || joint.get<std::string>().empty())
      fail("role \"" + role + "\" must name a joint (a non-empty string)");
    for (const auto& [other, name] : table.roles) {
      if (name == joint.get<std::string>())
        fail("joint \"" + name + "\" is given two roles, \"" + other + "\" and \"" + role + "\"");
    }
    table.roles.emplace_back(role, joint.get<std::string>());
  }
  return table;
}

BvhNameTable read_bvh_name_table(const std::string& path) {
  return parse_bvh_name_table(read_text_file(path, kMaxTableBytes), path);
}

}  // namespace kw

#include "bvh/bvh_name_table.h"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "core/file_io.h"
#include "core/json_fields.h"

namespace kw {
namespace {

namespace jf = json_fields;

constexpr jf::FileFormat kFormat = {"kinectwalker-bvh-map", 1};
constexpr size_t kMaxTableBytes = 1 << 20;  // a table names a few dozen joints

}  // namespace

BvhNameTable parse_bvh_name_table(const std::string& text, const std::string& source) {
  const nlohmann::json j = jf::parse(text, source);
  jf::expect_format(j, source, kFormat);
  const jf::Where top{source, ""};
  jf::known_fields(j, top, {"format", "version", "joints", "comment"});
  const jf::Where where = top / "joints";
  const nlohmann::json& joints = jf::member(j, top, "joints");
  if (!joints.is_object()) jf::fail(where, "expected {role: joint name, ...}");
  BvhNameTable table;
  table.source = source;
  const std::vector<std::string>& roles = bvh_table_roles();
  for (const auto& [role, joint] : joints.items()) {
    if (std::find(roles.begin(), roles.end(), role) == roles.end()) {
      std::string known;
      for (const std::string& r : roles) known += (known.empty() ? "" : ", ") + r;
      jf::fail(where, "unknown role \"" + role + "\" (roles: " + known + ")");
    }
    if (!joint.is_string() || joint.get<std::string>().empty())
      jf::fail(where / role, "role \"" + role + "\" must name a joint (a non-empty string)");
    for (const auto& [other, name] : table.roles) {
      if (name == joint.get<std::string>())
        jf::fail(where, "joint \"" + name + "\" is given two roles, \"" + other + "\" and \"" +
                            role + "\"");
    }
    table.roles.emplace_back(role, joint.get<std::string>());
  }
  return table;
}

BvhNameTable read_bvh_name_table(const std::string& path) {
  return parse_bvh_name_table(read_text_file(path, kMaxTableBytes), path);
}

}  // namespace kw

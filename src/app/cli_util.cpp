#include "app/cli_util.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <vector>

#include "core/error.h"
#include "core/number_list.h"
#include "core/text_split.h"
#include "motion/retarget.h"
#include "params/table_base_walk.h"
#include "reference/base_walk.h"

namespace kw::app {

ModulationParams parse_p(const std::string& text) {
  const std::vector<double> v = parse_number_list(text, 3, "--P", "x,y,z in metres");
  for (double x : v)
    if (std::abs(x) > 1.0) throw InputError("--P", 0, "each component must be within [-1, 1] m");
  return {v[0], v[1], v[2]};
}

std::vector<ModulationParams> parse_offsets(const std::string& text) {
  std::vector<ModulationParams> out;
  if (text.empty()) return out;
  for (const std::string_view offset : split_fields(text, ';'))
    out.push_back(parse_p(std::string(offset)));
  return out;
}

std::string default_base_walk_path() {
  return std::string(KW_DATA_DIR) + "/base_walk.bvh";
}

std::string surging_base_walk_path() {
  return std::string(KW_DATA_DIR) + "/base_walk_surging.bvh";
}

std::string default_param_table_path() {
  return std::string(KW_DATA_DIR) + "/params/paper_grid_default.json";
}

std::string default_theta_path() {
  return std::string(KW_DATA_DIR) + "/theta/default.json";
}

Motion load_base_walk(const Skeleton& skeleton, const std::string& path) {
  const std::string p = path.empty() ? default_base_walk_path() : path;
  if (path.empty() && !std::filesystem::exists(p))
    return synthesize_base_walk(skeleton, plausible_gait());
  return load_motion_bvh(skeleton, p);
}

namespace {

// where a table's relative base-walk name is taken from
std::string project_root() {
  return std::filesystem::path(KW_DATA_DIR).parent_path().string();
}

}  // namespace

std::string table_base_walk_path(const TableIdentity& identity) {
  return table_base_walk_file(identity, project_root());
}

Motion load_base_walk_for(const Skeleton& skeleton, const ParamTable& table,
                          const std::string& path) {
  if (path.empty()) return load_table_base_walk(skeleton, table.identity, project_root());
  Motion m = load_motion_bvh(skeleton, path);
  if (!is_table_base_walk(table.identity, m))
    std::fprintf(stderr,
                 "[kw] note: %s is not the base walk the table was optimised on (%s); its θ are "
                 "blended over this walk's modulations as asked\n",
                 path.c_str(), table.identity.base_walk.c_str());
  return m;
}

}  // namespace kw::app

#include "app/cli_util.h"

#include <cmath>
#include <filesystem>
#include <sstream>
#include <vector>

#include "core/error.h"
#include "core/number_list.h"
#include "core/text_split.h"
#include "motion/retarget.h"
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

std::string default_param_table_path() {
  return std::string(KW_DATA_DIR) + "/params/paper_grid_robust.json";
}

std::string default_theta_path() {
  return std::string(KW_DATA_DIR) + "/theta/default.json";
}

Motion load_base_walk(const Skeleton& skeleton, const std::string& path) {
  const std::string p = path.empty() ? default_base_walk_path() : path;
  if (path.empty() && !std::filesystem::exists(p)) return synthesize_base_walk(skeleton);
  return load_motion_bvh(skeleton, p);
}

}  // namespace kw::app

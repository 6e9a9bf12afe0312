#include "params/param_table.h"

#include <cmath>
#include <filesystem>
#include <set>

#include "core/error.h"
#include "core/file_io.h"
#include "core/json_fields.h"
#include "params/content_hash.h"

namespace kw {

namespace jf = json_fields;

namespace {

// the largest table file read (a 45-point table is ~40 kB)
constexpr size_t kMaxTableBytes = size_t{64} << 20;
// requested_P must equal the grid point it names to this precision, m
constexpr double kGridMatchTolerance = 1e-9;

std::vector<double> ascending_axis(const nlohmann::json& j, const jf::Where& where) {
  const std::vector<double> v = jf::number_array(j, where, 1);
  for (size_t i = 1; i < v.size(); ++i)
    if (!(v[i] > v[i - 1])) jf::fail(where, "values must be strictly ascending");
  return v;
}

}  // namespace

nlohmann::json to_json(const ModulationParams& p) {
  return nlohmann::json::array({p.x, p.y, p.z});
}

ModulationParams p_from_json(const nlohmann::json& j, const jf::Where& where) {
  const std::vector<double> v = jf::number_array(j, where, 3);
  if (v.size() != 3) jf::fail(where, "expected [P_x, P_y, P_z]");
  for (double x : v)
    if (std::abs(x) > 1.0) jf::fail(where, "each component must be within [-1, 1] m");
  return {v[0], v[1], v[2]};
}

nlohmann::json to_json(const PointAttempt& a) {
  nlohmann::json j = {
      {"stage", a.stage},     {"P", to_json(a.P)},          {"E", a.E},
      {"success", a.success}, {"iterations", a.iterations}, {"evaluations", a.evaluations},
      {"seconds", a.seconds}};
  if (a.robustness_pass) j["robustness_pass"] = true;
  return j;
}

PointAttempt point_attempt_from_json(const nlohmann::json& j, const std::string& source,
                                     const std::string& path) {
  const jf::Where w{source, path};
  PointAttempt a;
  a.stage = static_cast<int>(jf::integer(jf::member(j, w, "stage"), w / "stage", 0, 1000));
  a.P = p_from_json(jf::member(j, w, "P"), w / "P");
  a.E = jf::finite_number(jf::member(j, w, "E"), w / "E");
  a.success = jf::boolean(jf::member(j, w, "success"), w / "success");
  a.iterations =
      static_cast<int>(jf::integer(jf::member(j, w, "iterations"), w / "iterations", 0, 1 << 30));
  a.evaluations = jf::integer(jf::member(j, w, "evaluations"), w / "evaluations", 0, 1L << 50);
  a.seconds = jf::finite_number(jf::member(j, w, "seconds"), w / "seconds");
  if (j.contains("robustness_pass"))
    a.robustness_pass = jf::boolean(j["robustness_pass"], w / "robustness_pass");
  return a;
}

namespace {

bool same_p(const ModulationParams& a, const ModulationParams& b) {
  return std::abs(a.x - b.x) <= kGridMatchTolerance && std::abs(a.y - b.y) <= kGridMatchTolerance &&
         std::abs(a.z - b.z) <= kGridMatchTolerance;
}

}  // namespace

ModulationParams GridDefinition::point(int index) const {
  const int nz = static_cast<int>(z.size()), ny = static_cast<int>(y.size());
  return {x[index / (ny * nz)], y[(index / nz) % ny], z[index % nz]};
}

std::vector<ModulationParams> GridDefinition::points() const {
  std::vector<ModulationParams> p;
  for (int i = 0; i < size(); ++i) p.push_back(point(i));
  return p;
}

ModulationParams GridDefinition::lower() const {
  return {x.front(), y.front(), z.front()};
}

ModulationParams GridDefinition::upper() const {
  return {x.back(), y.back(), z.back()};
}

TableIdentity make_table_identity(const Skeleton& skeleton, const std::string& base_walk_name,
                                  const std::string& base_walk_bytes) {
  TableIdentity id;
  id.base_walk = base_walk_name;
  id.base_walk_hash = hash_hex(fnv1a_64(base_walk_bytes));
  id.character_bodies = skeleton.size();
  id.character_dofs = skeleton.dof_count();
  id.character_mass_kg = skeleton.total_mass();
  return id;
}

void check_character(const TableIdentity& table, const TableIdentity& current,
                     const std::string& source) {
  // the mass is compared to 1 g so that a table survives a reformatting of the number
  if (table.character_bodies != current.character_bodies ||
      table.character_dofs != current.character_dofs ||
      std::abs(table.character_mass_kg - current.character_mass_kg) > 1e-3)
    throw InputError(source, 0,
                     "made for another character (" + std::to_string(table.character_bodies) +
                         " bodies, " + std::to_string(table.character_dofs) + " dofs, " +
                         std::to_string(table.character_mass_kg) + " kg; this one has " +
                         std::to_string(current.character_bodies) + " bodies, " +
                         std::to_string(current.character_dofs) + " dofs, " +
                         std::to_string(current.character_mass_kg) + " kg)");
}

namespace {

nlohmann::json settings_with_controller(const ParamTable& t) {
  nlohmann::json settings = t.settings;
  settings.update(to_json(t.controller));
  return settings;
}

}  // namespace

nlohmann::json param_table_body(const ParamTable& t) {
  nlohmann::json points = nlohmann::json::array();
  for (const TablePoint& p : t.points) {
    nlohmann::json attempts = nlohmann::json::array();
    for (const PointAttempt& a : p.attempts) attempts.push_back(to_json(a));
    points.push_back({{"grid_index", p.grid_index},
                      {"requested_P", to_json(p.requested_P)},
                      {"effective_P", to_json(p.effective_P)},
                      {"theta", to_json(p.theta)},
                      {"E", p.E},
                      {"success", p.success},
                      {"stage", p.stage},
                      {"iterations", p.iterations},
                      {"evaluations", p.evaluations},
                      {"seconds", p.seconds},
                      {"attempts", attempts}});
  }
  return {{"identity",
           {{"base_walk", t.identity.base_walk},
            {"base_walk_hash", t.identity.base_walk_hash},
            {"character_bodies", t.identity.character_bodies},
            {"character_dofs", t.identity.character_dofs},
            {"character_mass_kg", t.identity.character_mass_kg}}},
          {"grid", {{"name", t.grid.name}, {"x", t.grid.x}, {"y", t.grid.y}, {"z", t.grid.z}}},
          {"settings", settings_with_controller(t)},
          {"points", points}};
}

ParamTable param_table_from_body(const nlohmann::json& body, const std::string& source,
                                 const std::string& path) {
  const jf::Where top{source, path};
  ParamTable t;
  // identity
  const jf::Where wi = top / "identity";
  const nlohmann::json& id = jf::member(body, top, "identity");
  t.identity.base_walk = jf::string(jf::member(id, wi, "base_walk"), wi / "base_walk");
  t.identity.base_walk_hash =
      jf::string(jf::member(id, wi, "base_walk_hash"), wi / "base_walk_hash");
  t.identity.character_bodies = static_cast<int>(
      jf::integer(jf::member(id, wi, "character_bodies"), wi / "character_bodies", 1, 1000));
  t.identity.character_dofs = static_cast<int>(
      jf::integer(jf::member(id, wi, "character_dofs"), wi / "character_dofs", 1, 10000));
  t.identity.character_mass_kg =
      jf::finite_number(jf::member(id, wi, "character_mass_kg"), wi / "character_mass_kg");
  // grid
  const jf::Where wg = top / "grid";
  const nlohmann::json& grid = jf::member(body, top, "grid");
  t.grid.name = jf::string(jf::member(grid, wg, "name"), wg / "name");
  t.grid.x = ascending_axis(jf::member(grid, wg, "x"), wg / "x");
  t.grid.y = ascending_axis(jf::member(grid, wg, "y"), wg / "y");
  t.grid.z = ascending_axis(jf::member(grid, wg, "z"), wg / "z");
  // settings: free-form, but an object, and the controller block's fields in it typed
  t.settings = jf::member(body, top, "settings");
  if (!t.settings.is_object()) jf::fail(top / "settings", "expected an object");
  t.controller = controller_block_from_json(t.settings, top / "settings", OtherFields::kIgnored);
  // points
  const jf::Where wp = top / "points";
  const nlohmann::json& points = jf::array(jf::member(body, top, "points"), wp);
  std::set<int> seen;
  for (size_t i = 0; i < points.size(); ++i) {
    const nlohmann::json& j = points[i];
    const jf::Where w = wp[i];
    TablePoint p;
    p.grid_index = static_cast<int>(
        jf::integer(jf::member(j, w, "grid_index"), w / "grid_index", 0, t.grid.size() - 1));
    if (!seen.insert(p.grid_index).second)
      jf::fail(w / "grid_index", "grid point " + std::to_string(p.grid_index) + " listed twice");
    p.requested_P = p_from_json(jf::member(j, w, "requested_P"), w / "requested_P");
    if (!same_p(p.requested_P, t.grid.point(p.grid_index)))
      jf::fail(w / "requested_P", "is not grid point " + std::to_string(p.grid_index));
    p.effective_P = p_from_json(jf::member(j, w, "effective_P"), w / "effective_P");
    // a table must name every gain: a missing one would silently take the baseline's value
    p.theta = theta_from_json(jf::member(j, w, "theta"), w / "theta", true);
    p.E = jf::finite_number(jf::member(j, w, "E"), w / "E");
    p.success = jf::boolean(jf::member(j, w, "success"), w / "success");
    p.stage = static_cast<int>(jf::integer(jf::member(j, w, "stage"), w / "stage", 0, 1000));
    p.iterations =
        static_cast<int>(jf::integer(jf::member(j, w, "iterations"), w / "iterations", 0, 1 << 30));
    p.evaluations = jf::integer(jf::member(j, w, "evaluations"), w / "evaluations", 0, 1L << 50);
    p.seconds = jf::finite_number(jf::member(j, w, "seconds"), w / "seconds");
    const jf::Where wa = w / "attempts";
    const nlohmann::json& attempts = jf::array(jf::member(j, w, "attempts"), wa, 1);
    for (size_t a = 0; a < attempts.size(); ++a)
      p.attempts.push_back(point_attempt_from_json(attempts[a], source, wa[a].path));
    // the summary must agree with its last attempt
    const PointAttempt& last = p.attempts.back();
    if (last.stage != p.stage || !same_p(last.P, p.effective_P) || last.E != p.E ||
        last.success != p.success)
      jf::fail(w, "stage, effective_P, E and success disagree with the last attempt");
    t.points.push_back(std::move(p));
  }
  return t;
}

nlohmann::json to_json(const ParamTable& table) {
  nlohmann::json j = param_table_body(table);
  j["format"] = kParamTableFormat.name;
  j["version"] = kParamTableFormat.version;
  add_checksum(j);
  return j;
}

ParamTable param_table_from_json(const nlohmann::json& document, const std::string& source) {
  jf::expect_format(document, source, kParamTableFormat);
  verify_checksum(document, source);
  ParamTable t = param_table_from_body(document, source, "");
  if (t.points.empty()) throw InputError(source, 0, "the table has no points");
  return t;
}

ParamTable read_param_table(const std::string& path) {
  return param_table_from_json(jf::parse(read_text_file(path, kMaxTableBytes), path), path);
}

ParamTable read_param_table_for(const std::string& path, const Skeleton& skeleton) {
  ParamTable t = read_param_table(path);
  check_character(t.identity, make_table_identity(skeleton, "", ""), path);
  bool any = false;
  for (const TablePoint& p : t.points) any = any || p.success;
  if (!any) throw InputError(path, 0, "the table has no successful point to blend");
  return t;
}

void write_param_table(const std::string& path, const ParamTable& table) {
  create_parent_folder(path);
  write_file_atomic(path, to_json(table).dump(1) + "\n");
}

}  // namespace kw

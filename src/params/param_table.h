// The parameter table (Lee & Kwon 2017 §4–§6; docs/design.md §7–§9): the feedback parameters θ* the
// optimiser found for each point P of a grid of modulated reference walks, with how it got them.
// Immutable once read; the run-time blend (idw.h) reads it, the optimiser writes it.
//
// File (JSON, written atomically):
//   {"format": "kw-param-table", "version": 1, "checksum": "<fnv1a-64 hex of the rest>",
//    "identity": {"base_walk", "base_walk_hash", "character_bodies", "character_dofs",
//                 "character_mass_kg"},
//    "grid": {"name", "x": [...], "y": [...], "z": [...]},
//    "settings": {...the optimiser settings that made it, among them the controller's "kt" and
//                 "heading_gain" (params/controller_block.h)...},
//    "points": [{"grid_index", "requested_P", "effective_P", "theta", "E", "success", "stage",
//                "iterations", "evaluations", "seconds", "attempts": [...]}, ...]}
// Points are listed in the order they were optimised. docs/optimization.md describes each field.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "character/skeleton.h"
#include "controller/theta.h"
#include "core/json_fields.h"
#include "params/controller_block.h"
#include "reference/modulated_reference.h"

namespace kw {

inline constexpr json_fields::FileFormat kParamTableFormat = {"kw-param-table", 1};

// The grid of P the table covers (docs/design.md §7): every combination of the three axes, metres.
struct GridDefinition {
  std::string name;             // "paper", "smoke", ...
  std::vector<double> x, y, z;  // P_x, P_y, P_z values, each ascending

  int size() const { return static_cast<int>(x.size() * y.size() * z.size()); }
  // point `index` = (ix·|y| + iy)·|z| + iz
  ModulationParams point(int index) const;
  std::vector<ModulationParams> points() const;
  // the box spanned by the axes: the optimised region P is clamped to at run time
  ModulationParams lower() const;
  ModulationParams upper() const;
};

// Which character and base walk the θ belong to; θ optimised for another body are meaningless.
struct TableIdentity {
  std::string base_walk;       // the base walk as named when optimising (informational)
  std::string base_walk_hash;  // fnv1a-64 hex of the base walk's bytes
  int character_bodies = 0;
  int character_dofs = 0;
  double character_mass_kg = 0.0;

  bool operator==(const TableIdentity&) const = default;
};

// The identity of `skeleton` and a base walk given by its name and bytes.
TableIdentity make_table_identity(const Skeleton& skeleton, const std::string& base_walk_name,
                                  const std::string& base_walk_bytes);
// Throws InputError naming `source` if `table` was made for another character (a different base
// walk only matters to the optimiser, which checks it when resuming).
void check_character(const TableIdentity& table, const TableIdentity& current,
                     const std::string& source);

// One CMA-ES run for a point at one stage of the scaling search (stage s: P scaled by 0.8^s).
struct PointAttempt {
  int stage = 0;
  ModulationParams P;    // effective P of this stage
  double E = 0.0;        // best E found
  bool success = false;  // best E ≤ the failure threshold (3000)
  int iterations = 0;    // CMA-ES generations
  long evaluations = 0;  // objective evaluations (20 s rollouts)
  double seconds = 0.0;  // wall time
  // the robustness pass's re-optimisation at the last stage's P (optimize/robustness_pass.h),
  // not a stage of the grid search; JSON "robustness_pass": true, absent otherwise
  bool robustness_pass = false;
};

// P as [P_x, P_y, P_z], and back: each component within [-1, 1] m
nlohmann::json to_json(const ModulationParams& p);
ModulationParams p_from_json(const nlohmann::json& j, const json_fields::Where& where);

nlohmann::json to_json(const PointAttempt& attempt);
// Throws InputError naming `source` and the field path `path` for a missing or ill-typed field.
PointAttempt point_attempt_from_json(const nlohmann::json& j, const std::string& source,
                                     const std::string& path);

// The result for one grid point.
struct TablePoint {
  int grid_index = 0;            // GridDefinition::point(grid_index) == requested_P
  ModulationParams requested_P;  // the grid point
  ModulationParams effective_P;  // requested_P·0.8^stage, the P that θ was optimised for
  Theta theta;                   // best θ of the last stage
  double E = 0.0;                // its E
  bool success = false;          // E ≤ the failure threshold; only successful points are blended
  int stage = 0;                 // the last stage tried (0: the requested P)
  // the grid search's CMA-ES generations, objective evaluations and wall time, all stages
  // together (a robustness pass's are in its attempt)
  int iterations = 0;
  long evaluations = 0;
  double seconds = 0.0;
  std::vector<PointAttempt> attempts;  // one per stage, in order
};

struct ParamTable {
  TableIdentity identity;
  GridDefinition grid;
  nlohmann::json settings = nlohmann::json::object();  // the optimiser settings (informational)
  // the controller θ was optimised under: written into and read from `settings` (its kt and
  // heading_gain), so a table of the legacy controller is the same file as ever
  ControllerBlock controller;
  std::vector<TablePoint> points;  // in the order they were optimised
};

// The table as a versioned JSON document with its checksum.
nlohmann::json to_json(const ParamTable& table);
// Validates every field; throws InputError naming `source` and the field for another format or
// version, a checksum mismatch, a missing or ill-typed field, or inconsistent points.
ParamTable param_table_from_json(const nlohmann::json& document, const std::string& source);
// The document without "format", "version" and "checksum" checks, for tables embedded in another
// validated file (the checkpoint) — every other field is validated the same way.
nlohmann::json param_table_body(const ParamTable& table);
ParamTable param_table_from_body(const nlohmann::json& body, const std::string& source,
                                 const std::string& path);

ParamTable read_param_table(const std::string& path);
// The table at `path`, refused unless it belongs to `skeleton` and has a successful point to
// blend (what the commands that walk with a table read).
ParamTable read_param_table_for(const std::string& path, const Skeleton& skeleton);
// Writes atomically (core/file_io.h), creating the parent folder if needed.
void write_param_table(const std::string& path, const ParamTable& table);

}  // namespace kw

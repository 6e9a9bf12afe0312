// Small helpers shared by the CLI commands: option parsing and the base motion.
#pragma once

#include <string>
#include <vector>

#include "motion/motion.h"
#include "params/param_table.h"
#include "reference/modulated_reference.h"

namespace kw::app {

// "x,y,z" -> P; throws InputError naming the option on anything else
ModulationParams parse_p(const std::string& text);

// "x,y,z;x,y,z;..." -> offsets of P (empty text: none); throws InputError like parse_p
std::vector<ModulationParams> parse_offsets(const std::string& text);

// The shipped base walk (data/base_walk.bvh: plausible_gait()), or that walk synthesised anew if
// the file is absent.
std::string default_base_walk_path();
// the base walk before it (data/base_walk_surging.bvh: GaitDef{}, the pelvis surging every step),
// which the shipped tables were optimised on
std::string surging_base_walk_path();
// the shipped parameter table the demo plays with: the paper grid run after its robustness pass
// (docs/optimization.md)
std::string default_param_table_path();
// the shipped θ file every walking command starts from unless told otherwise: the θ with the
// controller it was tuned under that walks the robustness suite best (docs/walking.md)
std::string default_theta_path();
Motion load_base_walk(const Skeleton& skeleton, const std::string& path = "");

// The base walk a table walks on (params/table_base_walk.h): the one at `path` if given (with a
// note on stderr when it is not the walk the table was optimised on), else the table's own, found
// where its identity names it (relative names from the project root) and checked by its hash.
Motion load_base_walk_for(const Skeleton& skeleton, const ParamTable& table,
                          const std::string& path = "");
// where the table's own base walk is
std::string table_base_walk_path(const TableIdentity& identity);

}  // namespace kw::app

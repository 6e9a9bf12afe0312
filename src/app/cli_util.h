// Small helpers shared by the CLI commands: option parsing and the base motion.
#pragma once

#include <string>
#include <vector>

#include "motion/motion.h"
#include "reference/modulated_reference.h"

namespace kw::app {

// "x,y,z" -> P; throws InputError naming the option on anything else
ModulationParams parse_p(const std::string& text);

// "x,y,z;x,y,z;..." -> offsets of P (empty text: none); throws InputError like parse_p
std::vector<ModulationParams> parse_offsets(const std::string& text);

// The shipped base walk (data/base_walk.bvh), or the walk synthesised anew if the file is absent.
std::string default_base_walk_path();
// the shipped parameter table the demo plays with: the paper grid run after its robustness pass
// (docs/optimization.md)
std::string default_param_table_path();
// the shipped θ file every walking command starts from unless told otherwise: the θ with the
// controller it was tuned under that walks the robustness suite best (docs/walking.md)
std::string default_theta_path();
Motion load_base_walk(const Skeleton& skeleton, const std::string& path = "");

}  // namespace kw::app

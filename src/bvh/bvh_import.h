// Reading a BVH file of any source onto the character's conventions: its skeleton mapped
// (bvh_skeleton_map.h), its up axis and length unit guessed from that skeleton unless given.
#pragma once

#include <string>

#include "bvh/bvh.h"
#include "bvh/bvh_skeleton_map.h"

namespace kw {

struct BvhImportOptions {
  double length_scale = 0.0;  // metres per file unit; <= 0: guessed (guess_bvh_length_scale)
  char up_axis = 0;           // the file's up axis, 'y' or 'z'; 0: guessed from the skeleton
  std::string map_path;       // a user's name table (bvh_name_table.h); empty: none
};

struct BvhImport {
  BvhClip clip;  // metres, world axes (z up)
  BvhSkeletonMap map;
  BvhUnits units;               // what the file was read with
  bool length_guessed = false;  // units.length_scale was guessed, not given
  bool up_axis_guessed = false;
};

// Parses and maps. The up axis is the file axis along which the head lies above the feet in the
// rest pose. Throws InputError naming `source` for a malformed file, a skeleton that cannot be
// mapped, an up axis that is neither y nor z (when guessed), or a bad name table.
BvhImport import_bvh(const std::string& text, const std::string& source,
                     const BvhImportOptions& options = {});
BvhImport read_bvh_import(const std::string& path, const BvhImportOptions& options = {});

// "m", "cm", "mm", "inch", "cmu" (CMU's 0.056444 m) for the scales the guess picks, else the
// number of metres per unit.
std::string bvh_unit_name(double length_scale);
// The inverse, for --unit: a name above ("in" too) or a positive number of metres per unit.
// Throws InputError naming `option` for anything else.
double parse_bvh_unit(const std::string& text, const std::string& option = "--unit");
// "y" or "z" (either case) for --up; throws InputError naming `option` for anything else.
char parse_bvh_up_axis(const std::string& text, const std::string& option = "--up");
// The options from the command line's --unit, --up and --map texts (each empty: guessed, none).
BvhImportOptions parse_bvh_import_options(const std::string& unit, const std::string& up,
                                          const std::string& map);

}  // namespace kw

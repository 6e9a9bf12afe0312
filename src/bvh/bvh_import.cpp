#include "bvh/bvh_import.h"

#include <array>
#include <charconv>
#include <cmath>
#include <utility>

#include "bvh/bvh_name_table.h"
#include "core/error.h"
#include "core/file_io.h"

namespace kw {
namespace {

struct NamedUnit {
  const char* name;
  double metres;
};
constexpr std::array<NamedUnit, 6> kUnits = {
    {{"m", 1.0}, {"cm", 0.01}, {"mm", 0.001}, {"inch", 0.0254}, {"in", 0.0254}, {"cmu", 0.056444}}};

// the file's up axis from a clip read as y up: the head's direction above the feet, in file
// axes (reading y up relabels file y as world z and file z as world x)
char guess_up_axis(const BvhClip& read_y_up, const BvhSkeletonMap& map, const std::string& source) {
  const std::vector<Vec3> rest = read_y_up.rest_positions();
  const Vec3 feet = 0.5 * (rest[map.legs[0].end] + rest[map.legs[1].end]);
  const Vec3 up = rest[map.head] - feet;
  int axis = 0;
  up.cwiseAbs().maxCoeff(&axis);
  if (axis == 2 && up.z() > 0) return 'y';
  if (axis == 0 && up.x() > 0) return 'z';
  static constexpr std::array<const char*, 3> kFileAxis = {"Z", "X", "Y"};  // by world axis
  throw InputError(source, 0,
                   std::string("cannot tell the up axis: the head lies along file ") +
                       (up[axis] < 0 ? "-" : "+") + kFileAxis[axis] +
                       " from the feet in the rest pose; only y-up and z-up files are read (give "
                       "--up y or --up z to read it anyway)");
}

}  // namespace

BvhImport import_bvh(const std::string& text, const std::string& source,
                     const BvhImportOptions& options) {
  BvhNameTable table;
  if (!options.map_path.empty()) table = read_bvh_name_table(options.map_path);
  const BvhNameTable* table_ptr = options.map_path.empty() ? nullptr : &table;

  BvhImport out;
  // names and the hierarchy do not depend on units or axes: map the file as read first
  BvhClip clip = parse_bvh(text, source, {1.0, options.up_axis ? options.up_axis : 'y'});
  out.map = map_bvh_skeleton(clip, source, table_ptr);
  out.up_axis_guessed = options.up_axis == 0;
  out.units.up_axis = out.up_axis_guessed ? guess_up_axis(clip, out.map, source) : options.up_axis;
  if (out.units.up_axis != 'y' && out.up_axis_guessed)
    clip = parse_bvh(text, source, {1.0, out.units.up_axis});
  out.length_guessed = !(options.length_scale > 0);
  out.units.length_scale = out.length_guessed ? guess_bvh_length_scale(clip) : options.length_scale;
  // read again in metres (x * scale, the same numbers as read_bvh's own guess gives)
  out.clip = parse_bvh(text, source, out.units);
  return out;
}

BvhImport read_bvh_import(const std::string& path, const BvhImportOptions& options) {
  return import_bvh(read_text_file(path), path, options);
}

std::string bvh_unit_name(double length_scale) {
  for (const NamedUnit& u : kUnits)
    if (u.metres == length_scale && std::string(u.name) != "in") return u.name;
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, length_scale);
  return std::string(buffer, end);
}

double parse_bvh_unit(const std::string& text, const std::string& option) {
  for (const NamedUnit& u : kUnits)
    if (text == u.name) return u.metres;
  double value = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || !(value > 0) ||
      !std::isfinite(value)) {
    throw InputError(option, 0,
                     "'" + text +
                         "' is not a unit (m, cm, mm, inch, cmu, or metres per file "
                         "unit as a positive number)");
  }
  return value;
}

char parse_bvh_up_axis(const std::string& text, const std::string& option) {
  if (text == "y" || text == "Y") return 'y';
  if (text == "z" || text == "Z") return 'z';
  throw InputError(option, 0, "'" + text + "' is not an up axis (y or z)");
}

BvhImportOptions parse_bvh_import_options(const std::string& unit, const std::string& up,
                                          const std::string& map) {
  BvhImportOptions o;
  if (!unit.empty()) o.length_scale = parse_bvh_unit(unit, "--unit");
  if (!up.empty()) o.up_axis = parse_bvh_up_axis(up, "--up");
  o.map_path = map;
  return o;
}

}  // namespace kw

#include "params/table_base_walk.h"

#include <filesystem>

#include "core/error.h"
#include "motion/retarget.h"
#include "params/content_hash.h"

namespace kw {

std::string motion_bytes(const Motion& m) {
  std::string bytes;
  auto put = [&](double v) { bytes.append(reinterpret_cast<const char*>(&v), sizeof v); };
  put(m.fps);
  for (const Pose& p : m.frames) {
    for (int i = 0; i < 3; ++i) put(p.root_position[i]);
    for (const Quat& q : p.rotations)
      for (double c : {q.w(), q.x(), q.y(), q.z()}) put(c);
  }
  return bytes;
}

bool is_table_base_walk(const TableIdentity& identity, const Motion& motion) {
  return hash_hex(fnv1a_64(motion_bytes(motion))) == identity.base_walk_hash;
}

std::string table_base_walk_file(const TableIdentity& identity, const std::string& project_root) {
  const std::filesystem::path path(identity.base_walk);
  return path.is_relative() ? (std::filesystem::path(project_root) / path).string() : path.string();
}

Motion load_table_base_walk(const Skeleton& skeleton, const TableIdentity& identity,
                            const std::string& project_root) {
  if (identity.base_walk.empty())
    throw InputError("the table", 0, "its identity names no base walk: pass one with --reference");
  const std::string path = table_base_walk_file(identity, project_root);
  if (!std::filesystem::exists(path))
    throw InputError(path, 0,
                     "the table's base walk is missing: restore it or pass one with --reference");
  Motion m = load_motion_bvh(skeleton, path);
  if (!is_table_base_walk(identity, m))
    throw InputError(path, 0,
                     "not the base walk the table was optimised on (its hash " +
                         hash_hex(fnv1a_64(motion_bytes(m))) + ", the table's " +
                         identity.base_walk_hash + "): pass that walk with --reference");
  return m;
}

}  // namespace kw

// The base walk a parameter table belongs to (docs/design.md §7). A table's θ were optimised for
// the modulations of one base walk, which its identity names and hashes; blended over another
// walk's modulations they are no longer the optimised controller. So a command that walks with a
// table takes the table's own base walk unless given a reference, and says so when the two differ.
#pragma once

#include <string>

#include "motion/motion.h"
#include "params/param_table.h"

namespace kw {

// The bytes a base walk's hash is taken over (fnv1a-64, TableIdentity::base_walk_hash): its frame
// rate and every frame's numbers as raw doubles.
std::string motion_bytes(const Motion& motion);

// whether `motion` is the base walk `identity` was made on (same hash)
bool is_table_base_walk(const TableIdentity& identity, const Motion& motion);

// The file the identity names: a relative name (data/base_walk_surging.bvh) taken from
// `project_root`, an absolute one as it is.
std::string table_base_walk_file(const TableIdentity& identity, const std::string& project_root);

// The table's base walk: the file its identity names (a relative name, such as
// data/base_walk_surging.bvh, is taken from `project_root`), read for `skeleton` and checked
// against the recorded hash. Throws InputError naming the file when it is missing, unreadable or
// not the walk the table was made on.
Motion load_table_base_walk(const Skeleton& skeleton, const TableIdentity& identity,
                            const std::string& project_root);

}  // namespace kw

// Tests for a table's base walk (params/table_base_walk.h): the shipped tables name and hash the
// surging walk they were optimised on, which is found from the project root; a missing or
// different walk is refused with an error naming the file.
#include "params/table_base_walk.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "character/character.h"
#include "core/error.h"
#include "motion/retarget.h"
#include "support/test_data.h"

namespace kw {
namespace {

const Skeleton& character() {
  static const Skeleton sk = make_character();
  return sk;
}

std::string project_root() {
  return std::filesystem::path(KW_DATA_DIR).parent_path().string();
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(TableBaseWalk, TheShippedTablesBelongToTheSurgingWalk) {
  const TableIdentity id =
      read_param_table(test::project_data("params/paper_grid_robust.json")).identity;
  EXPECT_EQ(id.base_walk, "data/base_walk_surging.bvh");
  const Motion surging = load_motion_bvh(character(), test::project_data("base_walk_surging.bvh"));
  const Motion plausible = load_motion_bvh(character(), test::project_data("base_walk.bvh"));
  EXPECT_TRUE(is_table_base_walk(id, surging));
  EXPECT_FALSE(is_table_base_walk(id, plausible));
  const Motion loaded = load_table_base_walk(character(), id, project_root());
  EXPECT_EQ(motion_bytes(loaded), motion_bytes(surging));
}

TEST(TableBaseWalk, AMissingWalkIsRefusedNamingIt) {
  TableIdentity id = read_param_table(test::project_data("params/paper_grid_robust.json")).identity;
  id.base_walk = "data/no_such_walk.bvh";
  const std::string m = message_of([&] { load_table_base_walk(character(), id, project_root()); });
  EXPECT_NE(m.find("no_such_walk.bvh"), std::string::npos) << m;
  EXPECT_NE(m.find("missing"), std::string::npos) << m;
  id.base_walk = "";
  EXPECT_THROW(load_table_base_walk(character(), id, project_root()), InputError);
}

TEST(TableBaseWalk, AnotherWalkUnderTheTablesNameIsRefused) {
  TableIdentity id = read_param_table(test::project_data("params/paper_grid_robust.json")).identity;
  id.base_walk = test::project_data("base_walk.bvh");  // absolute: used as it is
  const std::string m = message_of([&] { load_table_base_walk(character(), id, "/nowhere"); });
  EXPECT_NE(m.find("base_walk.bvh"), std::string::npos) << m;
  EXPECT_NE(m.find("not the base walk the table was optimised on"), std::string::npos) << m;
  EXPECT_NE(m.find(id.base_walk_hash), std::string::npos) << m;
}

TEST(TableBaseWalk, TheHashCoversEveryFrameAndTheRate) {
  Motion m = load_motion_bvh(character(), test::project_data("base_walk_surging.bvh"));
  const std::string before = motion_bytes(m);
  m.frames.back().root_position.x() += 1e-12;
  EXPECT_NE(motion_bytes(m), before);
  m = load_motion_bvh(character(), test::project_data("base_walk_surging.bvh"));
  m.fps = 60.0;
  EXPECT_NE(motion_bytes(m), before);
}

}  // namespace
}  // namespace kw

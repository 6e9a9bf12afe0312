#include "live/recording_catalog.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "performer/performance_script.h"
#include "support/scratch_dir.h"

namespace kw {
namespace {

namespace fs = std::filesystem;

TEST(RecordingCatalog, TheRoutinesThenTheFolderByFileName) {
  const fs::path dir = test::scratch_dir("live", "recording_catalog");
  for (const char* name : {"mine.csv", "live", "has space.csv", ".hidden"})
    std::ofstream(dir / name) << "x";
  fs::create_directories(dir / "sub.csv");  // not a file
  const auto catalog = recording_catalog(dir.string());
  for (const std::string& r : performance_names()) EXPECT_EQ(catalog.at(r), "routine:" + r);
  EXPECT_EQ(catalog.at("mine.csv"), (dir / "mine.csv").string());
  // only names a client may send, never "live" (the WebSocket's)
  EXPECT_EQ(catalog.size(), performance_names().size() + 1);
  fs::remove_all(dir);
  EXPECT_EQ(recording_catalog("").size(), performance_names().size());
  EXPECT_THROW(recording_catalog(dir.string()), InputError);
}

}  // namespace
}  // namespace kw

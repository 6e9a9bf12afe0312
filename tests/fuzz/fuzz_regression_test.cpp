// The fuzzers' findings stay fixed: each input a libFuzzer target once crashed on is kept in
// tests/data/fuzz_regressions/<target>/ and replayed here through the same harness
// (fuzz/fuzz_harness.h), which aborts on anything but a clean accept or an InputError. The
// broken-file corpora are replayed too, as the fuzzers' seeds.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "core/file_io.h"
#include "fuzz/fuzz_harness.h"

namespace kw {
namespace {

namespace fs = std::filesystem;

const fs::path kRegressions = fs::path(KW_TEST_DATA_DIR) / "fuzz_regressions";

const fuzz::Target* find_target(const std::string& name) {
  for (const fuzz::Target& t : fuzz::targets())
    if (name == t.name) return &t;
  return nullptr;
}

// runs every file under `dir` through `target`; returns how many
int replay(const fuzz::Target& target, const fs::path& dir) {
  int n = 0;
  if (!fs::is_directory(dir)) return 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    SCOPED_TRACE(entry.path().string());
    target.run(read_text_file(entry.path().string()));
    ++n;
  }
  return n;
}

// Every folder names a target (a misspelt one would silently replay nothing).
TEST(FuzzRegressions, EveryFolderNamesATarget) {
  ASSERT_TRUE(fs::is_directory(kRegressions));
  for (const auto& entry : fs::directory_iterator(kRegressions)) {
    if (entry.is_directory()) {
      EXPECT_NE(find_target(entry.path().filename().string()), nullptr) << entry.path();
    }
  }
}

// Each kept crash input now reads cleanly (accepted or refused with InputError).
TEST(FuzzRegressions, KeptCrashInputsNoLongerCrash) {
  int replayed = 0;
  for (const fuzz::Target& t : fuzz::targets()) replayed += replay(t, kRegressions / t.name);
  std::printf("replayed %d kept crash inputs\n", replayed);
}

// The broken-file corpora (the fuzzers' seeds) pass the harnesses' checks as well.
TEST(FuzzRegressions, BrokenCorporaPassTheHarnesses) {
  const fs::path data = KW_TEST_DATA_DIR;
  EXPECT_GT(replay(*find_target("bvh"), data / "broken"), 20);
  for (const fuzz::Target& t : fuzz::targets()) replay(t, data / "input" / "broken");
}

// Every reader of outside input has a target (issue 8's list).
TEST(FuzzRegressions, EveryReaderHasATarget) {
  std::set<std::string> names;
  for (const fuzz::Target& t : fuzz::targets()) names.insert(t.name);
  EXPECT_EQ(names,
            (std::set<std::string>{"bvh", "kinect_csv", "keraal", "ntu", "blazepose", "recording",
                                   "param_table", "checkpoint", "theta_file", "client_message"}));
}

}  // namespace
}  // namespace kw

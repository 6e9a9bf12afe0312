// A full disk or an unwritable output path for each file the project writes — the parameter
// table, the optimiser checkpoint, a recording: a clear InputError naming the file, the previous
// file intact (writes are atomic, core/file_io.h) and no temporary file left behind. A full disk
// is played by RLIMIT_FSIZE (writes past the limit fail with EFBIG), which works for any user,
// root included, without mounting anything.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>
#include <csignal>

#include <filesystem>
#include <fstream>
#include <functional>

#include "core/error.h"
#include "core/file_io.h"
#include "input/recording.h"
#include "optimize/grid_optimizer.h"
#include "params/param_table.h"
#include "support/scratch_dir.h"

namespace kw {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

fs::path test_dir(const std::string& name) {
  return test::scratch_dir("disk_faults", name);
}

// While alive, files can grow to `bytes` only: the disk is "full" beyond that.
class FullDisk {
 public:
  explicit FullDisk(rlim_t bytes) {
    getrlimit(RLIMIT_FSIZE, &saved_);
    previous_signal_ = std::signal(SIGXFSZ, SIG_IGN);  // EFBIG instead of the signal
    rlimit limit = saved_;
    limit.rlim_cur = bytes;
    setrlimit(RLIMIT_FSIZE, &limit);
  }
  ~FullDisk() {
    setrlimit(RLIMIT_FSIZE, &saved_);
    std::signal(SIGXFSZ, previous_signal_);
  }

 private:
  rlimit saved_{};
  void (*previous_signal_)(int) = nullptr;
};

// the names in `dir` (to see that no temporary file is left)
std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> n;
  for (const auto& e : fs::directory_iterator(dir)) n.push_back(e.path().filename().string());
  std::sort(n.begin(), n.end());
  return n;
}

ParamTable small_table(double E) {
  GridOptimizer g(smoke_grid_settings(), {"base.bvh", "00000000deadbeef", 15, 41, 73.0});
  ParamTable t = g.table();
  TablePoint p;
  p.requested_P = p.effective_P = t.grid.point(0);
  p.E = E;
  p.success = true;
  p.attempts.push_back({0, p.effective_P, p.E, true, 0, 0, 0.0});
  t.points.push_back(p);
  return t;
}

std::vector<PersonFrame> frames(int n) {
  std::vector<PersonFrame> f(n);
  for (int i = 0; i < n; ++i) f[i].time_s = i / 30.0;
  return f;
}

// One writer under both faults: `write(path, version)` writes version 1 first (kept), then
// version 2 on a full disk and to unwritable paths; `read(path)` must still read version 1.
void check_writer(const std::string& what,
                  const std::function<void(const std::string&, int)>& write,
                  const std::function<void(const std::string&)>& read) {
  SCOPED_TRACE(what);
  const fs::path dir = test_dir(what);
  const std::string path = (dir / "out.file").string();
  write(path, 1);
  const std::string before = read_text_file(path);
  // a full disk: a clear error naming the file, the old file intact, no temporary left
  try {
    FullDisk full(64);
    write(path, 2);
    ADD_FAILURE() << "a write on a full disk succeeded";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr(path));
    EXPECT_THAT(e.what(), HasSubstr("write failed: File too large"));
  }
  EXPECT_EQ(read_text_file(path), before);
  EXPECT_NO_THROW(read(path));
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"out.file"});
  // the output path is a folder: refused, nothing inside touched
  fs::create_directories(dir / "a_folder" / "inside");
  EXPECT_THROW(write((dir / "a_folder").string(), 2), InputError);
  EXPECT_TRUE(fs::is_directory(dir / "a_folder" / "inside"));
  // a parent of the output path is a file: a clear error (not a filesystem_error)
  try {
    write((dir / "out.file" / "x").string(), 2);
    ADD_FAILURE() << "a write below a file succeeded";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr((dir / "out.file" / "x").string()));
  }
  EXPECT_EQ(read_text_file(path), before);
  // an unwritable folder (only meaningful without root's override of permissions)
  if (::geteuid() != 0) {
    fs::permissions(dir, fs::perms::owner_read | fs::perms::owner_exec);
    EXPECT_THROW(write(path, 2), InputError);
    fs::permissions(dir, fs::perms::owner_all);
    EXPECT_EQ(read_text_file(path), before);
  }
}

TEST(DiskFaults, ParameterTable) {
  check_writer(
      "table", [](const std::string& p, int v) { write_param_table(p, small_table(1000.0 + v)); },
      [](const std::string& p) { EXPECT_EQ(read_param_table(p).points[0].E, 1001.0); });
}

TEST(DiskFaults, OptimiserCheckpoint) {
  check_writer(
      "checkpoint",
      [](const std::string& p, int v) {
        GridSettings s = smoke_grid_settings();
        s.seed = v;
        write_grid_checkpoint(
            p, GridOptimizer(s, {"b", "00000000deadbeef", 15, 41, 73.0}).checkpoint());
      },
      [](const std::string& p) { EXPECT_EQ(read_grid_checkpoint(p)["settings"]["seed"], 1); });
}

TEST(DiskFaults, Recording) {
  check_writer(
      "recording", [](const std::string& p, int v) { write_recording(p, frames(10 * v)); },
      [](const std::string& p) { EXPECT_EQ(read_recording(p).frames.size(), 10u); });
}

}  // namespace
}  // namespace kw

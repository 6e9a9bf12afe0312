// End-to-end tests of `kinectwalker-offline optimize --grid smoke` (app/optimize_command.cpp) with
// the real rollouts: the smoke grid's table, kill -9 then --resume reproducing the uninterrupted
// table, and an MPI run (mpirun -np 3) giving the threaded run's table. The offline binary is
// found via KW_OFFLINE_BINARY, the runtime one (walk) via KW_BINARY; each run takes a few seconds
// on two cores.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <thread>

#include "core/file_io.h"
#include "optimize/grid_optimizer.h"
#include "optimize/mpi_evaluator.h"
#include "params/param_table.h"
#include "support/scratch_dir.h"

namespace kw {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
namespace fs = std::filesystem;

fs::path test_dir(const std::string& name) {
  return test::scratch_dir("optimize_cli", name);
}

struct CommandRun {
  int status = -1;
  std::string output;  // stdout and stderr
};

// runs a shell command line, capturing its output
CommandRun run(const std::string& command) {
  CommandRun r;
  FILE* p = ::popen((command + " 2>&1").c_str(), "r");
  if (!p) return r;
  char buffer[4096];
  while (size_t n = std::fread(buffer, 1, sizeof buffer, p)) r.output.append(buffer, n);
  r.status = ::pclose(p);
  return r;
}

std::string optimize_args(const fs::path& dir, int threads) {
  return std::string(KW_OFFLINE_BINARY) + " optimize --grid smoke --seed 7 --threads " +
         std::to_string(threads) + " --out " + (dir / "table.json").string();
}

// the table file as JSON without wall times and the checksum over them
nlohmann::json comparable_table(const fs::path& path) {
  std::function<nlohmann::json(nlohmann::json)> strip = [&](nlohmann::json j) {
    if (j.is_object()) {
      j.erase("seconds");
      j.erase("checksum");
      for (auto& [k, v] : j.items()) v = strip(v);
    } else if (j.is_array()) {
      for (auto& v : j) v = strip(v);
    }
    return j;
  };
  return strip(nlohmann::json::parse(read_text_file(path.string())));
}

// The smoke grid end to end: a valid table of 3 walking points, progress lines on the way.
TEST(OptimizeCommand, SmokeGridWritesAValidTable) {
  const fs::path dir = test_dir("smoke");
  const CommandRun r = run(optimize_args(dir, 2));
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* s : {"point 1/3", "stage 0", "iteration 3/3", "best E", "evaluations/s", "ETA"})
    EXPECT_THAT(r.output, HasSubstr(s));
  const ParamTable t = read_param_table((dir / "table.json").string());
  EXPECT_EQ(t.grid.name, "smoke");
  ASSERT_EQ(t.points.size(), 3u);
  EXPECT_EQ(t.points[0].requested_P.vec(), Vec3(0, 0, 0));  // nearest the origin first
  for (const TablePoint& p : t.points) {
    EXPECT_TRUE(p.success);
    EXPECT_LT(p.E, 3000.0);  // walked both 1 s halves
    EXPECT_EQ(p.iterations, 3);
    EXPECT_EQ(p.evaluations, 3 * 6 + 1);
  }
  EXPECT_EQ(t.settings["seed"], 7);
  // the final JSON line
  EXPECT_THAT(r.output, HasSubstr("\"points\":3"));
  EXPECT_THAT(r.output, HasSubstr("\"failed_stages_share\":"));
  // the table drives `walk --params` (θ blended for --P) and `compare`
  const std::string table = (dir / "table.json").string();
  const CommandRun walk =
      run(std::string(KW_BINARY) + " walk --params " + table + " --P 0,0,0.05 --seconds 1 --json");
  ASSERT_EQ(walk.status, 0) << walk.output;
  EXPECT_THAT(walk.output, HasSubstr("\"params\":\"" + table + "\""));
  const CommandRun compare = run(std::string(KW_OFFLINE_BINARY) + " compare --params " + table +
                                 " --test-set quick --half-seconds 0.5 --threads 2 --json");
  ASSERT_EQ(compare.status, 0) << compare.output;
  nlohmann::json c = nlohmann::json::parse(compare.output.substr(compare.output.find('{')));
  EXPECT_EQ(c["points"], 14);
  for (const char* k : {"parameterized_success_rate", "baseline_success_rate",
                        "parameterized_mean_walked_s", "baseline_mean_E"})
    EXPECT_TRUE(c.contains(k)) << k;
  EXPECT_EQ(c["per_point"].size(), 14u);
  // `report`: Table 1 and the picture, from the table and from the run's checkpoint
  const std::string figure = (dir / "space.png").string();
  const CommandRun report =
      run(std::string(KW_OFFLINE_BINARY) + " report --params " + table + " --figure " + figure);
  ASSERT_EQ(report.status, 0) << report.output;
  EXPECT_THAT(report.output, HasSubstr("| initial points | 3 / 3 |"));
  nlohmann::json rj = nlohmann::json::parse(report.output.substr(report.output.find('{')));
  EXPECT_EQ(rj["points_done"], 3);
  EXPECT_EQ(rj["initial_stage_successes"], 3);
  EXPECT_EQ(rj["evaluations"], 3 * (3 * 6 + 1));
  EXPECT_GT(fs::file_size(figure), 1000u);
  const std::string exported = (dir / "from_checkpoint.json").string();
  const CommandRun from_checkpoint =
      run(std::string(KW_OFFLINE_BINARY) + " report --checkpoint " +
          (dir / "table.json.checkpoint").string() + " --table-out " + exported + " --json");
  ASSERT_EQ(from_checkpoint.status, 0) << from_checkpoint.output;
  EXPECT_THAT(from_checkpoint.output, HasSubstr("\"position\":3"));
  // the checkpoint's finished points, written as a table: the same points as the run's own table
  const ParamTable partial = read_param_table(exported);
  ASSERT_EQ(partial.points.size(), t.points.size());
  for (size_t i = 0; i < t.points.size(); ++i) {
    EXPECT_EQ(partial.points[i].E, t.points[i].E);
    EXPECT_EQ(partial.points[i].theta.to_array(), t.points[i].theta.to_array());
  }
  // a corrupted table is refused with the file named
  std::string text = read_text_file(table);
  char& digit = text[text.find("\"E\": ") + 5];
  digit = digit == '9' ? '8' : '9';  // a digit it did not have
  const std::string bad = (dir / "bad.json").string();
  std::ofstream(bad) << text;
  const CommandRun refused = run(std::string(KW_BINARY) + " walk --params " + bad + " --json");
  EXPECT_NE(refused.status, 0);
  EXPECT_THAT(refused.output, HasSubstr(bad + ": checksum mismatch"));
  // a second run without --resume refuses to overwrite the checkpoint
  const CommandRun again = run(optimize_args(dir, 2));
  EXPECT_NE(again.status, 0);
  EXPECT_THAT(again.output, HasSubstr("pass --resume"));
}

// A grid optimised under another controller setting (--kt, --heading-gain) records it in the
// table's settings; walk, compare and a resume use it, a resume under another one is refused.
TEST(OptimizeCommand, TableRecordsTheControllerItWasOptimisedUnder) {
  const fs::path dir = test_dir("controller");
  const std::string args = optimize_args(dir, 2) + " --kt 300 --heading-gain 0.05";
  const CommandRun r = run(args);
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string table = (dir / "table.json").string();
  const ParamTable t = read_param_table(table);
  EXPECT_EQ(t.settings["kt"], 300.0);
  EXPECT_EQ(t.settings["heading_gain"], 0.05);
  const CommandRun walk =
      run(std::string(KW_BINARY) + " walk --params " + table + " --seconds 0.5 --json");
  ASSERT_EQ(walk.status, 0) << walk.output;
  EXPECT_THAT(walk.output, HasSubstr("\"controller\":{\"heading_gain\":0.05,\"kt\":300.0}"));
  const CommandRun compare = run(std::string(KW_OFFLINE_BINARY) + " compare --params " + table +
                                 " --test-set quick --half-seconds 0.3 --threads 2 --json");
  ASSERT_EQ(compare.status, 0) << compare.output;
  nlohmann::json c = nlohmann::json::parse(compare.output.substr(compare.output.find('{')));
  EXPECT_EQ(c["parameterized_controller"]["kt"], 300.0);
  // the baseline side: the default θ file under its own controller
  EXPECT_THAT(c["baseline"].get<std::string>(), HasSubstr("theta/default.json"));
  EXPECT_EQ(c["baseline_controller"]["kt"], 400.0);
  // the run's checkpoint does not resume under the default controller
  const CommandRun other = run(optimize_args(dir, 2) + " --resume");
  EXPECT_NE(other.status, 0);
  EXPECT_THAT(other.output, HasSubstr("other settings"));
}

// kill -9 mid-run, then --resume: the same table as the uninterrupted run, and the resumed run
// picks up at the last checkpointed generation.
TEST(OptimizeCommand, ResumeAfterKillNineReproducesTheTable) {
  const fs::path ref = test_dir("uninterrupted"), dir = test_dir("killed");
  const CommandRun whole = run(optimize_args(ref, 2));
  ASSERT_EQ(whole.status, 0) << whole.output;

  const fs::path checkpoint = dir / "table.json.checkpoint";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::execl("/bin/sh", "sh", "-c", ("exec " + optimize_args(dir, 2) + " >/dev/null 2>&1").c_str(),
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // wait until the second point is under way (4 of 9 generations done), then kill -9
  long generations = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline) {
    if (fs::exists(checkpoint)) {
      try {
        generations = read_grid_checkpoint(checkpoint.string())["progress"]["generations"];
      } catch (const std::exception&) {
      }
      if (generations >= 4) break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run ended before it was killed";
  ASSERT_FALSE(fs::exists(dir / "table.json")) << "the run finished before it was killed";
  const long saved = read_grid_checkpoint(checkpoint.string())["progress"]["generations"];
  EXPECT_GE(saved, 4);
  EXPECT_LT(saved, 9);

  const CommandRun resumed = run(optimize_args(dir, 2) + " --resume");
  ASSERT_EQ(resumed.status, 0) << resumed.output;
  // nothing checkpointed is redone: it starts right after the saved generation
  EXPECT_THAT(resumed.output, HasSubstr("(" + std::to_string(saved) + " generations"));
  EXPECT_EQ(comparable_table(dir / "table.json"), comparable_table(ref / "table.json"));
}

// `refine` (the robustness pass, app/refine_command.cpp) on the smoke table: every point done
// nearest first with its record, θ* kept or replaced; kill -9 after the first point, then
// --resume: the uninterrupted pass's table; no overwrite without --resume, no second pass.
TEST(OptimizeCommand, RefineRecordsThePassAndResumesAfterKillNine) {
  const fs::path dir = test_dir("refine");
  ASSERT_EQ(run(optimize_args(dir, 2)).status, 0);
  const std::string table = (dir / "table.json").string();
  const auto refine_args = [&](const std::string& out) {
    return std::string(KW_OFFLINE_BINARY) + " refine --params " + table + " --out " +
           (dir / out).string() + " --iterations 1 --threads 2";
  };
  const CommandRun whole = run(refine_args("whole.json"));
  ASSERT_EQ(whole.status, 0) << whole.output;
  EXPECT_THAT(whole.output, HasSubstr("point 1/3 (grid 1, P=(0.000, 0.000, 0.000)) iteration 1/1"));
  EXPECT_THAT(whole.output, HasSubstr("\"points_refined\":3"));
  const ParamTable source = read_param_table(table);
  const ParamTable refined = read_param_table((dir / "whole.json").string());
  const nlohmann::json& pass = refined.settings["robustness_pass"];
  ASSERT_EQ(pass["points"].size(), 3u);
  EXPECT_EQ(pass["points"][0]["grid_index"], 1);  // the origin first
  EXPECT_EQ(pass["settings"]["iterations"], 1);
  ASSERT_EQ(refined.points.size(), source.points.size());
  for (size_t i = 0; i < pass["points"].size(); ++i) {
    const nlohmann::json& r = pass["points"][i];
    EXPECT_LE(r["E_robust_after"].get<double>(), r["E_robust_before"].get<double>());
    // (1 generation of 24 + θ*) on 4 references, plus the check at P of a replacement
    EXPECT_EQ(r["evaluations"], 25 * 4 + (r["replaced"].get<bool>() ? 1 : 0));
    for (size_t k = 0; k < source.points.size(); ++k)
      if (source.points[k].grid_index == r["grid_index"] && !r["replaced"].get<bool>())
        EXPECT_EQ(refined.points[k].theta.to_array(), source.points[k].theta.to_array());
  }
  // not over an existing pass without --resume, and not a pass over a refined table
  const CommandRun again = run(refine_args("whole.json"));
  EXPECT_NE(again.status, 0);
  EXPECT_THAT(again.output, HasSubstr("pass --resume"));
  const CommandRun twice =
      run(std::string(KW_OFFLINE_BINARY) + " refine --params " + (dir / "whole.json").string() +
          " --out " + (dir / "twice.json").string());
  EXPECT_NE(twice.status, 0);
  EXPECT_THAT(twice.output, HasSubstr("robustness pass already"));

  // kill -9 once the first point is written, then resume
  const fs::path killed = dir / "killed.json";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::execl("/bin/sh", "sh", "-c",
            ("exec " + refine_args("killed.json") + " >/dev/null 2>&1").c_str(),
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  size_t points_done = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < deadline && points_done < 1) {
    try {
      if (fs::exists(killed))
        points_done =
            read_param_table(killed.string()).settings["robustness_pass"]["points"].size();
    } catch (const std::exception&) {
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the pass ended before it was killed";
  const CommandRun resumed = run(refine_args("killed.json") + " --resume");
  ASSERT_EQ(resumed.status, 0) << resumed.output;
  EXPECT_THAT(resumed.output, HasSubstr("point(s) done"));
  EXPECT_THAT(resumed.output, Not(HasSubstr("point 1/3 (grid 1")));  // the first is not redone
  EXPECT_EQ(comparable_table(killed), comparable_table(dir / "whole.json"));
  // another setting does not resume it
  const CommandRun other = run(refine_args("killed.json") + " --resume --seed 2");
  EXPECT_NE(other.status, 0);
  EXPECT_THAT(other.output, HasSubstr("other settings"));
}

// the generations saved in `checkpoint` (0 if it does not exist or cannot be read yet)
long saved_generations(const fs::path& checkpoint) {
  try {
    if (fs::exists(checkpoint))
      return read_grid_checkpoint(checkpoint.string())["progress"]["generations"];
  } catch (const std::exception&) {
  }
  return 0;
}

// kill -9 at several random points of one run (after a random generation, then a random delay,
// so some kills land mid-generation or mid-write), each time resumed: still the uninterrupted
// table. The random points are printed; KW_FAULT_SEED repeats them.
TEST(OptimizeCommand, ResumeAfterKillNineAtRandomPointsReproducesTheTable) {
  const fs::path ref = test_dir("uninterrupted_random"), dir = test_dir("killed_random");
  const CommandRun whole = run(optimize_args(ref, 2));
  ASSERT_EQ(whole.status, 0) << whole.output;
  const char* env_seed = std::getenv("KW_FAULT_SEED");
  const unsigned seed = env_seed ? std::stoul(env_seed) : std::random_device{}();
  std::mt19937 random(seed);
  SCOPED_TRACE("KW_FAULT_SEED=" + std::to_string(seed));
  const fs::path checkpoint = dir / "table.json.checkpoint";
  int kills = 0;
  for (int attempt = 0; attempt < 4; ++attempt) {
    const long saved = saved_generations(checkpoint);
    if (saved >= 8) break;
    // kill after one to three more generations, then 0–300 ms into the next
    const long target = saved + std::uniform_int_distribution<long>(1, 3)(random);
    const int delay_ms = std::uniform_int_distribution<int>(0, 300)(random);
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      const std::string cmd = "exec " + optimize_args(dir, 2) +
                              (saved > 0 || attempt > 0 ? " --resume" : "") + " >/dev/null 2>&1";
      ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (std::chrono::steady_clock::now() < deadline && saved_generations(checkpoint) < target &&
           !fs::exists(dir / "table.json"))
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    std::printf("kill %d: after generation %ld + %d ms (%s)\n", attempt + 1, target, delay_ms,
                WIFSIGNALED(status) ? "killed" : "had finished");
    if (!WIFSIGNALED(status)) break;
    ++kills;
    // whatever the kill interrupted, the checkpoint on disk is whole and never goes back
    EXPECT_GE(saved_generations(checkpoint), saved);
  }
  EXPECT_GE(kills, 2);
  if (!fs::exists(dir / "table.json")) {
    const CommandRun resumed = run(optimize_args(dir, 2) + " --resume");
    ASSERT_EQ(resumed.status, 0) << resumed.output;
  }
  EXPECT_EQ(comparable_table(dir / "table.json"), comparable_table(ref / "table.json"));
}

// Under mpirun with 3 ranks (one thread each) the table equals the threaded run's.
TEST(OptimizeCommand, MpiRunEqualsThreadedRun) {
  const std::string mpirun = KW_MPIRUN;
  if (mpirun.empty() || !fs::exists(mpirun)) GTEST_SKIP() << "skipped: mpirun is not installed";
  if (!mpi_built()) GTEST_SKIP() << "skipped: this build has no MPI (KW_WITH_MPI, libopenmpi-dev)";
  const fs::path threaded = test_dir("threaded"), mpi = test_dir("mpi");
  const CommandRun t = run(optimize_args(threaded, 2));
  ASSERT_EQ(t.status, 0) << t.output;
  const CommandRun m =
      run(mpirun + " --oversubscribe --allow-run-as-root -np 3 " + optimize_args(mpi, 1));
  ASSERT_EQ(m.status, 0) << m.output;
  EXPECT_THAT(m.output, HasSubstr("1 thread(s) x 3 rank(s)"));
  EXPECT_EQ(comparable_table(mpi / "table.json"), comparable_table(threaded / "table.json"));
}

}  // namespace
}  // namespace kw

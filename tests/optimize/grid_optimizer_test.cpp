// Tests for the grid optimisation (optimize/grid_optimizer.h) on a synthetic objective, so the
// whole 45-point schedule runs in milliseconds: schedule order, stopping, the 0.8 retry search,
// the k1-NN start, determinism, resuming from any generation, and refused checkpoints.
#include "optimize/grid_optimizer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "params/content_hash.h"

namespace kw {
namespace {

using ::testing::HasSubstr;

// points farther than this from the origin always fall (E > 3000)
constexpr double kReachable = 0.2;

// E = 500 + 1000·‖θ − θ*(P)‖² within reach, 3500 + ‖θ‖ beyond; records every batch
class SyntheticEvaluator : public GenerationEvaluator {
 public:
  struct Batch {
    ModulationParams p;
    std::vector<Theta> candidates;
  };
  std::vector<double> evaluate(const ModulationParams& p,
                               const std::vector<Theta>& candidates) override {
    batches.push_back({p, candidates});
    std::vector<double> e;
    for (const Theta& t : candidates) {
      if (p.vec().norm() > kReachable + 1e-12) {
        e.push_back(3500.0 + t.norm());
        continue;
      }
      const auto v = t.to_array(), b = baseline_theta().to_array();
      double d2 = 0;
      for (int i = 0; i < Theta::kSize; ++i) {
        const double target = b[i] + 0.5 * (p.x + p.y + p.z) + 0.2;
        d2 += (v[i] - target) * (v[i] - target);
      }
      e.push_back(500.0 + 1000.0 * d2);
    }
    return e;
  }
  std::vector<Batch> batches;
};

GridSettings test_settings(std::uint64_t seed = 1) {
  GridSettings s;  // the paper grid
  s.lambda = 6;
  s.max_iterations = 6;
  s.success_E = 530.0;
  s.max_stages = 5;
  s.seed = seed;
  return s;
}

TableIdentity test_identity() {
  return {"base.bvh", "00000000deadbeef", 15, 41, 73.0};
}

ParamTable run_all(GridOptimizer& g, GenerationEvaluator& e,
                   std::vector<std::string>* checkpoints = nullptr) {
  while (!g.done()) {
    g.step(e);
    if (checkpoints) checkpoints->push_back(g.checkpoint().dump());
  }
  return g.table();
}

// the table as JSON without wall times (they differ between runs) and the checksum over them
nlohmann::json without_seconds(nlohmann::json j) {
  if (j.is_object()) {
    j.erase("seconds");
    j.erase("checksum");
    for (auto& [k, v] : j.items()) v = without_seconds(v);
  } else if (j.is_array()) {
    for (auto& v : j) v = without_seconds(v);
  }
  return j;
}

// Every point once, nearest the origin first; unreachable points scaled by 0.8 until reachable.
// Settings saved before the controller fields existed (version 1 checkpoints and tables) were
// made under the default controller: they compare equal to today's defaults, not to others.
TEST(GridOptimizer, SavedSettingsWithoutControllerMeanTheDefaults) {
  GridSettings s = smoke_grid_settings();
  nlohmann::json old = to_json(s);
  old.erase("kt");
  old.erase("heading_gain");
  EXPECT_EQ(with_default_controller(old), to_json(s));
  s.controller.kt = 400.0;
  EXPECT_NE(with_default_controller(old), to_json(s));
  // fields that are there stay as saved
  nlohmann::json stiff = to_json(s);
  EXPECT_EQ(with_default_controller(stiff)["kt"], 400.0);
}

TEST(GridOptimizer, SchedulesEveryPointAndScalesFailedOnes) {
  SyntheticEvaluator e;
  GridOptimizer g(test_settings(), test_identity());
  const ParamTable t = run_all(g, e);
  const std::vector<int> order = schedule_order(paper_grid());
  ASSERT_EQ(t.points.size(), 45u);
  int scaled = 0;
  for (size_t i = 0; i < t.points.size(); ++i) {
    const TablePoint& p = t.points[i];
    EXPECT_EQ(p.grid_index, order[i]);
    EXPECT_TRUE(p.success) << i;
    // the first stage s with ‖P·0.8^s‖ within reach
    int want = 0;
    while (std::pow(0.8, want) * p.requested_P.vec().norm() > kReachable + 1e-12) ++want;
    EXPECT_EQ(p.stage, want) << "point " << i;
    EXPECT_NEAR((p.effective_P.vec() - std::pow(0.8, want) * p.requested_P.vec()).norm(), 0, 1e-15);
    ASSERT_EQ(p.attempts.size(), static_cast<size_t>(want + 1));
    for (int s = 0; s < want; ++s) {
      EXPECT_FALSE(p.attempts[s].success);
      EXPECT_GT(p.attempts[s].E, 3000.0);
      EXPECT_EQ(p.attempts[s].iterations, 6);  // a failing stage runs to max_iterations
    }
    scaled += want > 0;
  }
  EXPECT_GT(scaled, 5);  // the corners are out of reach: the retry search was exercised
}

// A stage stops at the first generation whose best E < success_E, or at max_iterations.
TEST(GridOptimizer, StagesStopAtTheSuccessThresholdOrTheIterationCap) {
  SyntheticEvaluator e;
  GridOptimizer g(test_settings(), test_identity());
  const ParamTable t = run_all(g, e);
  int early = 0;
  for (const TablePoint& p : t.points)
    for (const PointAttempt& a : p.attempts) {
      EXPECT_LE(a.iterations, 6);
      EXPECT_GE(a.iterations, 1);
      if (a.iterations < 6) {
        EXPECT_LT(a.E, 530.0);
        ++early;
      }
      // λ per generation plus the start θ with the first
      EXPECT_EQ(a.evaluations, 6L * a.iterations + 1);
    }
  EXPECT_GT(early, 0);
  long total = 0;
  for (const TablePoint& p : t.points) total += p.evaluations;
  EXPECT_EQ(total, g.evaluations());
}

// Each stage starts at the mean θ* of the k1 = 4 nearest points already done; the first at the
// baseline. The start θ is the extra candidate of a stage's first generation.
TEST(GridOptimizer, StagesStartAtTheKNearestMean) {
  SyntheticEvaluator e;
  GridOptimizer g(test_settings(), test_identity());
  const ParamTable t = run_all(g, e);
  size_t b = 0;
  for (size_t i = 0; i < t.points.size(); ++i) {
    const std::vector<TablePoint> before(t.points.begin(), t.points.begin() + i);
    for (const PointAttempt& a : t.points[i].attempts) {
      // this stage's first generation
      while (e.batches[b].candidates.size() != 7) ++b;
      EXPECT_EQ(e.batches[b].p.vec(), a.P.vec());
      const auto want = knn_initial_mean(before, a.P, 4);
      EXPECT_EQ(e.batches[b].candidates.back().to_array(), want) << "point " << i;
      ++b;
    }
  }
  EXPECT_EQ(e.batches[0].candidates.back().to_array(), baseline_theta().to_array());
}

// Scored over P's neighbours (GridSettings::offsets): only the candidates that walk P are run on
// them, and a point's E is the worst of its references for its θ.
TEST(GridOptimizer, NeighboursRunOnlyForWhatWalksPAndTheWorstCounts) {
  GridSettings s = test_settings();
  s.offsets = {{0.0, 0.0, 0.02}, {0.0, -0.02, 0.0}};
  SyntheticEvaluator e;
  GridOptimizer g(s, test_identity());
  const ParamTable t = run_all(g, e);
  int neighbour_batches = 0;
  for (size_t b = 0; b < e.batches.size(); ++b) {
    const SyntheticEvaluator::Batch& at_p = e.batches[b];
    SyntheticEvaluator fresh;
    const std::vector<double> E = fresh.evaluate(at_p.p, at_p.candidates);
    const long walking = std::count_if(E.begin(), E.end(), [](double x) { return x <= 3000.0; });
    if (walking == 0) continue;
    // the next two batches are the neighbours', with the walkers alone
    ASSERT_LT(b + 2, e.batches.size());
    for (int k = 1; k <= 2; ++k) {
      EXPECT_EQ(static_cast<long>(e.batches[b + k].candidates.size()), walking);
      EXPECT_NEAR((e.batches[b + k].p.vec() - at_p.p.vec()).norm(), 0.02, 1e-12);
    }
    b += 2;
    ++neighbour_batches;
  }
  EXPECT_GT(neighbour_batches, 0);
  SyntheticEvaluator fresh;
  for (const TablePoint& p : t.points) {
    double worst = fresh.evaluate(p.effective_P, {p.theta})[0];
    for (const ModulationParams& o : s.offsets)
      worst = std::max(worst, fresh.evaluate({p.effective_P.x + o.x, p.effective_P.y + o.y,
                                              p.effective_P.z + o.z},
                                             {p.theta})[0]);
    EXPECT_DOUBLE_EQ(p.E, worst);
  }
  EXPECT_EQ(to_json(s)["offsets"].size(), 2u);
  EXPECT_FALSE(to_json(test_settings()).contains("offsets"));
}

// keep_successful_start: a stage whose start θ succeeds keeps it; here the baseline walks
// everywhere within reach, so every point keeps it, where the paper's rule takes a sample.
TEST(GridOptimizer, AStartThatSucceedsIsKept) {
  GridSettings s = test_settings();
  s.success_E = 2000.0;
  s.keep_successful_start = true;
  SyntheticEvaluator e;
  GridOptimizer g(s, test_identity());
  // the baseline in the gains' box [0, 3]
  std::array<double, Theta::kSize> start = baseline_theta().to_array();
  for (double& v : start) v = std::clamp(v, s.theta_lower, s.theta_upper);
  for (const TablePoint& p : run_all(g, e).points) {
    // the k1 neighbours' mean of equal θ: equal but for rounding
    for (int i = 0; i < Theta::kSize; ++i)
      EXPECT_NEAR(p.theta.to_array()[i], start[i], 1e-12) << p.grid_index;
    EXPECT_TRUE(p.success);
  }
  s.keep_successful_start = false;
  SyntheticEvaluator e2;
  GridOptimizer paper(s, test_identity());
  EXPECT_NE(run_all(paper, e2).points[0].theta.to_array(), start);
}

// Under a θ file's controller (kw optimize --theta): the first point starts at the file's gains,
// the table carries the whole controller block, and the settings name both, so a resume under
// another controller or start is refused.
TEST(GridOptimizer, RunsUnderAThetaFilesControllerFromItsGains) {
  GridSettings s = test_settings();
  Theta start = baseline_theta();
  start.swing_height_pos = 0.45;
  start.stance_pos = 0.8;
  s.start_theta = start.to_array();
  s.controller.kt = 400.0;
  s.controller.heading_gain = 0.1;
  s.controller.early_coronal_placement = true;
  s.controller.mends = FeedforwardMends{.extension_velocity = true};
  SyntheticEvaluator e;
  GridOptimizer g(s, test_identity());
  const ParamTable t = run_all(g, e);
  EXPECT_EQ(e.batches[0].candidates.back().to_array(), start.to_array());
  // a point after the first starts from its done neighbours, not from the file
  EXPECT_EQ(knn_initial_mean({}, {0, 0, 0}, 4, s.start_theta), start.to_array());
  EXPECT_EQ(to_json(t.controller), to_json(s.controller));
  const nlohmann::json saved = to_json(s);
  EXPECT_EQ(saved["kt"], 400.0);
  EXPECT_EQ(saved["early_coronal_placement"], true);
  EXPECT_EQ(saved["start_theta"].size(), static_cast<size_t>(Theta::kSize));
  // a run from the baseline under the legacy controller saves its settings as before
  EXPECT_FALSE(to_json(test_settings()).contains("start_theta"));
  EXPECT_FALSE(to_json(test_settings()).contains("early_coronal_placement"));
}

TEST(GridOptimizer, SameSeedSameTableOtherSeedOtherTable) {
  SyntheticEvaluator e1, e2, e3;
  GridOptimizer a(test_settings(1), test_identity()), b(test_settings(1), test_identity()),
      c(test_settings(2), test_identity());
  const nlohmann::json ta = without_seconds(to_json(run_all(a, e1)));
  EXPECT_EQ(ta, without_seconds(to_json(run_all(b, e2))));
  nlohmann::json tc = without_seconds(to_json(run_all(c, e3)));
  tc["settings"] = ta["settings"];  // the seed itself
  EXPECT_NE(ta, tc);
}

// Resumed from the checkpoint of any generation, the run ends with the uninterrupted table.
TEST(GridOptimizer, ResumingFromAnyGenerationGivesTheSameTable) {
  SyntheticEvaluator e;
  GridOptimizer g(test_settings(), test_identity());
  std::vector<std::string> checkpoints;
  const nlohmann::json want = without_seconds(to_json(run_all(g, e, &checkpoints)));
  ASSERT_GT(checkpoints.size(), 100u);
  for (size_t k = 0; k < checkpoints.size(); k += 13) {
    SyntheticEvaluator r;
    GridOptimizer resumed = GridOptimizer::from_checkpoint(
        nlohmann::json::parse(checkpoints[k]), "cp.json", test_settings(), test_identity());
    EXPECT_EQ(resumed.generations(), static_cast<long>(k + 1));
    EXPECT_EQ(without_seconds(to_json(run_all(resumed, r))), want) << "checkpoint " << k;
  }
  // the final checkpoint is finished and gives the table at once
  GridOptimizer last = GridOptimizer::from_checkpoint(nlohmann::json::parse(checkpoints.back()),
                                                      "cp.json", test_settings(), test_identity());
  EXPECT_TRUE(last.done());
  EXPECT_EQ(without_seconds(to_json(last.table())), want);
}

std::string checkpoint_error(const nlohmann::json& j, const GridSettings& s = test_settings(),
                             const TableIdentity& id = test_identity()) {
  try {
    GridOptimizer::from_checkpoint(j, "cp.json", s, id);
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "cp.json");
    return e.what();
  }
  return "";
}

// A checkpoint of another run, of another version, or corrupted is refused, naming the problem.
TEST(GridOptimizer, ForeignOrCorruptedCheckpointsAreRefused) {
  SyntheticEvaluator e;
  GridOptimizer g(test_settings(), test_identity());
  for (int i = 0; i < 10; ++i) g.step(e);
  const nlohmann::json cp = g.checkpoint();
  EXPECT_EQ(checkpoint_error(cp), "");
  EXPECT_THAT(checkpoint_error(cp, test_settings(2)), HasSubstr("other settings"));
  TableIdentity other = test_identity();
  other.base_walk_hash = "1111111111111111";
  EXPECT_THAT(checkpoint_error(cp, test_settings(), other), HasSubstr("another character"));
  nlohmann::json v2 = cp;
  v2["version"] = 2;
  EXPECT_THAT(checkpoint_error(v2), HasSubstr("unsupported kw-grid-checkpoint version 2"));
  nlohmann::json flipped = cp;
  flipped["progress"]["generations"] = 11;
  EXPECT_THAT(checkpoint_error(flipped), HasSubstr("checksum mismatch"));
  // consistent checksum but an impossible state: more points done than the table holds
  nlohmann::json ahead = cp;
  ahead["progress"]["position"] = 7;
  add_checksum(ahead);
  EXPECT_THAT(checkpoint_error(ahead), HasSubstr("progress.position"));
  nlohmann::json broken_cma = cp;
  broken_cma["progress"]["running_stage"]["cmaes"]["version"] = 9;
  add_checksum(broken_cma);
  EXPECT_THAT(checkpoint_error(broken_cma), HasSubstr("progress.running_stage.cmaes"));
  EXPECT_THAT(checkpoint_error(to_json(g.table())), HasSubstr("not a \"kw-grid-checkpoint\""));
}

// The file reader refuses a truncated file (a crash mid-write cannot do that, but a copy can).
TEST(GridOptimizer, TruncatedCheckpointFileIsRefused) {
  SyntheticEvaluator e;
  GridOptimizer g(test_settings(), test_identity());
  g.step(e);
  const auto dir = std::filesystem::temp_directory_path() /
                   ("kw_grid_optimizer_test_" + std::to_string(::getpid()));
  const std::string path = (dir / "cp.json").string();
  write_grid_checkpoint(path, g.checkpoint());
  EXPECT_NO_THROW(read_grid_checkpoint(path));
  const std::string text = g.checkpoint().dump();
  std::ofstream(path, std::ios::binary) << text.substr(0, text.size() - 40);
  try {
    read_grid_checkpoint(path);
    ADD_FAILURE() << "accepted a truncated checkpoint";
  } catch (const InputError& err) {
    EXPECT_THAT(err.what(), HasSubstr("not valid JSON"));
    EXPECT_EQ(err.source(), path);
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace kw

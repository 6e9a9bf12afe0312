#include "report/stage_summary.h"

#include <gtest/gtest.h>

#include "params/test_table.h"

namespace kw {
namespace {

// A table in which the first point failed twice before succeeding at P·0.8², the second once.
ParamTable table_with_retries() {
  ParamTable t = test::make_test_table();
  t.points.resize(4);
  auto fail = [](int stage, double seconds) {
    return PointAttempt{stage, {}, 9000.0, false, 40, 961, seconds};
  };
  TablePoint& a = t.points[0];
  a.attempts = {fail(0, 3600.0), fail(1, 1800.0), {2, {}, 500.0, true, 10, 241, 900.0}};
  a.stage = 2, a.iterations = 90, a.evaluations = 961 * 2 + 241, a.seconds = 6300.0;
  TablePoint& b = t.points[1];
  b.attempts = {fail(0, 360.0), {1, {}, 700.0, true, 20, 481, 360.0}};
  b.stage = 1, b.iterations = 60, b.evaluations = 961 + 481, b.seconds = 720.0;
  return t;
}

TEST(StageSummary, CountsEachStageOfEveryPoint) {
  const ParamTable t = table_with_retries();
  const RunSummary s = summarise_run(t);
  EXPECT_EQ(s.grid_points, 45);
  EXPECT_EQ(s.points_done, 4);
  EXPECT_EQ(s.successes, 4);
  EXPECT_EQ(s.initial_successes, 2);  // points 2 and 3
  ASSERT_EQ(s.stages.size(), 3u);
  EXPECT_EQ(s.stages[0].points, 4);
  EXPECT_EQ(s.stages[0].successes, 2);
  EXPECT_EQ(s.stages[1].points, 2);
  EXPECT_EQ(s.stages[1].successes, 1);
  EXPECT_EQ(s.stages[2].points, 1);
  EXPECT_EQ(s.stages[2].successes, 1);
  EXPECT_NEAR(s.stages[1].hours, 0.5 + 0.1, 1e-12);
  EXPECT_NEAR(s.stages[1].mean_iterations, 30.0, 1e-12);
  EXPECT_EQ(s.stages[2].evaluations, 241);
  long evaluations = 0;
  for (const TablePoint& p : t.points) evaluations += p.evaluations;
  EXPECT_EQ(s.evaluations, evaluations);
}

// A robustness pass's attempt (optimize/robustness_pass.h) is not a stage of the grid search.
TEST(StageSummary, RobustnessPassAttemptsAreNotStages) {
  ParamTable t = table_with_retries();
  PointAttempt pass{2, {}, 400.0, true, 25, 2401, 500.0};
  pass.robustness_pass = true;
  t.points[0].attempts.push_back(pass);
  const RunSummary s = summarise_run(t);
  ASSERT_EQ(s.stages.size(), 3u);
  EXPECT_EQ(s.stages[2].points, 1);
  EXPECT_EQ(s.stages[2].evaluations, 241);
  EXPECT_EQ(summarise_run(table_with_retries()).evaluations, s.evaluations);
}

TEST(StageSummary, MarkdownHasOneRowPerStageAndTheTotal) {
  const std::string md = stage_table_markdown(summarise_run(table_with_retries()));
  EXPECT_NE(md.find("| initial points | 2 / 4 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| scaled by 0.8 | 1 / 2 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| scaled by 0.8^2 | 1 / 1 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| all | 4 / 4 points done (grid: 45)"), std::string::npos) << md;
}

TEST(StageSummary, EmptyTableHasNoStages) {
  ParamTable t = test::make_test_table();
  t.points.clear();
  const RunSummary s = summarise_run(t);
  EXPECT_EQ(s.points_done, 0);
  EXPECT_TRUE(s.stages.empty());
  EXPECT_EQ(to_json(s)["initial_stage_successes"], 0);
}

}  // namespace
}  // namespace kw

#include "robustness/training_suite.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "character/character.h"
#include "motion/retarget.h"
#include "params/controller_block.h"
#include "params/theta_file.h"
#include "performer/performance_script.h"
#include "robustness/suite_cases.h"
#include "support/suite_world.h"
#include "support/test_data.h"

namespace kw {
namespace {

// a 40 s walk, 6 offsets, 8 pushes, 2 frictions; none of them a case of the standard suite, so
// that suite stays a test of what tuning on these did not see
TEST(TrainingSuite, SeventeenCasesNoneOfTheStandardSuite) {
  const std::vector<SuiteCase> cases = training_suite_cases();
  ASSERT_EQ(cases.size(), 17u);
  std::set<std::string> standard;
  for (const SuiteCase& c : make_suite_cases(default_suite_config())) standard.insert(c.name);
  int walks = 0, offsets = 0, pushes = 0, contacts = 0;
  for (const SuiteCase& c : cases) {
    EXPECT_EQ(standard.count(c.name), 0u) << c.name;
    if (c.group == "base") {
      ++walks;
      EXPECT_EQ(c.length_s, 40.0);
    }
    offsets += c.group == "offset";
    pushes += c.group == "push";
    contacts += c.group == "contact";
  }
  EXPECT_EQ(walks, 1);
  EXPECT_EQ(offsets, 6);
  EXPECT_EQ(pushes, 8);
  EXPECT_EQ(contacts, 2);
}

// harder pushes for a θ that already walks the default ones: each force in each direction at each
// phase, still none of them a standard case
TEST(TrainingSuite, HarderPushesAreEachForceAtEachPhaseInEachDirection) {
  const std::vector<SuiteCase> cases =
      training_suite_cases({{150.0, 250.0}, {0.1, 0.35, 0.6, 0.85}});
  ASSERT_EQ(cases.size(), 1u + 6u + 2u * 4u * 4u + 2u);
  std::set<std::string> standard;
  for (const SuiteCase& c : make_suite_cases(default_suite_config())) standard.insert(c.name);
  std::set<std::string> names;
  for (const SuiteCase& c : cases) {
    EXPECT_EQ(standard.count(c.name), 0u) << c.name;
    names.insert(c.name);
  }
  EXPECT_EQ(names.size(), cases.size());
  EXPECT_EQ(names.count("push_left_250N_phase0.85"), 1u);
  EXPECT_EQ(names.count("push_back_150N_phase0.35"), 1u);
}

// crouched walks (a person's knee bend in live play): the reference lowered by each, 8 s
TEST(TrainingSuite, CrouchesAreLoweredReferences) {
  const std::vector<SuiteCase> cases = training_suite_cases({}, {0.06, 0.12});
  ASSERT_EQ(cases.size(), 19u);
  const SuiteCase& deep = cases.back();
  EXPECT_EQ(deep.name, "crouch_12cm");
  EXPECT_EQ(deep.group, "offset");
  EXPECT_EQ(deep.kind, CaseKind::kWalk);
  EXPECT_EQ(deep.length_s, 8.0);
  EXPECT_EQ(deep.p_offset.x, 0.0);
  EXPECT_EQ(deep.p_offset.y, -0.12);
  EXPECT_EQ(deep.p_offset.z, 0.0);
  EXPECT_EQ(cases[cases.size() - 2].name, "crouch_6cm");
}

// cases[from..] are 15 s scripted performances in memory, none a standard case, the knees copied
// or not
void expect_scripted_performances(const std::vector<SuiteCase>& cases, size_t from,
                                  bool knee_bend) {
  std::set<std::string> standard;
  for (const SuiteCase& c : make_suite_cases(default_suite_config())) standard.insert(c.name);
  for (size_t i = from; i < cases.size(); ++i) {
    const SuiteCase& c = cases[i];
    EXPECT_EQ(standard.count(c.name), 0u) << c.name;
    EXPECT_EQ(c.kind, CaseKind::kPerformance);
    EXPECT_EQ(c.group, "upper_body");
    EXPECT_TRUE(c.performance_file.empty());
    ASSERT_TRUE(c.performance);
    EXPECT_NEAR(c.length_s, 15.0, 0.05) << c.name;
    EXPECT_EQ(c.knee_bend, knee_bend) << c.name;
  }
}

// a leaning person drives the upper body (live play's path), three variants in memory, none a
// standard case: the suite's mixed performance stays a test
TEST(TrainingSuite, LeansDriveTheUpperBodyAndAreNotTheSuitesRoutine) {
  const std::vector<SuiteCase> cases = training_suite_cases({}, {}, true);
  ASSERT_EQ(cases.size(), 20u);
  expect_scripted_performances(cases, 17, false);
  // as written, mirrored x 1.15, x 1.3: the first sideways lean goes right, then left when mirrored
  const auto plain = training_lean_keys(), mirrored = training_lean_keys(1.15, true);
  ASSERT_EQ(plain.size(), mirrored.size());
  EXPECT_EQ(plain[2].lean_left, -18.0);
  EXPECT_NEAR(mirrored[2].lean_left, 18.0 * 1.15, 1e-12);
  EXPECT_NEAR(mirrored[6].lean_forward, 15.0 * 1.15, 1e-12);
  EXPECT_EQ(mirrored[8].arm_raise_right, 60.0);
  EXPECT_EQ(mirrored[8].arm_raise_left, 0.0);
  EXPECT_EQ(training_suite_cases().size(), 17u);  // off unless asked for
}

// a person bending their knees under way: two variants in memory with the knees copied, sinking
// as deep as the suite's routine (15 cm) and deeper, not the suite's routine
TEST(TrainingSuite, SquatsCopyTheKneesAndAreNotTheSuitesRoutine) {
  const std::vector<SuiteCase> cases = training_suite_cases({}, {}, false, true);
  ASSERT_EQ(cases.size(), 19u);
  expect_scripted_performances(cases, 17, true);
  double deepest = 0.0, deepest_scaled = 0.0;
  for (const PerformanceKey& k : training_squat_keys()) deepest = std::max(deepest, k.pelvis_drop);
  for (const PerformanceKey& k : training_squat_keys(1.15))
    deepest_scaled = std::max(deepest_scaled, k.pelvis_drop);
  EXPECT_DOUBLE_EQ(deepest, 0.15);
  EXPECT_NEAR(deepest_scaled, 0.1725, 1e-12);
  EXPECT_EQ(training_squat_keys().front().pelvis_drop, 0.0);  // the calibration stand
  EXPECT_EQ(training_squat_keys().back().pelvis_drop, 0.0);
}

// a performance case in memory runs with the tuner's candidate θ, not the world's
TEST(TrainingSuite, APerformanceCaseWalksWithTheCandidate) {
  // the shipped default, its controller and its base walk (the old baseline at Kt 120 falls with
  // any live upper body within seconds)
  SuiteWorld w = test::default_suite_world();
  const ThetaFile shipped = read_theta_file(test::project_data("theta/default.json"));
  auto perf = std::make_shared<Performance>();
  PerformanceKey still, lean;
  lean.t = 1.5;
  lean.lean_forward = 5.0;
  still.t = 4.5;
  perf->frames = render_performance_keys(w.skeleton, {PerformanceKey{}, lean, still});
  SuiteCase c;
  c.name = "lean";
  c.group = "upper_body";
  c.kind = CaseKind::kPerformance;
  c.performance = perf;
  const Theta zero = Theta::from_array({});
  const CaseResult walked = run_suite_case(w, c, &shipped.theta);
  EXPECT_FALSE(walked.fell) << walked.fall_reason;
  EXPECT_NEAR(walked.walked_s, 4.5, 0.1);
  EXPECT_FALSE(walked.stalled);  // the live loop walks on at the reference's pace
  EXPECT_GT(walked.pace, 0.75);
  // every gain zero falls: the two runs differ by their candidate alone
  EXPECT_TRUE(run_suite_case(w, c, &zero).fell);
}

TEST(TrainingSuite, AFallScoresOverAThousandAWalkedCaseNothing) {
  SuiteWorld w = test::base_walk_suite_world();
  SuiteCase walk;
  walk.name = "walk";
  walk.group = "base";
  walk.length_s = 2.0;
  // the baseline walks its own reference; every gain zero falls within ~2 s, before 4
  EXPECT_EQ(training_suite_score(w, {walk}, baseline_theta()), 0.0);
  walk.length_s = 4.0;
  const double fell = training_suite_score(w, {walk}, Theta::from_array({}));
  EXPECT_GT(fell, 1000.0);
  EXPECT_LT(fell, 2000.0);
  // the plain walk's peak torque above a bound scores 5 per N·m, under it nothing
  walk.length_s = 2.0;
  const Theta baseline = baseline_theta();
  const double peak = run_suite_case(w, walk, &baseline).peak_torque_nm;
  ASSERT_GT(peak, 100.0);
  EXPECT_NEAR(training_suite_score(w, {walk}, baseline_theta(), 100.0),
              kPeakTorqueScore * (peak - 100.0), 1e-9);
  EXPECT_EQ(training_suite_score(w, {walk}, baseline_theta(), peak + 1.0), 0.0);
}

}  // namespace
}  // namespace kw

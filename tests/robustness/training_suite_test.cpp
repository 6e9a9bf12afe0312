#include "robustness/training_suite.h"

#include <gtest/gtest.h>

#include <set>

#include "character/character.h"
#include "motion/retarget.h"
#include "robustness/suite_cases.h"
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

TEST(TrainingSuite, AFallScoresOverAThousandAWalkedCaseNothing) {
  SuiteWorld w;
  w.skeleton = make_character();
  w.model = load_model(make_mjcf(w.skeleton, w.world));
  w.base_walk = load_motion_bvh(w.skeleton, test::project_data("base_walk.bvh"));
  w.reference = std::make_shared<const ReferenceMotion>(w.skeleton, w.base_walk);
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

#include "robustness/robustness_suite.h"

#include <cmath>

#include <gtest/gtest.h>

#include "character/character.h"
#include "motion/retarget.h"
#include "support/suite_world.h"
#include "support/test_data.h"

namespace kw {
namespace {

const SuiteWorld& world() {
  static const SuiteWorld w = test::default_suite_world();
  return w;
}

SuiteCase walk_case(const std::string& name, double seconds) {
  SuiteCase c;
  c.name = name;
  c.group = "base";
  c.length_s = seconds;
  return c;
}

SuiteCase push_case(const std::string& direction, const Vec3& heading, double force, double phase) {
  SuiteCase c;
  c.name = "push_" + direction;
  c.group = "push";
  c.kind = CaseKind::kPush;
  c.push = {direction, heading, force, 0.2, phase, 1.0, 2.0, 1.0};
  c.length_s = 2.2;
  return c;
}

// A few short cases: a plain walk, a harmless and an absurd push, a stiffer floor, a still
// upper body and a reference file that is not there.
std::vector<SuiteCase> tiny_suite() {
  std::vector<SuiteCase> cases = {walk_case("walk", 1.5),
                                  push_case("left", Vec3(0, 1, 0), 1.0, 0.5),
                                  push_case("back", Vec3(-1, 0, 0), 5000.0, 0.0)};
  SuiteCase stiff = walk_case("stiffness_x2", 1.0);
  stiff.group = "contact";
  stiff.stiffness_factor = 2.0;
  cases.push_back(stiff);
  SuiteCase still = walk_case("upper_body_still", 1.0);
  still.group = "upper_body";
  still.kind = CaseKind::kStillUpperBody;
  cases.push_back(still);
  SuiteCase absent = walk_case("absent_reference", 1.0);
  absent.group = "reference";
  absent.kind = CaseKind::kOtherReference;
  absent.reference_file = "/nonexistent/walk.bvh";
  cases.push_back(absent);
  return cases;
}

const SuiteSummary& tiny_result() {
  static const SuiteSummary s = run_suite(world(), tiny_suite(), 2);
  return s;
}

// An absurd push makes the walk fall, and the suite counts it; the others walk.
TEST(RobustnessSuite, CountsFallsWalksAndSkips) {
  const SuiteSummary& s = tiny_result();
  ASSERT_EQ(s.results.size(), 6u);
  EXPECT_EQ(s.cases, 6);
  EXPECT_EQ(s.walked, 4);
  EXPECT_EQ(s.fell, 1);
  EXPECT_EQ(s.skipped, 1);
  const CaseResult& pushed = s.results[2];
  EXPECT_TRUE(pushed.fell);
  EXPECT_FALSE(pushed.fall_reason.empty());
  EXPECT_GE(pushed.push_start_s, 1.0);  // not before the settle time
  EXPECT_LT(pushed.walked_s, pushed.length_s);
  // the harmless push came at its phase and the walk went on for the push and 1 s after it
  const CaseResult& nudged = s.results[1];
  EXPECT_FALSE(nudged.fell) << nudged.fall_reason;
  EXPECT_GE(nudged.push_start_s, 1.0);
  EXPECT_LT(nudged.push_start_s, 3.0);
  EXPECT_NEAR(nudged.walked_s, nudged.push_start_s + 1.2, 1.0 / 30.0 + 1e-9);
  // the survived push is the direction's max, the fallen one's is 0
  EXPECT_EQ(s.max_push_n.at("left"), 1.0);
  EXPECT_EQ(s.max_push_n.at("back"), 0.0);
  EXPECT_EQ(s.max_push_n.at("forward"), 0.0);
  EXPECT_TRUE(s.results[5].skipped);
  EXPECT_NE(s.results[5].skip_reason.find("/nonexistent/walk.bvh"), std::string::npos);
  EXPECT_EQ(s.stalled, 0);
}

// A walk that does not fall goes about as far as its reference in the same time, along its own
// heading; it has not turned round
TEST(RobustnessSuite, AWalkKeepsItsReferencesPace) {
  const SuiteSummary& s = tiny_result();
  for (int i : {0, 1, 3, 4}) {
    const CaseResult& r = s.results[i];
    EXPECT_FALSE(r.stalled) << r.name;
    EXPECT_NEAR(r.pace, 1.0, 0.25) << r.name;
    EXPECT_GT(r.distance_m, kMinPace * 1.2 * r.walked_s) << r.name;  // the base walk: ~1.2 m/s
    EXPECT_LT(std::abs(r.heading_change_rad), 0.5) << r.name;
  }
}

// A case that stood or marched on the spot (under kMinPace) has not walked: it counts apart, and
// a push it "survived" that way is not survived
TEST(RobustnessSuite, AStalledCaseHasNotWalked) {
  std::vector<SuiteCase> cases = {walk_case("walk", 10.0), walk_case("march", 10.0)};
  std::vector<CaseResult> results(2);
  results[0].pace = 0.97;
  results[1].pace = 0.2;
  results[1].stalled = true;
  for (double phase : {0.0, 0.5}) {
    cases.push_back(push_case("left", Vec3(0, 1, 0), 50.0, phase));
    CaseResult r;
    r.group = "push";
    r.push_start_s = 3.0;
    r.stalled = phase > 0.0;
    results.push_back(r);
  }
  const SuiteSummary s = summarize(results, cases);
  EXPECT_EQ(s.walked, 2);
  EXPECT_EQ(s.stalled, 2);
  EXPECT_EQ(s.fell, 0);
  EXPECT_EQ(s.max_push_n.at("left"), 0.0);
  const nlohmann::json j = suite_json(s);
  EXPECT_EQ(j["stalled"], 2);
  EXPECT_EQ(j["case_results"][1]["stalled"], true);
  EXPECT_EQ(j["case_results"][1]["pace"], 0.2);
}

// Torque figures: the peak is the largest per-step maximum, the p99 at most that, both positive
// for a walk; the plain walk ran all its 900 Hz steps.
TEST(RobustnessSuite, TorqueFiguresPerStep) {
  const SuiteSummary& s = tiny_result();
  const CaseResult& walk = s.results[0];
  EXPECT_NEAR(walk.walked_s, 1.5, 1e-9);
  EXPECT_EQ(walk.step_torques.size(), 1350u);
  EXPECT_GT(walk.p99_torque_nm, 0.0);
  EXPECT_LE(walk.p99_torque_nm, walk.peak_torque_nm);
  double peak = 0.0;
  for (const CaseResult& r : s.results) peak = std::max(peak, r.peak_torque_nm);
  EXPECT_EQ(s.peak_torque_nm, peak);
  EXPECT_LE(s.p99_torque_nm, s.peak_torque_nm);
}

// Same inputs, same results, whatever the thread count.
TEST(RobustnessSuite, Deterministic) {
  const SuiteSummary again = run_suite(world(), tiny_suite(), 1);
  nlohmann::json a = suite_json(tiny_result()), b = suite_json(again);
  for (nlohmann::json* j : {&a, &b}) {
    j->erase("seconds");
    j->erase("threads");
  }
  EXPECT_EQ(a.dump(), b.dump());
}

// The JSON summary has the fields docs/walking.md lists.
TEST(RobustnessSuite, JsonHasTheFields) {
  const nlohmann::json j = suite_json(tiny_result());
  for (const char* f : {"cases", "walked", "fell", "stalled", "skipped", "max_push_N",
                        "peak_torque_nm", "p99_torque_nm", "walked_peak_torque_nm",
                        "walked_p99_torque_nm", "torque_limit_hits", "seconds", "case_results"})
    EXPECT_TRUE(j.contains(f)) << f;
  for (const char* d : {"forward", "back", "left", "right"})
    EXPECT_TRUE(j["max_push_N"].contains(d)) << d;
  ASSERT_EQ(j["case_results"].size(), 6u);
  for (const char* f : {"name", "group", "length_s", "walked_s", "fell", "fall_reason",
                        "peak_torque_nm", "p99_torque_nm", "torque_limit_hits", "distance_m",
                        "pace", "heading_change_rad", "stalled"})
    EXPECT_TRUE(j["case_results"][0].contains(f)) << f;
  EXPECT_TRUE(j["case_results"][2].contains("push_start_s"));
  EXPECT_EQ(j["case_results"][5]["skipped"], true);
}

// max_push_N needs a force and every smaller one survived at every phase.
TEST(RobustnessSuite, MaxPushNeedsEverySmallerForceAtEveryPhase) {
  std::vector<SuiteCase> cases;
  std::vector<CaseResult> results;
  // forward: 50 N at both phases, 100 N falls at one, 200 N survives both; left: 50 N falls
  const auto add = [&](const std::string& d, double force, double phase, bool fell) {
    cases.push_back(push_case(d, Vec3(1, 0, 0), force, phase));
    CaseResult r;
    r.group = "push";
    r.fell = fell;
    r.push_start_s = 3.0;
    results.push_back(r);
  };
  for (double phase : {0.0, 0.5}) {
    add("forward", 50.0, phase, false);
    add("forward", 100.0, phase, phase > 0.0);
    add("forward", 200.0, phase, false);
    add("left", 50.0, phase, phase == 0.0);
    add("right", 50.0, phase, false);
  }
  const SuiteSummary s = summarize(results, cases);
  EXPECT_EQ(s.max_push_n.at("forward"), 50.0);
  EXPECT_EQ(s.max_push_n.at("left"), 0.0);
  EXPECT_EQ(s.max_push_n.at("right"), 50.0);
  EXPECT_EQ(s.max_push_n.at("back"), 0.0);  // none listed
  EXPECT_EQ(s.fell, 2);
  EXPECT_EQ(s.walked, 8);
}

// issue 17's sideways pushes: the shipped default survives 200 N x 0.2 s to the left and to the
// right at every phase of the step (it fell at two before the soles' contact patches resisted
// spin: the stance foot turned on the floor and the walk with it, docs/walking.md)
TEST(RobustnessSuite, TheDefaultSurvivesSidewaysPushesOf200NAtEveryPhase) {
  static const SuiteWorld w = test::default_suite_world();
  SuiteConfig config = default_suite_config();
  config.push_forces_n = {200.0};
  std::vector<SuiteCase> cases;
  for (const SuiteCase& c : make_suite_cases(config))
    if (c.kind == CaseKind::kPush && (c.push.direction == "left" || c.push.direction == "right"))
      cases.push_back(c);
  ASSERT_EQ(cases.size(), 8u);
  const SuiteSummary s = run_suite(w, cases, 2);
  for (const CaseResult& r : s.results) EXPECT_FALSE(r.fell) << r.name << ": " << r.fall_reason;
  EXPECT_EQ(s.max_push_n.at("left"), 200.0);
  EXPECT_EQ(s.max_push_n.at("right"), 200.0);
}

}  // namespace
}  // namespace kw

#include "robustness/suite_cases.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>

namespace kw {
namespace {

int count_group(const std::vector<SuiteCase>& cases, const std::string& group) {
  return static_cast<int>(std::count_if(cases.begin(), cases.end(),
                                        [&](const SuiteCase& c) { return c.group == group; }));
}

// The standard suite is the one issue 16 specifies, 1 + 18 + 64 + 5 + 2 + 1 cases, and the whole
// performance with its knee bend.
TEST(SuiteCases, TheStandardListHasEveryGroup) {
  const std::vector<SuiteCase> cases = make_suite_cases(default_suite_config());
  EXPECT_EQ(cases.size(), 92u);
  EXPECT_EQ(count_group(cases, "base"), 1);
  EXPECT_EQ(count_group(cases, "offset"), 18);
  EXPECT_EQ(count_group(cases, "push"), 64);
  EXPECT_EQ(count_group(cases, "contact"), 5);
  EXPECT_EQ(count_group(cases, "upper_body"), 2);
  EXPECT_EQ(count_group(cases, "performance"), 1);
  EXPECT_EQ(count_group(cases, "reference"), 1);
  std::set<std::string> names;
  for (const SuiteCase& c : cases) names.insert(c.name);
  EXPECT_EQ(names.size(), cases.size()) << "case names must be unique";
  // the long walk first, 120 s
  EXPECT_EQ(cases.front().group, "base");
  EXPECT_DOUBLE_EQ(cases.front().length_s, 120.0);
}

// Offsets: ±1 mm, ±1 cm, ±3 cm along each axis of P, one axis at a time, 20 s each.
TEST(SuiteCases, OffsetsAlongEachAxisWithBothSigns) {
  std::map<int, std::multiset<double>> by_axis;
  for (const SuiteCase& c : make_suite_cases(default_suite_config())) {
    if (c.group != "offset") continue;
    EXPECT_DOUBLE_EQ(c.length_s, 20.0);
    EXPECT_EQ(c.kind, CaseKind::kWalk);
    const double v[3] = {c.p_offset.x, c.p_offset.y, c.p_offset.z};
    int nonzero = 0;
    for (int a = 0; a < 3; ++a)
      if (v[a] != 0.0) {
        ++nonzero;
        by_axis[a].insert(v[a]);
      }
    EXPECT_EQ(nonzero, 1) << c.name;
  }
  const std::multiset<double> expected = {-0.03, -0.01, -0.001, 0.001, 0.01, 0.03};
  for (int a = 0; a < 3; ++a) EXPECT_EQ(by_axis[a], expected) << "axis " << a;
}

// Pushes: 50, 100, 200, 350 N for 0.2 s, four heading-frame directions, four step phases.
TEST(SuiteCases, PushesCoverForcesDirectionsAndPhases) {
  std::set<std::tuple<std::string, double, double>> seen;
  for (const SuiteCase& c : make_suite_cases(default_suite_config())) {
    if (c.group != "push") continue;
    EXPECT_EQ(c.kind, CaseKind::kPush);
    EXPECT_DOUBLE_EQ(c.push.duration_s, 0.2);
    EXPECT_DOUBLE_EQ(c.push.settle_s, 3.0);
    EXPECT_DOUBLE_EQ(c.push.walk_on_s, 5.0);
    seen.insert({c.push.direction, c.push.force_n, c.push.phase});
    const Vec3 d = c.push.heading_direction;
    const std::map<std::string, Vec3> expected = {{"forward", Vec3(1, 0, 0)},
                                                  {"back", Vec3(-1, 0, 0)},
                                                  {"left", Vec3(0, 1, 0)},
                                                  {"right", Vec3(0, -1, 0)}};
    ASSERT_TRUE(expected.count(c.push.direction)) << c.push.direction;
    EXPECT_TRUE(d.isApprox(expected.at(c.push.direction))) << c.name;
  }
  EXPECT_EQ(seen.size(), 64u);
  for (const std::string& d : push_directions())
    for (double f : {50.0, 100.0, 200.0, 350.0})
      for (double phase : {0.0, 0.25, 0.5, 0.75})
        EXPECT_TRUE(seen.count({d, f, phase})) << d << " " << f << " N at " << phase;
}

// Contact: friction 0.5, 0.8, 1.5 and stiffness × 0.5, × 2; upper body still and performed;
// the CMU walk.
TEST(SuiteCases, ContactUpperBodyAndReferenceCases) {
  std::multiset<double> frictions, stiffness;
  for (const SuiteCase& c : make_suite_cases(default_suite_config())) {
    if (c.group == "contact") {
      EXPECT_DOUBLE_EQ(c.length_s, 20.0);
      if (c.friction > 0.0) {
        frictions.insert(c.friction);
        EXPECT_EQ(c.stiffness_factor, 1.0);
      } else {
        stiffness.insert(c.stiffness_factor);
      }
    }
    if (c.name == "upper_body_still") {
      EXPECT_EQ(c.kind, CaseKind::kStillUpperBody);
      EXPECT_DOUBLE_EQ(c.length_s, 20.0);
    }
    if (c.name == "upper_body_performance" || c.name == "performance_knee_bend") {
      EXPECT_EQ(c.kind, CaseKind::kPerformance);
      EXPECT_NE(c.performance_file.find("performances/mixed.csv"), std::string::npos);
      EXPECT_EQ(c.knee_bend, c.name == "performance_knee_bend");
    }
    if (c.group == "reference") {
      EXPECT_EQ(c.kind, CaseKind::kOtherReference);
      EXPECT_NE(c.reference_file.find("mocap/cmu_02_01_walk.bvh"), std::string::npos);
      EXPECT_DOUBLE_EQ(c.length_s, 20.0);
    }
  }
  EXPECT_EQ(frictions, (std::multiset<double>{0.5, 0.8, 1.5}));
  EXPECT_EQ(stiffness, (std::multiset<double>{0.5, 2.0}));
}

// The config decides the list: shorter lengths and fewer forces give fewer, shorter cases.
TEST(SuiteCases, TheConfigShortensTheSuite) {
  SuiteConfig c = default_suite_config();
  c.base_seconds = 2.0;
  c.offset_magnitudes_m = {0.01};
  c.push_forces_n = {100.0};
  c.push_phases = {0.5};
  const std::vector<SuiteCase> cases = make_suite_cases(c);
  EXPECT_EQ(count_group(cases, "offset"), 6);
  EXPECT_EQ(count_group(cases, "push"), 4);
  EXPECT_DOUBLE_EQ(cases.front().length_s, 2.0);
}

}  // namespace
}  // namespace kw

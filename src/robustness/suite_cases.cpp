#include "robustness/suite_cases.h"

#include <cmath>
#include <cstdio>

namespace kw {
namespace {

// "1mm", "1cm", "3cm": the offsets' names in the units people say them in
std::string length_name(double m) {
  char text[32];
  if (m < 0.01 - 1e-12)
    std::snprintf(text, sizeof text, "%gmm", m * 1000.0);
  else
    std::snprintf(text, sizeof text, "%gcm", m * 100.0);
  return text;
}

std::string number_name(double v, const char* format) {
  char text[32];
  std::snprintf(text, sizeof text, format, v);
  return text;
}

}  // namespace

SuiteConfig default_suite_config() {
  SuiteConfig c;
  c.performance_file = std::string(KW_DATA_DIR) + "/performances/mixed.csv";
  c.cmu_reference_file = std::string(KW_SHARED_DATA_DIR) + "/mocap/cmu_02_01_walk.bvh";
  return c;
}

const std::vector<std::string>& push_directions() {
  static const std::vector<std::string> names = {"forward", "back", "left", "right"};
  return names;
}

std::vector<SuiteCase> make_suite_cases(const SuiteConfig& c) {
  std::vector<SuiteCase> cases;
  const auto add = [&](std::string name, std::string group, double seconds) -> SuiteCase& {
    SuiteCase s;
    s.name = std::move(name);
    s.group = std::move(group);
    s.length_s = seconds;
    cases.push_back(std::move(s));
    return cases.back();
  };

  add("base", "base", c.base_seconds);

  // P_x lateral, P_y vertical (the modulation lowers the pelvis by |P_y|, so ± give the same
  // reference; with a table the blend's θ differs), P_z sagittal
  const char* axes = "xyz";
  for (int axis = 0; axis < 3; ++axis)
    for (double sign : {-1.0, 1.0})
      for (double m : c.offset_magnitudes_m) {
        SuiteCase& s =
            add(std::string("offset_") + axes[axis] + (sign < 0 ? "-" : "+") + length_name(m),
                "offset", c.offset_seconds);
        double* p[3] = {&s.p_offset.x, &s.p_offset.y, &s.p_offset.z};
        *p[axis] = sign * m;
      }

  const Vec3 heading[4] = {Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(0, 1, 0), Vec3(0, -1, 0)};
  for (int d = 0; d < 4; ++d)
    for (double f : c.push_forces_n)
      for (double phase : c.push_phases) {
        SuiteCase& s = add("push_" + push_directions()[d] + "_" + number_name(f, "%gN") + "_phase" +
                               number_name(phase, "%.2f"),
                           "push", c.push_settle_s + c.push_duration_s + c.push_walk_on_s);
        s.kind = CaseKind::kPush;
        s.push = {push_directions()[d], heading[d],      f,
                  c.push_duration_s,    phase,           c.push_settle_s,
                  c.push_max_wait_s,    c.push_walk_on_s};
      }

  for (double mu : c.frictions)
    add("friction_" + number_name(mu, "%g"), "contact", c.contact_seconds).friction = mu;
  for (double k : c.stiffness_factors)
    add("stiffness_x" + number_name(k, "%g"), "contact", c.contact_seconds).stiffness_factor = k;

  add("upper_body_still", "upper_body", c.still_upper_body_seconds).kind =
      CaseKind::kStillUpperBody;
  // the person's trunk and arms (issue 16: "the upper body driven by" the performance), then the
  // whole performance as live play copies it, the knee bend too
  SuiteCase& play = add("upper_body_performance", "upper_body", 0.0);  // the file's length
  play.kind = CaseKind::kPerformance;
  play.performance_file = c.performance_file;
  SuiteCase& knees = add("performance_knee_bend", "performance", 0.0);
  knees.kind = CaseKind::kPerformance;
  knees.performance_file = c.performance_file;
  knees.knee_bend = true;

  SuiteCase& cmu = add("cmu_walk", "reference", c.cmu_seconds);
  cmu.kind = CaseKind::kOtherReference;
  cmu.reference_file = c.cmu_reference_file;
  return cases;
}

}  // namespace kw

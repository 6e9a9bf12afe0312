#include "robustness/robustness_suite.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "optimize/parallel_evaluation.h"
#include "robustness/step_torques.h"

namespace kw {

SuiteSummary run_suite(const SuiteWorld& world, const std::vector<SuiteCase>& cases, int threads) {
  const auto start = std::chrono::steady_clock::now();
  const int n = resolve_thread_count(threads);
  std::vector<CaseResult> results(cases.size());
  parallel_for(static_cast<int>(cases.size()), n,
               [&](int i) { results[i] = run_suite_case(world, cases[i]); });
  SuiteSummary s = summarize(std::move(results), cases);
  s.threads = n;
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return s;
}

SuiteSummary summarize(std::vector<CaseResult> results, const std::vector<SuiteCase>& cases) {
  if (results.size() != cases.size())
    throw std::invalid_argument("summarize: one result per case is needed");
  SuiteSummary s;
  s.cases = static_cast<int>(results.size());
  std::vector<double> steps, walked_steps;
  for (const CaseResult& r : results) {
    if (r.skipped) {
      ++s.skipped;
    } else if (r.fell) {
      ++s.fell;
    } else if (r.stalled) {
      ++s.stalled;
    } else {
      ++s.walked;
      s.walked_peak_torque_nm = std::max(s.walked_peak_torque_nm, r.peak_torque_nm);
      walked_steps.insert(walked_steps.end(), r.step_torques.begin(), r.step_torques.end());
    }
    s.peak_torque_nm = std::max(s.peak_torque_nm, r.peak_torque_nm);
    s.torque_limit_hits += r.torque_limit_hits;
    steps.insert(steps.end(), r.step_torques.begin(), r.step_torques.end());
  }
  s.p99_torque_nm = quantile(std::move(steps), 0.99);
  s.walked_p99_torque_nm = quantile(std::move(walked_steps), 0.99);

  // per direction and force: survived at every phase?
  std::map<std::string, std::map<double, bool>> survived;
  for (const std::string& d : push_directions()) s.max_push_n[d] = 0.0;
  for (size_t i = 0; i < cases.size(); ++i) {
    if (cases[i].kind != CaseKind::kPush) continue;
    const CasePush& p = cases[i].push;
    const bool ok = !results[i].fell && !results[i].stalled && !results[i].skipped &&
                    results[i].push_start_s >= 0.0;
    auto [it, fresh] = survived[p.direction].emplace(p.force_n, ok);
    if (!fresh) it->second = it->second && ok;
  }
  // the largest force below which nothing fell (forces ascending in the map)
  for (const auto& [direction, by_force] : survived)
    for (const auto& [force, ok] : by_force) {
      if (!ok) break;
      s.max_push_n[direction] = force;
    }
  s.results = std::move(results);
  return s;
}

nlohmann::json suite_json(const SuiteSummary& s) {
  nlohmann::json cases = nlohmann::json::array();
  for (const CaseResult& r : s.results) {
    nlohmann::json c = {{"name", r.name},
                        {"group", r.group},
                        {"length_s", r.length_s},
                        {"walked_s", r.walked_s},
                        {"fell", r.fell},
                        {"fall_reason", r.fall_reason},
                        {"skipped", r.skipped},
                        {"peak_torque_nm", r.peak_torque_nm},
                        {"p99_torque_nm", r.p99_torque_nm},
                        {"torque_limit_hits", r.torque_limit_hits},
                        {"airborne_share", r.airborne_share},
                        {"distance_m", r.distance_m},
                        {"pace", r.pace},
                        {"heading_change_rad", r.heading_change_rad},
                        {"stalled", r.stalled}};
    if (r.skipped) c["skip_reason"] = r.skip_reason;
    if (r.group == "push")
      c["push_start_s"] = r.push_start_s >= 0.0 ? nlohmann::json(r.push_start_s) : nullptr;
    cases.push_back(std::move(c));
  }
  nlohmann::json push = nlohmann::json::object();
  for (const std::string& d : push_directions())
    push[d] = s.max_push_n.count(d) ? s.max_push_n.at(d) : 0.0;
  return {{"cases", s.cases},
          {"walked", s.walked},
          {"fell", s.fell},
          {"stalled", s.stalled},
          {"skipped", s.skipped},
          {"max_push_N", push},
          {"peak_torque_nm", s.peak_torque_nm},
          {"p99_torque_nm", s.p99_torque_nm},
          {"walked_peak_torque_nm", s.walked_peak_torque_nm},
          {"walked_p99_torque_nm", s.walked_p99_torque_nm},
          {"torque_limit_hits", s.torque_limit_hits},
          {"seconds", s.seconds},
          {"threads", s.threads},
          {"case_results", cases}};
}

}  // namespace kw

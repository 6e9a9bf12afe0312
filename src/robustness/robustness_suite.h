// The standard robustness suite (issue 16; docs/walking.md, "The robustness suite"): every case of
// suite_cases.h run on threads for one walk and its controller, and the summary that later
// changes are compared by. Results do not depend on the thread count: each case is independent
// and writes its own slot.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "robustness/case_runner.h"

namespace kw {

struct SuiteSummary {
  int cases = 0;    // listed
  int walked = 0;   // ran their whole length without a fall, at kMinPace or more
  int fell = 0;     // fell (a push case whose push never came counts here too)
  int stalled = 0;  // did not fall but fell short of kMinPace (case_runner.h)
  int skipped = 0;  // not run (their file absent)
  // per push direction: the largest force such that it and every smaller force of the suite
  // were survived (walked on, at pace) at every phase; 0 when the smallest already fails
  std::map<std::string, double> max_push_n;
  // over every 900 Hz step of every case run: the largest |τ| and the 99th percentile of each
  // step's largest |τ| (step_torques.h), N m
  double peak_torque_nm = 0.0;
  double p99_torque_nm = 0.0;
  // the same over the cases that walked their whole length only (a fall ends in torques at the
  // limit, so the figures above mostly say that something fell)
  double walked_peak_torque_nm = 0.0;
  double walked_p99_torque_nm = 0.0;
  long torque_limit_hits = 0;
  double seconds = 0.0;  // wall time of the whole suite
  int threads = 0;
  std::vector<CaseResult> results;  // in the order of the cases
};

// Runs `cases` in `world` on resolve_thread_count(threads) threads.
SuiteSummary run_suite(const SuiteWorld& world, const std::vector<SuiteCase>& cases, int threads);

// The summary of finished results (everything but seconds and threads): counts, max_push_n from
// the push cases' names and forces, the pooled torque figures.
SuiteSummary summarize(std::vector<CaseResult> results, const std::vector<SuiteCase>& cases);

// {"cases", "walked", "fell", "stalled", "skipped", "max_push_N": {forward, back, left, right},
//  "peak_torque_nm", "p99_torque_nm", "walked_peak_torque_nm", "walked_p99_torque_nm",
//  "torque_limit_hits", "seconds", "threads",
//  "case_results": [{name, group, length_s, walked_s, fell, fall_reason, skipped, skip_reason,
//  peak_torque_nm, p99_torque_nm, torque_limit_hits, airborne_share, distance_m, pace,
//  heading_change_rad, stalled, push_start_s (push cases)}]}
nlohmann::json suite_json(const SuiteSummary& summary);

}  // namespace kw

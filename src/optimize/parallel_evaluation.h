// Evaluating a batch of independent candidates on several threads (docs/design.md §8: a
// generation's 24 rollouts in parallel). Each result is written to its own slot, so the values
// never depend on the thread count or on which thread ran what.
#pragma once

#include <functional>
#include <vector>

namespace kw {

// `requested` threads, or every hardware thread for requested ≤ 0
int resolve_thread_count(int requested);

// task(0), …, task(count − 1) on min(threads, count) threads, handing out indices one at a time
// so a slow rollout (a long walk) does not hold up the others. Rethrows the first exception any
// call threw once every thread has stopped.
void parallel_for(int count, int threads, const std::function<void(int)>& task);

// parallel_for collecting f(i) into slot i
std::vector<double> evaluate_in_parallel(int count, int threads,
                                         const std::function<double(int)>& f);

}  // namespace kw

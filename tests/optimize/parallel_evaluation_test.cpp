// Tests for the parallel batch evaluation (optimize/parallel_evaluation.h): results in their
// slots whatever the thread count, errors passed on.
#include "optimize/parallel_evaluation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace kw {
namespace {

TEST(ParallelEvaluation, ResultsDoNotDependOnTheThreadCount) {
  const auto f = [](int i) { return std::sin(0.1 * i) * 1000 + i; };
  const std::vector<double> one = evaluate_in_parallel(25, 1, f);
  ASSERT_EQ(one.size(), 25u);
  for (int i = 0; i < 25; ++i) EXPECT_EQ(one[i], f(i));
  for (int threads : {2, 3, 8, 64}) EXPECT_EQ(evaluate_in_parallel(25, threads, f), one);
  EXPECT_TRUE(evaluate_in_parallel(0, 4, f).empty());
}

TEST(ParallelEvaluation, AnExceptionReachesTheCaller) {
  const auto f = [](int i) -> double {
    if (i == 7) throw std::runtime_error("rollout 7 failed");
    return i;
  };
  EXPECT_THROW(evaluate_in_parallel(12, 3, f), std::runtime_error);
}

TEST(ParallelEvaluation, ThreadCountZeroMeansEveryCore) {
  EXPECT_GE(resolve_thread_count(0), 1);
  EXPECT_EQ(resolve_thread_count(3), 3);
}

}  // namespace
}  // namespace kw

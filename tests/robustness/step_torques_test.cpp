#include "robustness/step_torques.h"

#include <gtest/gtest.h>

namespace kw {
namespace {

// Nearest-rank quantiles of known lists.
TEST(StepTorques, Quantile) {
  std::vector<double> v;
  for (int i = 100; i >= 0; --i) v.push_back(i);  // 0..100, shuffled order does not matter
  EXPECT_DOUBLE_EQ(quantile(v, 0.99), 99.0);
  EXPECT_DOUBLE_EQ(quantile(v, 0.5), 50.0);
  EXPECT_DOUBLE_EQ(quantile(v, 1.0), 100.0);
  EXPECT_DOUBLE_EQ(quantile(v, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(quantile({}, 0.99), 0.0);
  EXPECT_DOUBLE_EQ(quantile({7.0}, 0.99), 7.0);
}

}  // namespace
}  // namespace kw

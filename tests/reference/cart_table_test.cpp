#include "reference/cart_table.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/conventions.h"

namespace kw {
namespace {

// one 32-frame cycle at 30 Hz advancing 1.2 m, CM at 0.9 m with a small bounce
CartTableCycle cycle_with(const std::vector<double>& cop) {
  CartTableCycle c;
  const int n = static_cast<int>(cop.size());
  c.advance = 1.2;
  c.cop = cop;
  for (int k = 0; k < n; ++k) {
    const double w = 4 * kPi * k / n;
    c.height.push_back(0.9 + 0.02 * std::cos(w));
    c.vertical_acceleration.push_back(-0.02 * std::cos(w) * std::pow(4 * kPi / (n * c.dt), 2));
    c.moment_rate.push_back(0.3 * std::sin(2 * kPi * k / n));
  }
  return c;
}

TEST(CartTable, TheSolvedPathHasTheDesiredCentreOfPressure) {
  // a COP that steps from foot to foot: flat under each foot, a ramp in double support
  std::vector<double> cop;
  for (int k = 0; k < 32; ++k) {
    const int step = k / 16, in_step = k % 16;
    cop.push_back(0.6 * step + (in_step < 3 ? 0.6 * (in_step - 3) / 3.0 : 0.0) + 0.1);
  }
  const CartTableCycle c = cycle_with(cop);
  const std::vector<double> cm = solve_cart_table(c);
  const std::vector<double> back = cart_table_cop(c, cm);
  for (int k = 0; k < 32; ++k) EXPECT_NEAR(back[k], cop[k], 1e-6) << "frame " << k;
}

TEST(CartTable, AConstantHeightDampsEachHarmonicByOnePlusHLambda) {
  // COP x = v t + a sin(w k): with h constant and no moment the CM is v t + a sin(w k) / (1 + h l)
  const int n = 32;
  CartTableCycle c;
  c.advance = 1.2;
  const double a = 0.05, h = 0.9 / kGravity;
  const double s = std::sin(kPi * 2 / n);
  const double lambda = 4 * s * s / (c.dt * c.dt);
  for (int k = 0; k < n; ++k) {
    c.cop.push_back(c.advance * k / n + a * std::sin(2 * kPi * 2 * k / n));
    c.height.push_back(0.9);
    c.vertical_acceleration.push_back(0.0);
  }
  const std::vector<double> cm = solve_cart_table(c);
  for (int k = 0; k < n; ++k)
    EXPECT_NEAR(cm[k], c.advance * k / n + a * std::sin(2 * kPi * 2 * k / n) / (1 + h * lambda),
                1e-9);
}

}  // namespace
}  // namespace kw

#include "reference/cart_table.h"

#include <cmath>

#include "core/conventions.h"

namespace kw {
namespace {

double wrapped(const std::vector<double>& x, int k, double advance) {
  const int n = static_cast<int>(x.size());
  if (k < 0) return x[k + n] - advance;
  if (k >= n) return x[k - n] + advance;
  return x[k];
}

// discrete second difference of a path that advances by `advance` per cycle, per s^2
double second_difference(const std::vector<double>& x, int k, double advance, double dt) {
  return (wrapped(x, k + 1, advance) - 2 * x[k] + wrapped(x, k - 1, advance)) / (dt * dt);
}

}  // namespace

std::vector<double> cart_table_cop(const CartTableCycle& c, const std::vector<double>& cm) {
  const int n = static_cast<int>(cm.size());
  std::vector<double> p(n);
  for (int k = 0; k < n; ++k) {
    const double support = c.vertical_acceleration[k] + kGravity;
    const double moment = c.moment_rate.empty() ? 0.0 : c.moment_rate[k];
    p[k] = cm[k] - c.height[k] * second_difference(cm, k, c.advance, c.dt) / support +
           moment / support;
  }
  return p;
}

std::vector<double> solve_cart_table(const CartTableCycle& c, const CartTableOptions& options) {
  const int n = static_cast<int>(c.cop.size());
  // h per sample, and its mean: the constant-coefficient equation is solved exactly per harmonic
  std::vector<double> h(n), q(n);
  double h_mean = 0.0;
  for (int k = 0; k < n; ++k) {
    const double support = c.vertical_acceleration[k] + kGravity;
    h[k] = c.height[k] / support;
    h_mean += h[k] / n;
    // the periodic part of the right-hand side: the steady advance taken out
    const double moment = c.moment_rate.empty() ? 0.0 : c.moment_rate[k];
    q[k] = c.cop[k] - moment / support - c.advance * k / n;
  }
  // periodic e with e - h_mean e'' = r, r's DFT divided by 1 + h_mean lambda_j, lambda_j the
  // discrete second difference's eigenvalue 4 sin^2(pi j / n) / dt^2
  const auto solve_constant = [&](const std::vector<double>& r) {
    std::vector<double> e(n, 0.0);
    for (int j = 0; j <= n / 2; ++j) {
      double a = 0.0, b = 0.0;
      for (int k = 0; k < n; ++k) {
        const double w = 2 * kPi * j * k / n;
        a += r[k] * std::cos(w);
        b += r[k] * std::sin(w);
      }
      const double scale = (j == 0 || 2 * j == n ? 1.0 : 2.0) / n;
      const double s = std::sin(kPi * j / n);
      const double gain = 1.0 / (1.0 + h_mean * 4 * s * s / (c.dt * c.dt));
      for (int k = 0; k < n; ++k) {
        const double w = 2 * kPi * j * k / n;
        e[k] += gain * scale * (a * std::cos(w) + b * std::sin(w));
      }
    }
    return e;
  };
  // the varying h: e - h_mean e'' = q + (h - h_mean) e''(previous pass)
  std::vector<double> e = solve_constant(q);
  for (int it = 0; it < options.iterations; ++it) {
    std::vector<double> r = q;
    for (int k = 0; k < n; ++k) r[k] += (h[k] - h_mean) * second_difference(e, k, 0.0, c.dt);
    e = solve_constant(r);
  }
  for (int k = 0; k < n; ++k) e[k] += c.advance * k / n;
  return e;
}

}  // namespace kw

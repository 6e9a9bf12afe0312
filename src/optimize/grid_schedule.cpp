#include "optimize/grid_schedule.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace kw {

GridDefinition paper_grid() {
  return {"paper", {0.0, 0.1, 0.2}, {-0.2, -0.1, 0.0}, {-0.2, -0.1, 0.0, 0.1, 0.2}};
}

GridDefinition smoke_grid() {
  return {"smoke", {0.0}, {0.0}, {-0.1, 0.0, 0.1}};
}

std::vector<int> schedule_order(const GridDefinition& grid) {
  std::vector<int> order(grid.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return grid.point(a).vec().norm() < grid.point(b).vec().norm();
  });
  return order;
}

std::uint64_t stage_seed(std::uint64_t seed, int position, int stage) {
  // splitmix64 of the run's seed and the (position, stage) pair
  std::uint64_t z = seed + 0x9e3779b97f4a7c15ull * (1 + static_cast<std::uint64_t>(position) * 64 +
                                                    static_cast<std::uint64_t>(stage));
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

ModulationParams stage_point(const ModulationParams& requested, double scale, int stage) {
  const double f = std::pow(scale, stage);
  return {requested.x * f, requested.y * f, requested.z * f};
}

std::array<double, Theta::kSize> knn_initial_mean(
    const std::vector<TablePoint>& done, const ModulationParams& p, int k1,
    const std::array<double, Theta::kSize>& fallback) {
  std::vector<std::pair<double, const TablePoint*>> near;
  for (const TablePoint& t : done)
    if (t.success) near.emplace_back((t.effective_P.vec() - p.vec()).norm(), &t);
  if (near.empty() || k1 < 1) return fallback;
  std::stable_sort(near.begin(), near.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  near.resize(std::min<size_t>(near.size(), static_cast<size_t>(k1)));
  std::array<double, Theta::kSize> mean{};
  for (const auto& [d, t] : near) {
    const auto v = t->theta.to_array();
    for (int i = 0; i < Theta::kSize; ++i) mean[i] += v[i] / static_cast<double>(near.size());
  }
  return mean;
}

}  // namespace kw

#include "params/idw.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace kw {

ModulationParams blend_query(const ParamTable& table, const ModulationParams& p) {
  const ModulationParams lo = table.grid.lower(), hi = table.grid.upper();
  return {std::clamp(std::abs(p.x), lo.x, hi.x), std::clamp(p.y, lo.y, hi.y),
          std::clamp(p.z, lo.z, hi.z)};
}

Theta blend_theta(const ParamTable& table, const ModulationParams& p, const IdwOptions& o) {
  const Vec3 q = blend_query(table, p).vec();
  // successful points by distance, ties in table order (stable) so the blend is deterministic
  std::vector<std::pair<double, const TablePoint*>> near;
  for (const TablePoint& t : table.points)
    if (t.success) near.emplace_back((t.effective_P.vec() - q).norm(), &t);
  if (near.empty()) throw std::invalid_argument("blend_theta: the table has no successful point");
  std::stable_sort(near.begin(), near.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  if (near.front().first <= o.exact_hit_m) return near.front().second->theta;
  near.resize(std::min<size_t>(near.size(), static_cast<size_t>(std::max(1, o.neighbours))));
  // Shepard weights w_i = d_i^-power, normalised: a convex combination of the neighbours' θ
  std::array<double, Theta::kSize> sum{};
  double weight_sum = 0.0;
  for (const auto& [d, t] : near) {
    const double w = 1.0 / std::pow(d, o.power);
    const auto v = t->theta.to_array();
    for (int i = 0; i < Theta::kSize; ++i) sum[i] += w * v[i];
    weight_sum += w;
  }
  for (double& s : sum) s /= weight_sum;
  return Theta::from_array(sum);
}

}  // namespace kw

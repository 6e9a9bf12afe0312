#include "rollout/push.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "core/error.h"
#include "core/number_list.h"

namespace kw {

bool PushSchedule::acting(double t) const {
  if (!active() || t < first_s) return false;
  const double since = std::fmod(t - first_s, every_s);
  return since < duration_s;
}

PushSchedule parse_push(const std::string& text, const Vec3& direction) {
  const bool first = std::count(text.begin(), text.end(), ',') == 3;
  const std::vector<double> v =
      parse_number_list(text, first ? 4 : 3, "--push", "FORCE_N,DURATION_S,EVERY_S[,FIRST_S]");
  if (!std::isfinite(v[0]) || std::abs(v[0]) > 1e5 || !(v[1] > 0 && v[1] < 60) ||
      !(v[2] > v[1] && v[2] < 1e4))
    throw InputError("--push", 0, "need |force| <= 1e5 N, 0 < duration < 60 s, duration < every");
  if (first && !(v[3] >= 0 && v[3] < 1e4)) throw InputError("--push", 0, "need 0 <= first < 1e4 s");
  PushSchedule p;
  p.force_n = v[0];
  p.duration_s = v[1];
  p.every_s = v[2];
  if (first) p.first_s = v[3];
  p.direction = direction.normalized();
  return p;
}

}  // namespace kw

#include "controller/theta.h"

#include <cmath>

namespace kw {

std::array<double, Theta::kSize> Theta::to_array() const {
  return {swing_vel_sag, swing_pos_sag, swing_pos_sag_faster, swing_vel_cor,    swing_pos_cor,
          stance_vel,    stance_pos,    swing_height_pos,     swing_height_vel, swing_mid_lift};
}

Theta Theta::from_array(const std::array<double, kSize>& v) {
  return Theta{v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8], v[9]};
}

const std::array<const char*, Theta::kSize>& Theta::names() {
  static const std::array<const char*, kSize> n = {"K_swp_vel_sag",
                                                   "K_swp_pos_sag",
                                                   "K_swp_pos_sag_faster",
                                                   "K_swp_vel_cor",
                                                   "K_swp_pos_cor",
                                                   "K_stb_vel",
                                                   "K_stb_pos",
                                                   "c5",
                                                   "c6",
                                                   "c_swf_mid_offset"};
  return n;
}

double Theta::norm() const {
  double s = 0.0;
  for (double x : to_array()) s += x * x;
  return std::sqrt(s);
}

nlohmann::json to_json(const Theta& theta) {
  nlohmann::json j = nlohmann::json::object();
  const auto v = theta.to_array();
  for (int i = 0; i < Theta::kSize; ++i) j[Theta::names()[i]] = v[i];
  return j;
}

Theta theta_from_json(const nlohmann::json& j, const json_fields::Where& where, bool every_gain) {
  namespace jf = json_fields;
  if (!j.is_object()) jf::fail(where, "expected an object of the ten named gains");
  auto v = baseline_theta().to_array();
  for (int i = 0; i < Theta::kSize; ++i) {
    const char* name = Theta::names()[i];
    if (every_gain || j.contains(name))
      v[i] = jf::finite_number(jf::member(j, where, name), where / name);
  }
  static_assert(Theta::kSize == 10, "name every gain below");
  const auto& n = Theta::names();
  jf::known_fields(j, where, {n[0], n[1], n[2], n[3], n[4], n[5], n[6], n[7], n[8], n[9]});
  return Theta::from_array(v);
}

}  // namespace kw

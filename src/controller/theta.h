// The ten feedback parameters θ of the walking controller (Lee, Kim & Lee 2010; Lee & Kwon 2017
// §4: "ten feedback parameters"), the quantity the optimiser tunes per grid point
// (docs/design.md §5).
#pragma once

#include <array>
#include <string>

#include <nlohmann/json.hpp>

#include "core/json_fields.h"

namespace kw {

// Defaults: the baseline θ for this character and the base walk: CMA-ES (λ 24, σ 0.3, seed 1,
// 12 generations) from the 2010 walking setting (docs/design.md §5: 0.05, 1.2, 0.05, 0.3, 0.2,
// 0.1, 0.1, 0.5, 0.02, 0.04), which itself falls within ~2 s here; E = 216 on the 20 s evaluation
// (docs/walking.md).
struct Theta {
  // swing hip (foot placement), rad per (m/s) or per m of the feedback signal
  double swing_vel_sag = 0.06738;         // K_swp_vel_sag: sagittal velocity error
  double swing_pos_sag = 1.13047;         // K_swp_pos_sag: sagittal position error, body lagging
  double swing_pos_sag_faster = 0.01598;  // K_swp_pos_sag_faster: the same, body ahead
  double swing_vel_cor = 0.61176;         // K_swp_vel_cor: coronal velocity error
  double swing_pos_cor = 0.32517;         // K_swp_pos_cor: coronal position error
  // stance ankle, rad per (m/s) or per m
  double stance_vel = 0.02487;  // K_stb_vel
  double stance_pos = 0.6267;   // K_stb_pos
  // swing-foot height: m of ankle lift per m and per (m/s) of height error, and a mid-swing lift
  double swing_height_pos = 0.29878;  // c5
  double swing_height_vel = 0.00239;  // c6
  double swing_mid_lift = 0.0;        // c_swf_mid_offset, m

  static constexpr int kSize = 10;
  std::array<double, kSize> to_array() const;
  static Theta from_array(const std::array<double, kSize>& v);
  static const std::array<const char*, kSize>& names();
  double norm() const;  // E_param = ‖θ‖ (Lee & Kwon 2017, eq. 1)
};

// The baseline θ (the defaults above).
inline Theta baseline_theta() {
  return Theta{};
}

nlohmann::json to_json(const Theta& theta);
// Reads an object of the ten named gains: each a finite number, any other field refused; with
// `every_gain`, each must be there, else missing ones keep the baseline's value. Throws
// InputError naming the source and the field (core/json_fields.h).
Theta theta_from_json(const nlohmann::json& j, const json_fields::Where& where,
                      bool every_gain = false);

}  // namespace kw

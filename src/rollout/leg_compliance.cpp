#include "rollout/leg_compliance.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/number_list.h"
#include "core/text_split.h"

namespace kw {
namespace {

int dof_count(JointType joint) {
  return joint == JointType::kBall ? 3 : joint == JointType::kHinge ? 1 : 0;
}

}  // namespace

LegComplianceSettings parse_leg_compliance(const std::string& text) {
  // the numbers first, then keywords: "swing", "swing:TD", "before:M", "stance-ankle-pitch:K"
  std::vector<std::string> fields;
  for (std::string_view f : split_fields(text, ',')) fields.emplace_back(f);
  const auto keyword = [](const std::string& f) {
    return f.rfind("swing", 0) == 0 || f.rfind("before", 0) == 0 ||
           f.rfind("stance-ankle-pitch", 0) == 0;
  };
  size_t n = 0;
  while (n < fields.size() && !keyword(fields[n])) ++n;
  std::string numbers;
  for (size_t i = 0; i < n; ++i) numbers += (i ? "," : "") + fields[i];
  const std::vector<double> v = parse_number_list(
      numbers, n == 4 ? 4 : 3, "--compliance",
      "HIP,KNEE,ANKLE[,T][,swing[:TD]][,before:M][,stance-ankle-pitch:K] in kg m² "
      "(and s, m)");
  LegComplianceSettings s;
  for (int i = 0; i < 3; ++i)
    if (!(v[i] >= 0.0 && v[i] <= 1e4))
      throw InputError("--compliance", 0, "each apparent inertia must be in [0, 1e4] kg m²");
  s.hip = v[0];
  s.knee = v[1];
  s.ankle = v[2];
  if (n == 4) {
    if (!(v[3] >= 1e-3 && v[3] <= 10.0))
      throw InputError("--compliance", 0, "the time constant must be in [0.001, 10] s");
    s.torque_time_constant = v[3];
  }
  // "NAME" or "NAME:VALUE", VALUE within [0, most]
  const auto value = [](const std::string& field, size_t name_length, double most,
                        const std::string& what, const std::string& range) {
    if (field.size() == name_length) return 0.0;
    if (field[name_length] != ':')
      throw InputError("--compliance", 0,
                       "expected ',swing', ',swing:SECONDS', ',before:METRES' or "
                       "',stance-ankle-pitch:KG_M2'");
    const double x = parse_number_list(field.substr(name_length + 1), 1, "--compliance", what)[0];
    if (!(x >= 0.0 && x <= most))
      throw InputError("--compliance", 0, what + " must be in [0, " + range);
    return x;
  };
  for (size_t i = n; i < fields.size(); ++i) {
    if (fields[i].rfind("swing", 0) == 0) {
      s.swing_leg_only = true;
      s.touchdown_s = value(fields[i], 5, 1.0, "the stance leg's touchdown window", "1] s");
    } else if (fields[i].rfind("stance-ankle-pitch", 0) == 0) {
      const size_t name = std::string("stance-ankle-pitch").size();
      if (fields[i].size() == name)
        throw InputError(
            "--compliance", 0,
            "',stance-ankle-pitch' needs an apparent inertia: ',stance-ankle-pitch:KG_M2'");
      s.stance_ankle_pitch =
          value(fields[i], name, 1e4, "the stance ankle's apparent inertia", "1e4] kg m²");
    } else {
      s.before_touchdown_m = value(fields[i], 6, 0.1, "the sole height before touchdown", "0.1] m");
      if (fields[i].size() == 6)
        throw InputError("--compliance", 0, "',before' needs a height: ',before:METRES'");
    }
  }
  if (s.stance_ankle_pitch > 0.0 && !s.swing_leg_only)
    throw InputError(
        "--compliance", 0,
        "',stance-ankle-pitch' is for ',swing': without it the stance leg yields whole");
  return s;
}

LegCompliance::LegCompliance(const Simulation& sim, const LegComplianceSettings& settings)
    : settings_(settings) {
  const int nv = sim.model()->nv;
  compliance_.inertia.setZero(nv);
  compliance_.torque.setZero(nv);
  const Skeleton& sk = sim.skeleton();
  const BodyMap& map = sim.body_map();
  for (Side side : {Side::kLeft, Side::kRight}) {
    const Leg l = leg(side);
    legs_[side == Side::kLeft ? 0 : 1] = {map.dof_adr[l.thigh],        map.dof_adr[l.shin],
                                          map.dof_adr[l.foot],         dof_count(sk[l.thigh].joint),
                                          dof_count(sk[l.shin].joint), dof_count(sk[l.foot].joint)};
  }
}

void LegCompliance::reset() {
  compliance_.inertia.setZero();
  compliance_.torque.setZero();
  started_ = false;
  touching_[0] = touching_[1] = true;
  touchdown_[0] = touchdown_[1] = -1e9;
}

const JointCompliance& LegCompliance::before_step(const Simulation& sim, int swing) {
  compliance_.inertia.setZero();
  // τ̄ has no history before the first step: the joints stay prescribed for it
  if (!started_) return compliance_;
  for (Side side : {Side::kLeft, Side::kRight}) {
    const int index = side == Side::kLeft ? 0 : 1;
    const bool touching = sim.foot_contact(side).touching;
    if (touching && !touching_[index]) touchdown_[index] = sim.time();
    touching_[index] = touching;
    const bool landing = sim.time() - touchdown_[index] < settings_.touchdown_s;
    const bool about_to_land = !touching && index == swing && settings_.before_touchdown_m > 0.0 &&
                               sim.sole_height(side) < settings_.before_touchdown_m;
    const LegDofs& l = legs_[index];
    const bool stance = settings_.swing_leg_only && index != swing && !landing;
    if (touching && stance && settings_.stance_ankle_pitch > 0.0) {
      // the pitch: a ball joint's second DoF, about the foot's lateral axis (y in the rest
      // pose's frames, conventions.h); its roll stays prescribed for rule 6's coronal part
      compliance_.inertia[l.ankle + (l.ankle_count == 3 ? 1 : 0)] = settings_.stance_ankle_pitch;
      continue;
    }
    if (!(touching || about_to_land) || stance) continue;
    compliance_.inertia.segment(l.hip, l.hip_count).setConstant(settings_.hip);
    compliance_.inertia.segment(l.knee, l.knee_count).setConstant(settings_.knee);
    compliance_.inertia.segment(l.ankle, l.ankle_count).setConstant(settings_.ankle);
  }
  return compliance_;
}

void LegCompliance::after_step(const Eigen::VectorXd& torques, double timestep) {
  const double a = started_ ? std::min(1.0, timestep / settings_.torque_time_constant) : 1.0;
  compliance_.torque += a * (torques - compliance_.torque);
  started_ = true;
}

}  // namespace kw

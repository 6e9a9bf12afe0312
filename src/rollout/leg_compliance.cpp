#include "rollout/leg_compliance.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/number_list.h"

namespace kw {
namespace {

int dof_count(JointType joint) {
  return joint == JointType::kBall ? 3 : joint == JointType::kHinge ? 1 : 0;
}

}  // namespace

LegComplianceSettings parse_leg_compliance(const std::string& text) {
  // a trailing ",swing" or ",swing:TD": the swing leg only (and the stance leg at touchdown)
  std::string numbers = text;
  const size_t swing_at = numbers.find(",swing");
  const bool swing_only = swing_at != std::string::npos;
  double touchdown_s = 0.0;
  if (swing_only) {
    const std::string tail = numbers.substr(swing_at + 6);
    numbers.resize(swing_at);
    if (!tail.empty()) {
      if (tail[0] != ':')
        throw InputError("--compliance", 0, "expected ',swing' or ',swing:SECONDS' at the end");
      touchdown_s = parse_number_list(tail.substr(1), 1, "--compliance",
                                      "the stance leg's touchdown window in s after 'swing:'")[0];
      if (!(touchdown_s >= 0.0 && touchdown_s <= 1.0))
        throw InputError("--compliance", 0, "the touchdown window must be in [0, 1] s");
    }
  }
  const bool with_time = std::count(numbers.begin(), numbers.end(), ',') == 3;
  const std::vector<double> v = parse_number_list(numbers, with_time ? 4 : 3, "--compliance",
                                                  "HIP,KNEE,ANKLE[,T][,swing] in kg m² (and s)");
  for (int i = 0; i < 3; ++i)
    if (!(v[i] >= 0.0 && v[i] <= 1e4))
      throw InputError("--compliance", 0, "each apparent inertia must be in [0, 1e4] kg m²");
  LegComplianceSettings s;
  s.swing_leg_only = swing_only;
  s.touchdown_s = touchdown_s;
  s.hip = v[0];
  s.knee = v[1];
  s.ankle = v[2];
  if (with_time) {
    if (!(v[3] >= 1e-3 && v[3] <= 10.0))
      throw InputError("--compliance", 0, "the time constant must be in [0.001, 10] s");
    s.torque_time_constant = v[3];
  }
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
  }
  for (Side side : {Side::kLeft, Side::kRight}) {
    const int index = side == Side::kLeft ? 0 : 1;
    const bool landing = sim.time() - touchdown_[index] < settings_.touchdown_s;
    if (!touching_[index] || (settings_.swing_leg_only && index != swing && !landing)) continue;
    const LegDofs& l = legs_[index];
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

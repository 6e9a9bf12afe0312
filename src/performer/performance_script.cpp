#include "performer/performance_script.h"

#include <cmath>
#include <random>
#include <stdexcept>

#include "character/character.h"
#include "reference/modulated_reference.h"
#include "sim/fall_detector.h"

namespace kw {
namespace {

PerformanceKey still(double t) {
  PerformanceKey k;
  k.t = t;
  return k;
}

// a key that is `base` at time t
PerformanceKey at(double t, PerformanceKey base) {
  base.t = t;
  return base;
}

// smoothstep blend of two keys
PerformanceKey blend(const PerformanceKey& a, const PerformanceKey& b, double t) {
  const double u = b.t > a.t ? std::clamp((t - a.t) / (b.t - a.t), 0.0, 1.0) : 1.0;
  const double w = u * u * (3.0 - 2.0 * u);
  auto mix = [&](double x, double y) { return x + w * (y - x); };
  PerformanceKey k;
  k.t = t;
  k.lean_forward = mix(a.lean_forward, b.lean_forward);
  k.lean_left = mix(a.lean_left, b.lean_left);
  k.pelvis_drop = mix(a.pelvis_drop, b.pelvis_drop);
  k.arm_raise_left = mix(a.arm_raise_left, b.arm_raise_left);
  k.arm_raise_right = mix(a.arm_raise_right, b.arm_raise_right);
  k.arm_forward_left = mix(a.arm_forward_left, b.arm_forward_left);
  k.arm_forward_right = mix(a.arm_forward_right, b.arm_forward_right);
  k.elbow_left = mix(a.elbow_left, b.elbow_left);
  k.elbow_right = mix(a.elbow_right, b.elbow_right);
  return k;
}

void append(std::vector<PerformanceKey>& keys, const std::vector<PerformanceKey>& part) {
  const double t0 = keys.empty() ? 0.0 : keys.back().t;
  for (PerformanceKey k : part) {
    k.t += t0;
    keys.push_back(k);
  }
}

std::vector<PerformanceKey> wave() {
  std::vector<PerformanceKey> k{still(0), still(1.5)};
  PerformanceKey up;
  up.arm_raise_right = 150;
  up.elbow_right = 30;
  k.push_back(at(2.5, up));
  for (int i = 0; i < 6; ++i) {  // the forearm waves
    PerformanceKey w = up;
    w.elbow_right = i % 2 ? 30 : 80;
    k.push_back(at(3.0 + 0.5 * i, w));
  }
  PerformanceKey both = up;
  both.arm_raise_left = 150;
  both.elbow_left = 40;
  k.push_back(at(6.5, both));
  k.push_back(at(7.5, both));
  PerformanceKey forward;
  forward.arm_forward_left = forward.arm_forward_right = 90;
  k.push_back(at(8.5, forward));
  k.push_back(at(9.5, forward));
  k.push_back(still(10.5));
  return k;
}

std::vector<PerformanceKey> lean_sideways() {
  std::vector<PerformanceKey> k{still(0), still(1.5)};
  PerformanceKey left, right;
  left.lean_left = 15;
  right.lean_left = -15;
  for (int i = 0; i < 2; ++i) {
    k.push_back(at(2.5 + 4 * i, left));
    k.push_back(at(3.5 + 4 * i, left));
    k.push_back(at(4.5 + 4 * i, right));
    k.push_back(at(5.5 + 4 * i, right));
  }
  k.push_back(still(10.5));
  return k;
}

std::vector<PerformanceKey> lean_forward_back() {
  std::vector<PerformanceKey> k{still(0), still(1.5)};
  PerformanceKey fwd, back;
  fwd.lean_forward = 20;
  back.lean_forward = -10;
  for (int i = 0; i < 2; ++i) {
    k.push_back(at(2.5 + 4 * i, fwd));
    k.push_back(at(3.5 + 4 * i, fwd));
    k.push_back(at(4.5 + 4 * i, back));
    k.push_back(at(5.5 + 4 * i, back));
  }
  k.push_back(still(10.5));
  return k;
}

std::vector<PerformanceKey> squat() {
  std::vector<PerformanceKey> k{still(0), still(1.5)};
  PerformanceKey down;
  down.pelvis_drop = 0.15;
  down.lean_forward = 10;
  down.arm_forward_left = down.arm_forward_right = 40;
  for (int i = 0; i < 3; ++i) {
    k.push_back(at(3.0 + 3 * i, down));
    k.push_back(at(4.5 + 3 * i, still(0)));
  }
  k.push_back(still(10.5));
  return k;
}

}  // namespace

const std::vector<std::string>& performance_names() {
  static const std::vector<std::string> names{"stand", "wave", "lean_sideways", "lean_forward_back",
                                              "squat", "mixed"};
  return names;
}

std::vector<PerformanceKey> performance_keys(const std::string& name) {
  if (name == "stand") return {still(0), still(10)};
  if (name == "wave") return wave();
  if (name == "lean_sideways") return lean_sideways();
  if (name == "lean_forward_back") return lean_forward_back();
  if (name == "squat") return squat();
  if (name == "mixed") {
    // about a minute: each routine after the first without its opening stand
    std::vector<PerformanceKey> keys = wave();
    for (auto part : {lean_sideways(), squat(), lean_forward_back(), wave(), lean_sideways()}) {
      part.erase(part.begin(), part.begin() + 2);
      for (PerformanceKey& k : part) k.t -= 1.5;
      append(keys, part);
    }
    return keys;
  }
  throw std::invalid_argument("unknown performance '" + name +
                              "' (stand, wave, lean_sideways, lean_forward_back, squat, mixed)");
}

Pose performance_pose(const Skeleton& sk, const PerformanceKey& k) {
  Pose p = Pose::rest(sk, Vec3(0, 0, standing_pelvis_height(sk)));
  // the trunk lean split over abdomen and chest
  const Quat lean = Quat(Eigen::AngleAxisd(deg(0.5 * k.lean_forward), Vec3::UnitY())) *
                    Quat(Eigen::AngleAxisd(deg(-0.5 * k.lean_left), Vec3::UnitX()));
  p.rotations[kAbdomen] = lean;
  p.rotations[kChest] = lean;
  // shoulders: flexion about -y swings the arm forward, abduction about ±x raises it sideways
  auto arm = [&](int upper, int fore, double raise, double forward, double elbow, double side) {
    p.rotations[upper] = Quat(Eigen::AngleAxisd(deg(-forward), Vec3::UnitY())) *
                         Quat(Eigen::AngleAxisd(deg(-side * raise), Vec3::UnitX()));
    p.rotations[fore] = Quat(Eigen::AngleAxisd(deg(elbow), sk.bodies[fore].hinge_axis));
  };
  arm(kUpperArmL, kForearmL, k.arm_raise_left, k.arm_forward_left, k.elbow_left, 1.0);
  arm(kUpperArmR, kForearmR, k.arm_raise_right, k.arm_forward_right, k.elbow_right, -1.0);
  if (k.pelvis_drop > 0.0) lower_pelvis(sk, p, k.pelvis_drop);
  return p;
}

PerformanceKey performance_key_at(const std::vector<PerformanceKey>& keys, double t) {
  if (keys.size() < 2) return keys.empty() ? PerformanceKey{} : keys[0];
  size_t i = 0;
  while (i + 2 < keys.size() && keys[i + 1].t <= t) ++i;
  return blend(keys[i], keys[i + 1], t);
}

std::vector<PersonFrame> render_performance(const Skeleton& sk, const std::string& name,
                                            const VirtualCamera& camera, double noise_m,
                                            unsigned seed) {
  return render_performance_keys(sk, performance_keys(name), camera, noise_m, seed);
}

std::vector<PersonFrame> render_performance_keys(const Skeleton& sk,
                                                 const std::vector<PerformanceKey>& keys,
                                                 const VirtualCamera& camera, double noise_m,
                                                 unsigned seed) {
  if (keys.size() < 2) throw std::invalid_argument("render_performance_keys: needs two keys");
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, noise_m);
  std::vector<PersonFrame> frames;
  size_t i = 0;
  const int n = static_cast<int>(std::floor(keys.back().t * kPoseRateHz)) + 1;
  for (int f = 0; f < n; ++f) {
    const double t = f / kPoseRateHz;
    while (i + 2 < keys.size() && keys[i + 1].t <= t) ++i;
    PersonFrame frame =
        kinect_frame(sk, performance_pose(sk, blend(keys[i], keys[i + 1], t)), camera, t);
    for (Vec3& p : frame.positions) {
      if (noise_m > 0.0) p += Vec3(noise(rng), noise(rng), noise(rng));
      p = (p * 1e4).array().round() / 1e4;  // 0.1 mm, finer than the sensor resolves
    }
    frames.push_back(frame);
  }
  return frames;
}

std::vector<std::vector<double>> performance_qpos(const Skeleton& skeleton, const mjModel* model,
                                                  const std::vector<PerformanceKey>& keys,
                                                  double from_s, double to_s) {
  const int n_frames = static_cast<int>(std::floor((to_s - from_s) * kPoseRateHz + 1e-6)) + 1;
  std::vector<std::vector<double>> qpos;
  if (from_s < 0.0 || n_frames < 1) return qpos;
  // one qpos carried from frame to frame, from the model's rest position (as an mjData would)
  std::vector<double> q(model->qpos0, model->qpos0 + model->nq);
  for (int f = 0; f < n_frames; ++f) {
    const double t = from_s + f / kPoseRateHz;
    pose_to_qpos(skeleton, model, performance_pose(skeleton, performance_key_at(keys, t)),
                 q.data());
    qpos.push_back(q);
  }
  return qpos;
}

}  // namespace kw

#include "rollout/rollout.h"

#include <chrono>
#include <cmath>

#include "character/character.h"
#include "kinematics/heading.h"
#include "rollout/walker.h"

namespace kw {

RolloutResult run_rollout(const Skeleton& sk, const mjModel* model,
                          std::shared_ptr<const ReferenceMotion> reference, const Theta& theta,
                          const RolloutOptions& o) {
  const auto wall_start = std::chrono::steady_clock::now();
  RolloutResult result;
  const double fps = reference->fps();
  const int frames = static_cast<int>(std::lround(o.seconds * fps));
  Walker walker(sk, model, reference, o);
  const Simulation& sim = walker.simulation();
  const Pose start = reference->frame(o.start_frame);
  const Vec3 origin = sim.root_position();
  const Vec3 forward = heading_frame(origin, start.rotations[kPelvis]).forward();
  for (int k = 0; k < frames; ++k) {
    const WalkerFrame f = walker.step(theta);
    result.track_error += f.track_error;
    result.torque_limit_hits += f.torque_limit_hits;
    if (f.peak_torque > result.peak_torque) {
      result.peak_torque = f.peak_torque;
      result.peak_torque_dof = f.peak_torque_dof;
      result.peak_torque_time_s = f.peak_torque_time_s;
    }
    result.peak_floor_force = std::max(result.peak_floor_force, f.peak_floor_force);
    result.airborne_steps += f.airborne_steps;
    result.double_support_steps += f.double_support_steps;
    result.peak_torque_double_support =
        std::max(result.peak_torque_double_support, f.peak_torque_double_support);
    result.peak_torque_single_support =
        std::max(result.peak_torque_single_support, f.peak_torque_single_support);
    result.max_newton_iterations = std::max(result.max_newton_iterations, f.newton_iterations);
    result.physics_steps += std::lround(1.0 / (fps * model->opt.timestep));
    if (o.record_every_frames > 0 && k % o.record_every_frames == 0)
      result.qpos.emplace_back(sim.data()->qpos, sim.data()->qpos + model->nq);
    if (o.on_frame) o.on_frame(sim, walker.controller(), f);
    if (f.fell) {
      result.fell = true;
      result.fall_time_s = sim.time();
      result.fall_reason = f.fall_reason;
      break;
    }
  }
  result.seconds = sim.time();
  const Vec3 end = sim.root_position();
  result.distance_m = std::isfinite(end.x()) ? horizontal(end - origin).dot(forward) : 0.0;
  const int ran = static_cast<int>(std::lround(result.seconds * fps));
  result.reference_distance_m =
      horizontal(reference->frame(o.start_frame + ran).root_position - start.root_position)
          .dot(forward);
  result.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace kw

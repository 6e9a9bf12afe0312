#include "robustness/case_runner.h"

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "live/file_source.h"
#include "live/play_session.h"
#include "motion/retarget.h"
#include "params/idw.h"
#include "robustness/step_flight.h"
#include "robustness/step_torques.h"
#include "rollout/walker.h"

namespace kw {
namespace {

// the reference a case tracks: the suite's, a modulation at P + offset, or another file's walk
std::shared_ptr<const ReferenceMotion> case_reference(const SuiteWorld& w, const SuiteCase& c,
                                                      const ModulationParams& p) {
  const bool offset = c.p_offset.x != 0.0 || c.p_offset.y != 0.0 || c.p_offset.z != 0.0;
  const bool other = c.kind == CaseKind::kOtherReference;
  if (!offset && !other) return w.reference;
  Motion motion = !other ? modulate_reference(w.skeleton, w.base_walk, p).motion
                         : load_motion_bvh(w.skeleton, c.reference_file);
  ReferenceMotion ref(w.skeleton, std::move(motion));
  return std::make_shared<const ReferenceMotion>(w.mirror ? ref.mirrored(w.skeleton) : ref);
}

// the contact cases' world: friction on every geom, stiffness through the time constant
ModelPtr case_model(const SuiteWorld& w, const SuiteCase& c) {
  if (c.friction <= 0.0 && c.stiffness_factor == 1.0) return nullptr;
  MjcfOptions o = w.world;
  if (c.friction > 0.0) o.friction = c.friction;
  scale_contact_stiffness(o, c.stiffness_factor);
  return load_model(make_mjcf(w.skeleton, o));
}

// the pelvis's travel along its own heading, frame by frame (sway cancels; marching on the spot
// adds nothing), and how far that heading turned from the one it started on
struct Progress {
  explicit Progress(const Walker& w)
      : last(w.simulation().root_position()), start_yaw(w.heading_yaw()) {}
  void record(const Walker& w) {
    const Vec3 now = w.simulation().root_position();
    if (!std::isfinite(now.x())) return;
    const double yaw = w.heading_yaw();
    distance_m += horizontal(now - last).dot(Vec3(std::cos(yaw), std::sin(yaw), 0.0));
    turn_rad = std::remainder(yaw - start_yaw, 2.0 * kPi);
    last = now;
  }
  Vec3 last;
  double start_yaw, distance_m = 0.0, turn_rad = 0.0;
};

// whether the step phase has just reached `phase`: for 0, a new step began this frame; otherwise
// the phase passed it within the step
bool phase_reached(double phase, bool new_step, double previous, double now) {
  if (phase <= 0.0) return new_step;
  return new_step ? now >= phase : previous < phase && now >= phase;
}

// a walk (with a push, or the upper body held still) on the walker until its end or a fall
void run_walk(const SuiteWorld& w, const SuiteCase& c, const mjModel* model,
              std::shared_ptr<const ReferenceMotion> reference, const Theta& theta, CaseResult& r,
              StepTorques& torques, StepFlight& flight) {
  RolloutOptions o = w.rollout;
  o.push = {};  // nothing acts from outside but the case's own push
  o.on_frame = nullptr;
  Walker walker(w.skeleton, model, reference, o);
  walker.set_step_observer([&torques, &flight](const Simulation& sim) {
    torques.record(sim);
    flight.record(sim);
  });
  if (c.kind == CaseKind::kStillUpperBody) {
    // a person standing: every upper-body joint at the reference's first frame
    const Pose held = reference->frame(0);
    const Skeleton& sk = w.skeleton;
    walker.set_reference_edit([held, &sk](Pose& pose) {
      for (int b = 0; b < sk.size(); ++b)
        if (sk[b].upper_body) pose.rotations[b] = held.rotations[b];
    });
  }
  const double fps = reference->fps();
  const bool push = c.kind == CaseKind::kPush;
  // a push case walks until the push's phase comes, then on for the push and after it
  long frames = std::lround((push ? c.push.settle_s + c.push.max_wait_s : c.length_s) * fps);
  StepType step_before = StepType::kStop;
  double phase_before = 0.0;
  Progress progress(walker);
  for (long k = 0; k < frames; ++k) {
    const WalkerFrame f = walker.step(theta);
    progress.record(walker);
    r.torque_limit_hits += f.torque_limit_hits;
    if (f.fell) {
      r.fell = true;
      r.fall_reason = f.fall_reason;
      break;
    }
    if (!push || r.push_start_s >= 0.0) continue;
    const ControllerStatus& s = walker.controller().status();
    const bool new_step = k > 0 && (s.step != step_before || s.phase < phase_before);
    const double t = walker.simulation().time();
    if (t >= c.push.settle_s - 1e-9 &&
        phase_reached(c.push.phase, new_step, phase_before, s.phase)) {
      // the heading frame at the push: forward and left of the simulated pelvis's heading
      const double yaw = walker.heading_yaw();
      const Vec3 forward(std::cos(yaw), std::sin(yaw), 0.0), left(-std::sin(yaw), std::cos(yaw), 0);
      const Vec3 d = c.push.heading_direction.x() * forward + c.push.heading_direction.y() * left;
      walker.push_once(c.push.force_n * d, c.push.duration_s);
      r.push_start_s = t;
      r.length_s = t + c.push.duration_s + c.push.walk_on_s;
      frames = k + 1 + std::lround((c.push.duration_s + c.push.walk_on_s) * fps);
    }
    step_before = s.step;
    phase_before = s.phase;
  }
  r.walked_s = walker.simulation().time();
  r.distance_m = progress.distance_m;
  r.heading_change_rad = progress.turn_rad;
  if (push && r.push_start_s < 0.0 && !r.fell) {
    // the push never came: the case cannot say the walk survives it
    r.fell = true;
    r.fall_reason = "no push: the step phase did not reach the push's within " +
                    std::to_string(c.push.max_wait_s) + " s";
  }
}

// a performance drives the upper body through the live loop, as `kw play --fast` does
void run_performance(const SuiteWorld& w, const SuiteCase& c, const mjModel* model,
                     const Theta* candidate, CaseResult& r, StepTorques& torques,
                     StepFlight& flight) {
  FileSource file = c.performance ? FileSource(*c.performance, false)
                                  : FileSource(c.performance_file, InputFormat::kAuto, false);
  PlayOptions o;
  o.rollout = w.rollout;
  o.rollout.push = {};
  o.rollout.on_frame = nullptr;
  o.copy.knees = c.knee_bend;
  const ThetaSource theta = candidate ? ThetaSource(*candidate)
                            : w.table ? ThetaSource(w.table)
                                      : ThetaSource(w.theta);
  PlaySession session(w.skeleton, model, w.reference, theta, o);
  session.walker().set_step_observer([&torques, &flight](const Simulation& sim) {
    torques.record(sim);
    flight.record(sim);
  });
  r.length_s = file.duration_s();
  Progress progress(session.walker());
  for (;;) {
    const PersonFrame* input = file.next();
    if (file.ended()) break;  // as play's loop: the last frame ends it
    session.tick(input);
    progress.record(session.walker());
    r.torque_limit_hits += session.last_frame().torque_limit_hits;
    if (session.stats().falls > 0) {
      // play would reset the biped and go on; the suite counts the first fall
      r.fell = true;
      r.fall_reason = session.last_frame().fall_reason;
      break;
    }
  }
  r.walked_s = session.stats().frames / w.reference->fps();
  r.distance_m = progress.distance_m;
  r.heading_change_rad = progress.turn_rad;
}

// the reference's mean walking speed over its cycle, m/s
double reference_speed(const ReferenceMotion& ref) {
  return ref.cycle_displacement().norm() * ref.fps() / std::max(1, ref.cycle_length());
}

}  // namespace

CaseResult run_suite_case(const SuiteWorld& w, const SuiteCase& c, const Theta* candidate) {
  CaseResult r;
  r.name = c.name;
  r.group = c.group;
  r.length_s = c.length_s;
  // a case whose file is absent is listed, skipped, with the reason
  const std::string* file = c.kind == CaseKind::kPerformance && !c.performance ? &c.performance_file
                            : c.kind == CaseKind::kOtherReference              ? &c.reference_file
                                                                               : nullptr;
  if (file && (file->empty() || !std::filesystem::exists(*file))) {
    r.skipped = true;
    r.skip_reason = file->empty() ? std::string("no file given") : *file + " is absent";
    return r;
  }
  const ModulationParams p{w.p.x + c.p_offset.x, w.p.y + c.p_offset.y, w.p.z + c.p_offset.z};
  const ModelPtr own = case_model(w, c);
  const mjModel* model = own ? own.get() : w.model.get();
  StepTorques torques;
  StepFlight flight;
  std::shared_ptr<const ReferenceMotion> reference = w.reference;
  if (c.kind == CaseKind::kPerformance) {
    run_performance(w, c, model, candidate, r, torques, flight);
  } else {
    const bool offset = c.p_offset.x != 0.0 || c.p_offset.y != 0.0 || c.p_offset.z != 0.0;
    const Theta theta = candidate           ? *candidate
                        : w.table && offset ? blend_theta(*w.table, p)
                                            : w.theta;
    reference = case_reference(w, c, p);
    run_walk(w, c, model, reference, theta, r, torques, flight);
  }
  const double expected = reference_speed(*reference) * r.walked_s;
  r.pace = expected > 0.0 ? r.distance_m / expected : 0.0;
  r.stalled = !r.fell && expected > 0.0 && r.pace < kMinPace;
  r.peak_torque_nm = torques.peak();
  r.p99_torque_nm = torques.p99();
  r.step_torques = torques.step_maxima();
  r.airborne_share = flight.share();
  return r;
}

}  // namespace kw

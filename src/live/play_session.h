// The live loop's one step (docs/design.md §9–§10; Lee & Kwon 2017 §6): per 30 Hz input frame, the
// person's pose is calibrated and mapped onto the character, P_cur picks θ from the table, the
// walk's reference frame gets the person's upper body and knee bend, and the biped is simulated
// for one frame. Missing frames reuse the previous pose; lost tracking holds the last good pose,
// then eases the upper body back to the walk; a fall resets the biped upright where it lay and
// play goes on (counted).
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "live/theta_source.h"
#include "performer/calibration.h"
#include "performer/performance_edit.h"
#include "rollout/walker.h"

namespace kw {

// What of the person the biped copies (docs/design.md §9: all of it); the rest comes from the walk.
struct PerformerCopy {
  bool trunk = true;  // abdomen, chest, head
  bool arms = true;   // upper arms, forearms
  bool knees = true;  // the pelvis height offset, by bending the knees
};

struct PlayOptions {
  RolloutOptions rollout;  // the walker's settings (seconds and on_frame unused)
  PerformerCopy copy;
  CalibrationOptions calibration;
  double hold_s = 1.0;  // tracking lost: the last good pose is held this long,
  double ease_s = 1.0;  // then the upper body eases back to the walk's over this
};

struct PlayStats {
  long frames = 0;                // 30 Hz control frames run
  long input_frames = 0;          // frames that brought a new input pose
  long input_frames_reused = 0;   // frames without one: the previous pose reused
  long tracking_lost_frames = 0;  // input frames whose upper body was not tracked
  long calibration_frames = 0;    // frames spent calibrating (the walk runs unedited)
  long falls = 0;
  // when they came, s of play (the first kMaxFallTimes: hours of play keep a bounded memory)
  static constexpr size_t kMaxFallTimes = 100;
  std::vector<double> fall_times_s;
  std::string first_fall_reason;
  double upper_body_error_deg_sum = 0.0;  // over frames with a person mapped
  double pelvis_offset_error_m_sum = 0.0;
  long compared_frames = 0;
  ModulationParams p_sum, p_abs_max;  // P_cur (clamped to the grid) over the frames
  // input frame -> target pose, ms, per input frame: the last kMaxLatencySamples of them (a
  // window, so that hours of play keep a constant memory; issue 8's soak)
  static constexpr size_t kMaxLatencySamples = 1 << 16;
  std::vector<double> latency_ms;
  size_t latency_next = 0;  // where the next sample goes once the window is full
  void add_latency(double ms) {
    if (latency_ms.size() < kMaxLatencySamples) {
      latency_ms.push_back(ms);
    } else {
      latency_ms[latency_next] = ms;
      latency_next = (latency_next + 1) % kMaxLatencySamples;
    }
  }

  double upper_body_error_deg() const {
    return compared_frames ? upper_body_error_deg_sum / compared_frames : 0.0;
  }
  double pelvis_offset_error_m() const {
    return compared_frames ? pelvis_offset_error_m_sum / compared_frames : 0.0;
  }
};

class PlaySession {
 public:
  PlaySession(const Skeleton& skeleton, const mjModel* model,
              std::shared_ptr<const ReferenceMotion> walk, ThetaSource theta,
              PlayOptions options = {});

  // One 30 Hz step with the newest input frame, or nullptr when none arrived in time;
  // `mid_frame`, if given, runs halfway through the frame's physics (viewers stream at 60 Hz).
  void tick(const PersonFrame* input, const std::function<void()>& mid_frame = {});

  // Upright again on the walk where the biped is now (not counted as a fall).
  void reset();
  // Starts calibrating again on the next frames.
  void recalibrate();
  ThetaSource& theta_source() { return theta_source_; }
  const ThetaSource& theta_source() const { return theta_source_; }

  bool calibrated() const { return calibration_.has_value(); }
  const std::optional<Calibration>& calibration() const { return calibration_; }
  const PlayStats& stats() const { return stats_; }
  // what the walker's last frame did (a fall's reason, torque-limit hits); before a fall's reset
  const WalkerFrame& last_frame() const { return last_frame_; }
  const Walker& walker() const { return walker_; }
  Walker& walker() { return walker_; }
  const ModulationParams& p() const { return p_; }  // P_cur, clamped to the grid
  const Theta& theta() const { return theta_; }
  // the person as last mapped (for viewers), if any
  const std::optional<PersonPose>& person() const { return person_; }
  // how much of the person's upper body the target takes now (1 tracked or held, easing to 0)
  double person_weight() const { return weight_; }

 private:
  void edit_reference(Pose& reference);
  void reset_at_fall();

  const Skeleton& skeleton_;
  std::shared_ptr<const ReferenceMotion> walk_;
  ThetaSource theta_source_;
  PlayOptions options_;
  Walker walker_;
  std::vector<PersonFrame> calibrating_;
  std::optional<Calibration> calibration_;
  std::optional<PersonPose> person_;
  double since_good_s_ = 0.0;  // time since the upper body was last tracked
  double weight_ = 0.0;
  double p_y_ = 0.0;            // the person's pelvis offset, character metres
  ModulationParams p_, p_raw_;  // P_cur clamped / as measured (from the last edit)
  Theta theta_ = baseline_theta();
  PlayStats stats_;
  WalkerFrame last_frame_;
};

}  // namespace kw

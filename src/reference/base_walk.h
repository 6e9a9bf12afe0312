// The project's own base motion (docs/design.md §4): a cyclic normal walk synthesised from
// normative sagittal gait kinematics, so the system runs on a fresh clone without captured data.
//
// Joint-angle key points (degrees over the gait cycle, 0 % = heel strike) are approximate adult
// values for level walking after Winter, "Biomechanics and Motor Control of Human Movement"
// (4th ed., 2009, ch. 4 and App. A) and Perry & Burnfield, "Gait Analysis" (2nd ed., 2010):
// hip +30° at 0 %, −10° near 50 %, +35° near 85 %; knee 5° / 18° loading at 15 % / 5° at 40 % /
// 40° at toe-off / 62° peak at 72 %; ankle −18° after toe-off, ≈0° through swing.
//
// Stance uses the foot's rockers (Perry & Burnfield ch. 3): from heel strike the foot rolls about
// its heel until flat (heel rocker), stays flat, and from heel rise rolls about the ball of the
// foot until toe-off (forefoot rocker); the pivot never moves. Construction: (1) the root path is
// solved from the curves by pinning the pivot of the foot that struck the ground last; (2) it is
// smoothed (a few Fourier harmonics per cycle) and each stance's footprint is the mean flat-foot
// ankle position of its foot-flat phase; (3) every stance foot is put on its pivot by leg IK, and
// the swing foot is blended by leg IK from its toe-off pose into the curves and back onto the next
// footprint's heel-strike pose. Nothing slides.
//
// That root path makes the pelvis surge every step (0.72–1.93 m/s): an implied floor force of
// ~1 g sideways after each heel strike, which no body produces (docs/design.md §4; measured by
// dynamics/reference_dynamics.h). RootPath::kCentreOfMass builds a walk a person could have
// walked instead: the whole-body centre of mass follows a prescribed smooth path and the root is
// solved so that it does. The path is the pinned pass's own CM path, its lateral and vertical
// motion kept to a few harmonics per cycle (the sway over the stance foot and the inverted
// pendulum's rise and fall, lowest in double support), its forward motion replaced by a steady
// speed that dips by cm_forward_speed_variation at mid-stance (the pendulum trades speed for
// height; Winter ch. 4: the CM's forward speed varies by a few per cent to ~10 %). Footprints, the
// stance pinning and the swing blends are the same construction on the solved root; the swing
// foot's lowest sole corner is lifted (leg IK, a smooth window over the swing) so that it clears
// the floor by swing_clearance in mid-swing. data/base_walk_surging.bvh is the kPinnedPivots walk
// (the base walk until 2026-12-22); plausible_gait() gives the settings of data/base_walk.bvh,
// whose CM path is then solved once more so that the centre of pressure stays under the feet
// (cm_from_cop).
#pragma once

#include <utility>
#include <vector>

#include "motion/motion.h"

namespace kw {

struct GaitDef {
  using Keys = std::vector<std::pair<double, double>>;  // (phase 0..1, degrees)

  int cycle_frames = 32;      // frames per gait cycle (two steps); 32 at 30 Hz = 112.5 steps/min
  double fps = kPoseRateHz;   // frames per second
  int cycles = 4;             // cycles written (the reference repeats the last one)
  double toe_off = 0.6;       // phase of toe-off: stance 60 %, swing 40 %
  double foot_flat = 0.08;    // end of the heel rocker: the sole is flat
  double heel_rise = 0.40;    // start of the forefoot rocker
  double landing = 0.85;      // phase from which the swing foot is eased onto its heel strike
  double lift_fade = 0.12;    // phase span after toe-off over which the stance correction fades
  double ball_of_foot = 1.0;  // forefoot pivot, fraction of the sole length from the heel (the box
                              // foot has no toe joint: it rolls about its front edge)
  int root_harmonics = 4;     // Fourier harmonics per cycle of the smoothed root path
  double forward_speed_variation = 1.0;  // share of the pinned pass's forward oscillation kept
  double root_drop = 0.0;                // m, lowers the whole root path
  double knee_reach_margin = 4.0;        // degrees of knee flexion a stance leg keeps at full reach
  int drop_smoothing_frames = 3;  // half width of the envelope that smooths reach corrections

  // how the root path is found (see the top of this file)
  enum class RootPath {
    kPinnedPivots,  // the pinned, smoothed pass: data/base_walk_surging.bvh
    kCentreOfMass,  // the root carries the whole-body CM along a smooth path
  };
  RootPath root_path = RootPath::kPinnedPivots;
  // kCentreOfMass settings
  double cm_forward_speed_variation = 0.05;  // ± share of the mean forward CM speed, twice a cycle
  double cm_slowest_phase = 0.30;  // phase of the slowest CM: mid-stance of the left leg (the
                                   // right's is half a cycle later)
  int cm_harmonics = 4;            // harmonics per cycle kept of the lateral and vertical CM path
  double cm_height_margin = 0.0;   // m, lowers the CM path (stance legs keep a bent knee)
  double cm_stride_scale = 1.0;    // stretches the pinned pass's stride (faster walk, same cadence)
  int cm_root_harmonics = 16;      // harmonics per cycle of the solved root path (cycle_frames / 2:
                                   // it carries the CM exactly at every frame)
  int cm_iterations = 40;          // fixed-point iterations of the root solve
  double swing_clearance = 0.0;    // m, the swing foot's lowest sole corner above the floor in
                                   // mid-swing (the middle third of the swing); 0: no lift
  // the CM path (forward and lateral) solved so that the centre of pressure stays under the feet
  // (the cart-table model with the motion's angular momentum, reference/cart_table.h): each
  // pass takes the COP that would need no horizontal force (below the CM, shifted by the
  // angular-momentum rate), moves it into the support polygon where it lies outside (the heel
  // edge in the heel rocker, the front edge, all that touches the floor, from heel rise to
  // toe-off, the whole sole when flat; both feet in double support) and solves the CM path for
  // it, so the CM accelerates only where the feet make it; the footprints shift along x with the
  // solved path's mean (they follow the root, so the mean cannot be chased)
  bool cm_from_cop = false;
  double cop_edge_margin = 0.005;    // m the COP keeps inside the support's edges
  bool cop_angular_momentum = true;  // with the current pass's rate of angular momentum about
                                     // the CM (segments as point masses), else the CM alone

  // sagittal joint angles of one leg, degrees; flexion / dorsiflexion positive
  Keys hip = {{0.00, 30},  {0.10, 27}, {0.20, 20}, {0.30, 11}, {0.40, 2},  {0.50, -8},
              {0.55, -10}, {0.60, -5}, {0.70, 12}, {0.80, 28}, {0.87, 35}, {0.95, 32}};
  Keys knee = {{0.00, 5},  {0.07, 12}, {0.15, 18}, {0.25, 13}, {0.35, 6},
               {0.42, 5},  {0.50, 10}, {0.56, 25}, {0.62, 42}, {0.67, 55},
               {0.72, 62}, {0.78, 55}, {0.85, 35}, {0.91, 15}, {0.96, 4}};
  // swing dorsiflexes a few degrees more than the ~0° of the norms: the box foot has no toes to
  // clear the floor with
  Keys ankle = {{0.00, 0},  {0.07, -5}, {0.20, 3},  {0.45, 10}, {0.55, 2}, {0.62, -18},
                {0.67, -4}, {0.72, 5},  {0.78, 10}, {0.86, 9},  {0.93, 4}};
  // pelvis, degrees: mean anterior tilt plus a double-frequency oscillation; obliquity and
  // rotation once per cycle (rotation: the swing side forward)
  double pelvis_mean_tilt = 8.0;
  double pelvis_tilt_amplitude = 2.0;
  double pelvis_obliquity_amplitude = 5.0;
  double pelvis_rotation_amplitude = 5.0;
  double stance_hip_adduction = 3.0;  // degrees: the thigh leans in so the pelvis sways over the
                                      // stance foot (lateral CM excursion ~2.5 cm)
  // arms, degrees: shoulder flexion in antiphase with the same-side hip; elbow flexion
  double arm_swing_gain = 0.8;  // shoulder flexion = -gain * (hip flexion - mean hip flexion)
  double shoulder_abduction = 6.0;
  double elbow_mean = 30.0;
  double elbow_amplitude = 10.0;
  double thorax_counter_rotation = 1.5;  // chest yaw = -gain * pelvis rotation (relative)
};

// The synthesised walk, starting at left heel strike with the root above the origin, walking
// along +x. cycles * cycle_frames + 1 frames (the last closes the cycle).
Motion synthesize_base_walk(const Skeleton& skeleton, const GaitDef& gait = {});

// The settings of data/base_walk.bvh (the shipped base walk): RootPath::kCentreOfMass with its
// figures chosen to meet issue 16's goals (tests/dynamics/plausible_base_walk_test.cpp).
GaitDef plausible_gait();

}  // namespace kw

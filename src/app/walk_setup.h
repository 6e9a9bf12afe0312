// The options shared by the commands that simulate (walk, render, tune, robustness) and what they
// build from them: the character, its MuJoCo model, the (modulated, mirrored) reference, θ and
// the rollout options. Both binaries link it; what only the offline one needs (the robustness
// suite's and the grid's worlds) is in app/offline_setup.h. θ files and their controller block are
// params/'s (theta_file.h, controller_block.h); this is the command line's glue onto them.
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <optional>
#include <string>

#include "character/mjcf.h"
#include "params/controller_block.h"
#include "params/param_table.h"
#include "reference/modulated_reference.h"
#include "rollout/rollout.h"
#include "sim/mujoco_model.h"

namespace kw::app {

struct WalkArgs {
  std::string reference;  // BVH file; empty: the base walk
  std::string p = "0,0,0";
  std::string theta_file;  // empty: the shipped θ file (default_theta_path())
  std::string params;      // parameter table: θ blended for --P (params/idw.h)
  bool baseline = false;   // the hand-tuned θ under the legacy controller (the old default)
  bool mirror = false;
  std::string push;              // FORCE_N,DURATION_S,EVERY_S
  std::string push_dir = "0,1";  // x,y in the walk frame (forward, left)
  double seconds = 0.0;
  // the controller, each over the θ file's (or table's) block; absent: the block's, else the
  // default
  std::optional<double> kt;             // tracking stiffness, 1/s²
  std::optional<double> heading_gain;   // ControllerSettings::heading_gain
  std::optional<double> stance_height;  // ControllerSettings::stance_height_servo
  double torque_limit = 0.0;            // N m; 0: the default limits
  std::string controller;      // "legacy", "mended" or a list of mends; empty: the θ file's
  bool zero_feedback = false;  // every feedback gain of θ zero (the open-loop tracking)
  bool flat_stance_foot = false;
  bool mean_step_velocity = false;
  bool swing_lift_airborne = false;      // ControllerSettings::swing_lift_airborne
  bool early_coronal_placement = false;  // ControllerSettings::early_coronal_placement
  bool hold_swing_hip = false;
  bool quadratic_target = false;  // RolloutOptions::quadratic_target
  std::string compliance;         // HIP,KNEE,ANKLE[,T]: legs on the floor compliant (kg m², s)
  // the floor (every geom): sliding friction, and contact stiffness as a factor on MuJoCo's
  // default (its spring goes as 1/timeconst²); absent: MjcfOptions' defaults
  std::optional<double> friction;
  std::optional<double> contact_stiffness;
  // the soles' contact patch radius for torsional friction, m; 0: point contacts (condim 3)
  std::optional<double> contact_patch;
  bool json = false;
  std::string trace;  // CSV of every 30 Hz frame
};

void add_walk_options(CLI::App* cmd, WalkArgs& args);

struct WalkSetup {
  Skeleton skeleton;
  MjcfOptions world;  // what `model` is compiled from
  ModelPtr model;
  std::shared_ptr<const ReferenceMotion> reference;
  std::string reference_name;
  ModulationParams p;
  Theta theta;
  std::string theta_file;  // the θ file read; empty for --baseline and --params
  RolloutOptions rollout;
};

WalkSetup make_walk_setup(const WalkArgs& args);

// the floor walked on: {"friction", "contact_time_constant_s", "contact_patch_m"}, as the JSON
// outputs report it
nlohmann::json floor_json(const MjcfOptions& world);
// the θ file walked, as the JSON outputs report it: its path, or null for --baseline and --params
nlohmann::json theta_file_json(const WalkSetup& w);

// "legacy" (none), "mended" (all) or a comma-separated list of FeedforwardMends' field names;
// throws InputError naming the unknown one.
FeedforwardMends parse_mends(const std::string& text);

}  // namespace kw::app

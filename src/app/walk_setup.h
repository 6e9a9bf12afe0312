// The options shared by the commands that simulate (walk, render, bench) and what they build
// from them: the character, its MuJoCo model, the (modulated, mirrored) reference, θ, settings.
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <optional>
#include <string>

#include "optimize/generation_evaluator.h"
#include "params/param_table.h"
#include "reference/modulated_reference.h"
#include "robustness/case_runner.h"
#include "rollout/rollout.h"
#include "sim/mujoco_model.h"

namespace kw::app {

struct WalkArgs {
  std::string reference;  // BVH file; empty: the base walk
  std::string p = "0,0,0";
  std::string theta_file;  // empty: the baseline θ
  std::string params;      // parameter table: θ blended for --P (params/idw.h)
  bool baseline = false;
  bool mirror = false;
  std::string push;              // FORCE_N,DURATION_S,EVERY_S
  std::string push_dir = "0,1";  // x,y in the walk frame (forward, left)
  double seconds = 0.0;
  double kt = 0.0;              // 0: the θ file's, else the default tracking stiffness
  double heading_gain = -1.0;   // < 0: the θ file's, else the default (ControllerSettings)
  double torque_limit = 0.0;    // N m; 0: the default limits
  std::string controller;       // "legacy" or "mended" (FeedforwardMends); empty: the θ file's
  bool zero_feedback = false;   // every feedback gain of θ zero (the open-loop tracking)
  double stance_height = -1.0;  // < 0: the θ file's, else ControllerSettings::stance_height_servo
  bool flat_stance_foot = false;
  bool hold_swing_hip = false;
  std::string compliance;  // HIP,KNEE,ANKLE[,T]: legs on the floor compliant (kg m², s)
  bool json = false;
  std::string trace;  // CSV of every 30 Hz frame
};

void add_walk_options(CLI::App* cmd, WalkArgs& args);

struct WalkSetup {
  Skeleton skeleton;
  ModelPtr model;
  std::shared_ptr<const ReferenceMotion> reference;
  std::string reference_name;
  ModulationParams p;
  Theta theta;
  RolloutOptions rollout;
};

WalkSetup make_walk_setup(const WalkArgs& args);

// The robustness suite's world for the walk and controller of `args` (its model moves out of
// `w`); with --params, the table's blend at each case's P, unless --zero-feedback.
SuiteWorld make_suite_world(WalkSetup& w, const WalkArgs& args);

// The controller a θ belongs to besides its ten gains (docs/walking.md): the tracking stiffness
// Kt and ControllerSettings::heading_gain; absent ones mean the defaults.
struct ControllerChoice {
  std::optional<double> kt;  // 1/s²
  std::optional<double> heading_gain;
  std::optional<bool> mended;  // FeedforwardMends::all() or none ("feedforward_mended")
  // legs on the floor compliant ("compliance": [hip, knee, ankle, T], rollout/leg_compliance.h)
  std::optional<LegComplianceSettings> compliance;
  // the stance and extension settings of ControllerSettings (docs/walking.md, "Loaded legs")
  std::optional<bool> flat_stance_foot, extension_holds_swing_hip;
  std::optional<double> stance_height_servo;
};
// Reads "kt", "heading_gain", "feedforward_mended", "compliance", "flat_stance_foot",
// "extension_holds_swing_hip" and "stance_height_servo" from `object` (each a finite number in
// range); with `only_these`, any other field is refused. Throws InputError naming `source` and
// `where`.
ControllerChoice controller_from_json(const nlohmann::json& object, const std::string& source,
                                      const std::string& where, bool only_these);
// "legacy" (none), "mended" (all) or a comma-separated list of FeedforwardMends' field names;
// throws InputError naming the unknown one.
FeedforwardMends parse_mends(const std::string& text);

// The choice onto `rollout`, unless a command-line value overrides it (kt > 0, heading_gain ≥ 0,
// controller "legacy" or "mended"; anything else is refused).
void apply_controller(const ControllerChoice& choice, double kt, double heading_gain,
                      RolloutOptions& rollout, const std::string& controller = "");
// {"kt", "heading_gain", "feedforward_mended", "compliance"} of `rollout`, as `tune` writes them
nlohmann::json controller_json(const RolloutOptions& rollout);

// θ from a JSON file: `kw tune`'s output ({"theta": {...}}) or the named gains themselves; gains
// not named keep their baseline value. A θ belongs to the controller it was tuned under: `tune`
// also writes "controller": {"kt", "heading_gain"}, which the commands that load it apply.
// Throws InputError naming the file and field.
struct ThetaFile {
  Theta theta;
  ControllerChoice controller;
};
ThetaFile read_theta_file(const std::string& path);

// The controller a parameter table was optimised under (its settings' kt and heading_gain).
ControllerChoice table_controller(const ParamTable& table, const std::string& path);

// What the grid optimisation and the comparison simulate: character, model, base walk (a BVH
// file; empty: the shipped base walk) and objective, and the identity a parameter table records.
struct GridWorld {
  ObjectiveProblem problem;
  TableIdentity identity;
};

GridWorld make_grid_world(const std::string& reference, double half_seconds,
                          const ControllerChoice& controller = {});

// The table at `path`, refused unless it belongs to `skeleton` and has a successful point.
ParamTable read_param_table_for(const std::string& path, const Skeleton& skeleton);

}  // namespace kw::app

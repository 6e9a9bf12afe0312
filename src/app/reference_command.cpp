// kinectwalker reference [FILE.bvh] [--unit U] [--up y|z] [--map FILE.json] [--P x,y,z] [--mirror]
//                        [--out FILE.bvh] [--json] [--frames] [--support corners|contacts]
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "app/cli_util.h"
#include "app/commands.h"
#include "character/character.h"
#include "dynamics/reference_dynamics.h"
#include "kinematics/mirror.h"
#include "motion/retarget.h"
#include "reference/reference_summary.h"

namespace kw::app {
namespace {

struct ReferenceArgs {
  std::string input;
  std::string p = "0,0,0";
  bool mirror = false;
  std::string out;
  bool json = false;
  std::string unit, up, map;        // how to read the BVH file (empty: guessed, none)
  std::string support = "corners";  // the support polygon: sole corners on the floor, or
                                    // the kinematically detected feet ("contacts")
  bool frames = false;  // one JSON line per evaluated frame (the floor's wrench) after the summary
};

// how the file was read: units, up axis, the layout and which joint each body follows
void add_mapping(nlohmann::json& j, const MotionImport& in) {
  j["unit"] = bvh_unit_name(in.units.length_scale);
  j["unit_guessed"] = in.length_guessed;
  j["up_axis"] = std::string(1, in.units.up_axis);
  j["up_axis_guessed"] = in.up_axis_guessed;
  j["layout"] = in.map.layout;
  nlohmann::json mapped = nlohmann::json::object();
  for (const auto& [body, joint] : in.map.mapped) mapped[body] = joint;
  j["mapped"] = mapped;
  j["ignored"] = in.map.ignored;
}

// the walk the arguments describe: the file as read, then modulated by P and mirrored
struct BuiltReference {
  std::optional<MotionImport> imported;  // absent: the base walk synthesised anew
  ModulationParams p;
  bool modulated = false;
  ModulationResult mod;
  Motion motion;          // what is summarised (and written with --out)
  Motion reference_base;  // the unmodulated walk, mirrored like `motion`
};

BuiltReference build_reference(const Skeleton& sk, const ReferenceArgs& a) {
  BuiltReference b;
  // a file (the shipped base walk by default) through the retargeting map; without the shipped
  // file, the base walk synthesised anew
  const std::string path = a.input.empty() ? default_base_walk_path() : a.input;
  if (!a.input.empty() || std::filesystem::exists(path))
    b.imported = import_motion_bvh(sk, path, {}, parse_bvh_import_options(a.unit, a.up, a.map));
  const Motion base = b.imported ? b.imported->motion : load_base_walk(sk);
  b.p = parse_p(a.p);
  b.modulated = b.p.x != 0 || b.p.y != 0 || b.p.z != 0;
  if (b.modulated) b.mod = modulate_reference(sk, base, b.p);
  b.motion = b.modulated ? b.mod.motion : base;
  b.reference_base = base;
  if (a.mirror) {
    for (Pose& f : b.motion.frames) f = mirror_pose(sk, f);
    for (Pose& f : b.reference_base.frames) f = mirror_pose(sk, f);
  }
  return b;
}

// the summary and the arguments it came from as one JSON object
nlohmann::json reference_json(const ReferenceSummary& s, const ReferenceDynamics& dyn,
                              const BuiltReference& b, const ReferenceArgs& a) {
  nlohmann::json j = to_json(s);
  j.update(to_json(dyn));
  j["source"] = a.input.empty() ? default_base_walk_path() : a.input;
  j["P"] = {b.p.x, b.p.y, b.p.z};
  j["mirror"] = a.mirror;
  if (b.modulated) {
    j["com_ik_worst_error_m"] = b.mod.worst_com_error_m;
    j["leg_ik_worst_error_m"] = b.mod.worst_foot_error_m;
  }
  if (!a.out.empty()) j["written"] = a.out;
  if (b.imported) add_mapping(j, *b.imported);
  return j;
}

// the human-readable summary
void print_reference(const nlohmann::json& j, const ReferenceSummary& s,
                     const ReferenceDynamics& dyn, const BuiltReference& b,
                     const ReferenceArgs& a) {
  const ModulationParams& p = b.p;
  std::printf("reference %s: %d frames at %.0f Hz (%.2f s)\n",
              j["source"].get<std::string>().c_str(), s.frames, s.fps, s.duration_s);
  std::printf("  speed %.2f m/s, cadence %.1f steps/min, %zu steps, worst foot slide %.3f m\n",
              s.speed_mps, s.cadence_spm, s.steps.size(), s.foot_slide_m);
  std::printf(
      "  dynamics: forward speed pelvis %.2f-%.2f m/s, CM %.2f-%.2f m/s; vertical force "
      "%.2f-%.2f bw, horizontal up to %.2f g; COP outside the feet %.0f %% of frames; friction "
      "needed %.2f\n",
      dyn.pelvis_speed_min_mps, dyn.pelvis_speed_max_mps, dyn.cm_speed_min_mps,
      dyn.cm_speed_max_mps, dyn.grf_vertical_min_bw, dyn.grf_vertical_max_bw,
      dyn.grf_horizontal_max_g, 100.0 * dyn.cop_outside_share, dyn.friction_needed);
  std::printf("  knee flexion peak %.1f deg (loading %.1f deg)\n", s.knee_flexion_max_deg,
              s.knee_flexion_stance_max_deg);
  std::printf(
      "  P = (%.3f, %.3f, %.3f): measured upper-body CM offset (%.4f, %.4f) m, pelvis %.4f m\n",
      p.x, p.y, p.z, s.upper_body_com_offset_m.x(), s.upper_body_com_offset_m.y(),
      s.pelvis_offset_m);
  if (b.imported) {
    const MotionImport& in = *b.imported;
    std::printf(
        "  read as: layout %s, unit %s%s, up axis %s%s, %zu bodies mapped, %zu joints folded\n",
        in.map.layout.c_str(), j["unit"].get<std::string>().c_str(),
        in.length_guessed ? " (guessed)" : "", j["up_axis"].get<std::string>().c_str(),
        in.up_axis_guessed ? " (guessed)" : "", in.map.mapped.size(), in.map.ignored.size());
  }
  if (!a.out.empty()) std::printf("  wrote %s\n", a.out.c_str());
}

void run_reference(const ReferenceArgs& a) {
  const Skeleton sk = make_character();
  const BuiltReference b = build_reference(sk, a);
  if (!a.out.empty()) write_motion_bvh(sk, b.motion, a.out);
  const ReferenceSummary s = summarize_reference(sk, b.motion, &b.reference_base);
  // whether a body could produce it: the floor's force and centre of pressure by inverse dynamics
  ReferenceDynamicsOptions dyn_options;
  if (a.support == "contacts")
    dyn_options.support = ReferenceDynamicsOptions::Support::kFootContacts;
  const ReferenceDynamics dyn = reference_dynamics(sk, b.motion, dyn_options);
  const nlohmann::json j = reference_json(s, dyn, b, a);
  if (!a.json) return print_reference(j, s, dyn, b, a);
  std::cout << j.dump() << "\n";
  if (a.frames)
    for (const FloorWrench& w : dyn.wrenches) std::cout << to_json(w).dump() << "\n";
}

}  // namespace

void add_reference_command(CLI::App& app) {
  auto args = std::make_shared<ReferenceArgs>();
  auto* cmd = app.add_subcommand(
      "reference",
      "build a reference walk (the base walk, or a BVH file), modulate and summarise it");
  cmd->add_option(
      "file", args->input,
      "BVH file of any recognisable skeleton (docs/foundation.md); default: data/base_walk.bvh");
  cmd->add_option("--unit", args->unit,
                  "the file's length unit: m, cm, mm, inch, cmu or metres per unit (default: "
                  "guessed from the skeleton's height)");
  cmd->add_option("--up", args->up, "the file's up axis: y or z (default: guessed)");
  cmd->add_option("--map", args->map,
                  "a name table for joints the recogniser does not know (docs/foundation.md)");
  cmd->add_option("--P", args->p, "modulation P_x,P_y,P_z in metres (lateral, vertical, sagittal)");
  cmd->add_flag("--mirror", args->mirror, "mirror in the sagittal plane (swap left and right)");
  cmd->add_option("--out", args->out, "write the resulting motion as BVH");
  cmd->add_flag("--json", args->json, "print one JSON object");
  cmd->add_option("--support", args->support,
                  "support polygon: corners (the sole corners on the floor, default) or contacts "
                  "(every corner of each foot the kinematic detection puts down)")
      ->check(CLI::IsMember({"corners", "contacts"}));
  cmd->add_flag("--frames", args->frames,
                "with --json: then one JSON line per frame (floor force, COP, contacts, CM)");
  cmd->callback([args] { run_reference(*args); });
}

}  // namespace kw::app

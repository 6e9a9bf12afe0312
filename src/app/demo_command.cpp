// kinectwalker demo: the project's main job. It builds the reference walk and the modulated
// reference of one grid corner and writes both as BVH for any viewer (Blender, bvhacker), then
// plays the mixed routine with the browser viewer on: the biped copies a person live, θ blended
// from the shipped parameter table (the baseline θ with --baseline or without the table).
#include <cstdio>
#include <filesystem>
#include <memory>

#include "app/cli_util.h"
#include "app/commands.h"
#include "app/play_command.h"
#include "character/character.h"
#include "motion/retarget.h"
#include "reference/reference_summary.h"

namespace kw::app {

void add_demo_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "demo",
      "the project's main job: the reference walks, then the viewer while the biped copies "
      "the mixed routine");
  auto play = std::make_shared<PlayArgs>();
  play->input = "routine:mixed";
  play->serve = "127.0.0.1:8080";
  play->print_url = true;
  auto no_viewer = std::make_shared<bool>(false);
  cmd->add_flag("--baseline", play->baseline,
                "the bare θ (the default θ file) instead of the shipped parameter table");
  cmd->add_option("--serve", play->serve, "where the viewer listens, HOST:PORT (port 0: any free)");
  cmd->add_flag("--fast", play->fast, "play as fast as possible instead of in real time");
  cmd->add_flag("--loop", play->loop, "play the routine over and over (until Ctrl-C)");
  cmd->add_option("--seconds", play->seconds, "play this long (default: the routine once)");
  cmd->add_option("--recordings", play->recordings,
                  "a folder of performance files the viewer may choose from");
  cmd->add_flag("--no-viewer", *no_viewer, "only the reference walks");
  cmd->callback([play, no_viewer] {
    const Skeleton sk = make_character();
    const Motion base = load_base_walk(sk);
    std::filesystem::create_directories("out");
    write_motion_bvh(sk, base, "out/base_walk.bvh");
    const ReferenceSummary s = summarize_reference(sk, base);
    std::printf(
        "base walk (%s): %d frames, %.2f s, %.2f m/s, %.1f steps/min, %zu steps, "
        "worst foot slide %.4f m, knee peak %.1f deg\n",
        default_base_walk_path().c_str(), s.frames, s.duration_s, s.speed_mps, s.cadence_spm,
        s.steps.size(), s.foot_slide_m, s.knee_flexion_max_deg);
    const ModulationParams corner{0.2, -0.2, 0.2};
    const ModulationResult mod = modulate_reference(sk, base, corner);
    write_motion_bvh(sk, mod.motion, "out/modulated_0.2_-0.2_0.2.bvh");
    const ReferenceSummary ms = summarize_reference(sk, mod.motion, &base);
    std::printf(
        "modulated P=(0.2,-0.2,0.2): upper-body CM offset (%.4f, %.4f) m, pelvis %.4f m, "
        "worst foot slide %.4f m\n",
        ms.upper_body_com_offset_m.x(), ms.upper_body_com_offset_m.y(), ms.pelvis_offset_m,
        ms.foot_slide_m);
    std::printf("wrote out/base_walk.bvh and out/modulated_0.2_-0.2_0.2.bvh (BVH, y up, metres)\n");
    std::printf(
        "next: ./kw walk (the 20 s evaluation), ./kw render --out out/walk.png (pictures)\n");
    if (*no_viewer) return;
    // the shipped table when the checkout has it, else the baseline θ (as play chooses)
    *play = with_default_controller(*play);
    std::printf("playing the mixed routine (%s, θ from %s)\n", play->fast ? "fast" : "real time",
                play->params.empty() ? "the baseline" : play->params.c_str());
    std::fflush(stdout);
    run_play(*play);
  });
}

}  // namespace kw::app

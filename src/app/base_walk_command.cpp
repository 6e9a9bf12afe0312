// kinectwalker base-walk [--plausible] [--out FILE.bvh]: regenerates the shipped base walk
// (data/base_walk.bvh), or with --plausible the walk whose root carries the centre of mass along a
// smooth path (data/base_walk_plausible.bvh; reference/base_walk.h).
#include <cstdio>
#include <memory>

#include "app/cli_util.h"
#include "app/commands.h"
#include "character/character.h"
#include "motion/retarget.h"
#include "reference/base_walk.h"
#include "reference/reference_summary.h"

namespace kw::app {

void add_base_walk_command(CLI::App& app) {
  auto out = std::make_shared<std::string>(default_base_walk_path());
  auto plausible = std::make_shared<bool>(false);
  auto* cmd = app.add_subcommand("base-walk",
                                 "synthesise the project's base walk from normative gait curves");
  cmd->add_option("--out", *out, "BVH file to write (default: data/base_walk.bvh)");
  cmd->add_flag(
      "--plausible", *plausible,
      "the centre-of-mass synthesis (plausible_gait(): a smooth CM path, swing clearance)");
  cmd->callback([out, plausible] {
    const Skeleton sk = make_character();
    const Motion m = synthesize_base_walk(sk, *plausible ? plausible_gait() : GaitDef{});
    write_motion_bvh(sk, m, *out);
    std::printf("%s\n", to_json(summarize_reference(sk, m)).dump().c_str());
    std::fprintf(stderr, "wrote %s\n", out->c_str());
  });
}

}  // namespace kw::app

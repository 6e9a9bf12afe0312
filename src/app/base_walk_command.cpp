// kinectwalker base-walk [--surging] [--out FILE.bvh]: regenerates the shipped base walk
// (data/base_walk.bvh: the walk whose root carries the centre of mass along a smooth path), or with
// --surging the pinned-pivot walk that was the base walk before it (data/base_walk_surging.bvh;
// reference/base_walk.h).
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
  auto out = std::make_shared<std::string>();
  auto surging = std::make_shared<bool>(false);
  auto* cmd = app.add_subcommand("base-walk",
                                 "synthesise the project's base walk from normative gait curves");
  cmd->add_option("--out", *out,
                  "BVH file to write (default: data/base_walk.bvh, with --surging "
                  "data/base_walk_surging.bvh)");
  cmd->add_flag("--surging", *surging,
                "the pinned-pivot synthesis (GaitDef{}: the pelvis surges every step), the base "
                "walk before 2026-12-22");
  cmd->callback([out, surging] {
    const Skeleton sk = make_character();
    const Motion m = synthesize_base_walk(sk, *surging ? GaitDef{} : plausible_gait());
    const std::string path = !out->empty() ? *out
                             : *surging    ? surging_base_walk_path()
                                           : default_base_walk_path();
    write_motion_bvh(sk, m, path);
    std::printf("%s\n", to_json(summarize_reference(sk, m)).dump().c_str());
    std::fprintf(stderr, "wrote %s\n", path.c_str());
  });
}

}  // namespace kw::app

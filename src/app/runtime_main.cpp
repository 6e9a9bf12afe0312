// kinectwalker: the runtime program behind ./kw — reading, simulating, playing and rendering
// walks. It does not link the optimiser (kw_optimize, CMA-ES, MPI); kinectwalker-offline
// (app/offline_main.cpp) has the commands that do.
#include "app/cli_main.h"
#include "app/commands.h"

namespace {

void add_runtime_commands(CLI::App& app) {
  using namespace kw::app;
  add_reference_command(app);
  add_demo_command(app);
  add_base_walk_command(app);
  add_walk_command(app);
  add_render_command(app);
  add_convert_command(app);
  add_play_command(app);
  add_performances_command(app);
  add_soak_command(app);
}

}  // namespace

int main(int argc, char** argv) {
  return kw::app::run_cli(
      argc, argv, "kinectwalker: performance-based biped control (Lee & Kwon 2017)",
      "The optimiser's commands (robustness, tune, optimize, refine, compare, report) are "
      "kinectwalker-offline's; ./kw runs the commands of both.",
      add_runtime_commands);
}

// kinectwalker-offline: the offline program behind ./kw — the commands that optimise θ and the
// parameter table (CMA-ES, threads or MPI), test controllers on the robustness suite and compare
// or report on tables. The runtime program (app/runtime_main.cpp) links none of this.
#include "app/cli_main.h"
#include "app/commands.h"

namespace {

void add_offline_commands(CLI::App& app) {
  using namespace kw::app;
  add_robustness_command(app);
  add_stand_command(app);
  add_tune_command(app);
  add_optimize_command(app);
  add_refine_command(app);
  add_compare_command(app);
  add_report_command(app);
}

}  // namespace

int main(int argc, char** argv) {
  return kw::app::run_cli(
      argc, argv,
      "kinectwalker-offline: optimisation and evaluation of the biped controller (Lee & Kwon 2017)",
      "The runtime commands (walk, play, demo, render, reference, ...) are kinectwalker's; ./kw "
      "runs the commands of both.",
      add_offline_commands);
}

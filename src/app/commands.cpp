#include "app/commands.h"

namespace kw::app {

void add_commands(CLI::App& app) {
  add_reference_command(app);
  add_demo_command(app);
  add_base_walk_command(app);
  add_walk_command(app);
  add_robustness_command(app);
  add_render_command(app);
  add_tune_command(app);
  add_optimize_command(app);
  add_refine_command(app);
  add_compare_command(app);
  add_convert_command(app);
  add_play_command(app);
  add_performances_command(app);
  add_soak_command(app);
  add_report_command(app);
}

}  // namespace kw::app

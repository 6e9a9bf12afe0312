// Registers each subcommand of the CLI; one file per command (app/*_command.cpp). The runtime
// binary (kinectwalker, app/runtime_main.cpp) and the offline one (kinectwalker-offline,
// app/offline_main.cpp) each register their own; ./kw dispatches to either.
#pragma once

#include <CLI/CLI.hpp>

namespace kw::app {

void add_reference_command(CLI::App& app);
void add_demo_command(CLI::App& app);
void add_base_walk_command(CLI::App& app);
void add_walk_command(CLI::App& app);
void add_robustness_command(CLI::App& app);
void add_stand_command(CLI::App& app);
void add_render_command(CLI::App& app);
void add_tune_command(CLI::App& app);
void add_optimize_command(CLI::App& app);
void add_refine_command(CLI::App& app);
void add_compare_command(CLI::App& app);
void add_convert_command(CLI::App& app);
void add_play_command(CLI::App& app);
void add_performances_command(CLI::App& app);
void add_soak_command(CLI::App& app);
void add_report_command(CLI::App& app);

}  // namespace kw::app

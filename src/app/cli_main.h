// The one main() of both binaries: parse the command line into the subcommands `add_commands`
// registers and run the chosen one, errors reported on stderr (exit 2: bad input, 1: other).
#pragma once

#include <CLI/CLI.hpp>

namespace kw::app {

// `footer`: shown under the help's list of commands (empty: none).
int run_cli(int argc, char** argv, const char* description, const char* footer,
            void (*add_commands)(CLI::App&));

}  // namespace kw::app

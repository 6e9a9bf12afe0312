#include "app/cli_main.h"

#include <cstdio>
#include <exception>

#include "core/error.h"

namespace kw::app {

int run_cli(int argc, char** argv, const char* description, const char* footer,
            void (*add_commands)(CLI::App&)) {
  CLI::App app{description};
  app.footer(footer);
  app.require_subcommand(1);
  add_commands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const kw::InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace kw::app

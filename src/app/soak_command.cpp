// ./kw soak: hours of noisy input through the live loop (issue 8, docs/reliability.md; the soak
// itself is live/soak_run.h). Prints the counts, the JSON line last; exits non-zero when memory
// grew after the warm-up, the loop fell behind its pace, or the server stopped answering.
#include <cstdio>
#include <memory>

#include "app/commands.h"
#include "core/error.h"
#include "live/soak_run.h"

namespace kw::app {

void add_soak_command(CLI::App& app) {
  auto o = std::make_shared<SoakOptions>();
  auto json = std::make_shared<bool>(false);
  auto fast = std::make_shared<bool>(false);
  auto* cmd = app.add_subcommand(
      "soak", "noisy performances and bad input through the live loop for minutes or hours");
  cmd->add_option("--minutes", o->minutes, "how long, minutes of real time (default 2)");
  cmd->add_option("--seed", o->seed, "seeds the mix of performances and faults");
  cmd->add_flag("--fast", *fast, "not paced to the clock (a quick check)");
  cmd->add_option("--growth-tolerance-kb", o->growth_tolerance_kb,
                  "RSS growth after the warm-up still counted as none, kB (default 4096)");
  cmd->add_flag("--json", *json, "print only the JSON result line");
  cmd->callback([o, json, fast] {
    o->paced = !*fast;
    o->progress = !*json;
    const SoakResult r = run_soak(*o);
    const nlohmann::json& j = r.report;
    if (!*json)
      std::printf(
          "soak %.1f min: %ld frames, %ld falls, RSS %ld -> %ld kB (peak %ld), worst step "
          "%.1f ms, %s\n",
          o->minutes, j["frames"].get<long>(), j["falls"].get<long>(), j["rss_kb_warm"].get<long>(),
          j["rss_kb_final"].get<long>(), j["rss_kb_peak"].get<long>(),
          j["step_ms_worst"].get<double>(), r.ok ? "ok" : "FAILED");
    std::printf("%s\n", j.dump().c_str());
    std::fflush(stdout);
    if (!r.ok) throw InputError("soak", 0, r.failure);
  });
}

}  // namespace kw::app

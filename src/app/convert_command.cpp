// kinectwalker convert IN OUT [--from FORMAT] [--to rec|kinect-csv] [--json]
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "input/convert.h"
#include "input/read_performance.h"

namespace kw::app {
namespace {

struct ConvertArgs {
  std::string input;
  std::string output;
  std::string from = "auto";
  std::string to = "auto";
  bool json = false;
};

void run_convert(const ConvertArgs& a) {
  const InputFormat from = parse_input_format(a.from, "--from");
  const OutputFormat to = parse_output_format(a.to, "--to");
  const ConvertResult r = convert_performance(a.input, a.output, from, to);
  for (const std::string& w : r.input.warnings) {
    std::fprintf(stderr, "warning: %s: %s\n", a.input.c_str(), w.c_str());
  }
  for (const std::string& d : r.dropped) {
    std::fprintf(stderr, "warning: %s cannot hold %s: dropped\n",
                 std::string(output_format_name(r.output_format)).c_str(), d.c_str());
  }
  if (a.json) {
    nlohmann::json j;
    j["input"] = a.input;
    j["input_format"] = r.input.format;
    j["output"] = a.output;
    j["output_format"] = output_format_name(r.output_format);
    j["frames"] = r.input.frames.size();
    j["duration_s"] = r.input.duration_s();
    j["warnings"] = r.input.warnings;
    j["dropped"] = r.dropped;
    std::cout << j.dump() << "\n";
    return;
  }
  std::printf("read %zu frames (%.2f s, %s) from %s\nwrote %s (%s)\n", r.input.frames.size(),
              r.input.duration_s(), r.input.format.c_str(), a.input.c_str(), a.output.c_str(),
              std::string(output_format_name(r.output_format)).c_str());
}

}  // namespace

void add_convert_command(CLI::App& app) {
  auto args = std::make_shared<ConvertArgs>();
  auto* cmd = app.add_subcommand(
      "convert", "convert a performance (Kinect CSV, KERAAL, NTU, BVH, BlazePose, recording)");
  cmd->add_option("input", args->input, "performance file to read")->required();
  cmd->add_option("output", args->output, "file to write")->required();
  cmd->add_option("--from", args->from, "input format: " + input_format_names());
  cmd->add_option("--to", args->to,
                  "output format: auto|rec|kinect-csv (auto: .csv -> kinect-csv, else rec)");
  cmd->add_flag("--json", args->json, "print one JSON object");
  cmd->callback([args] { run_convert(*args); });
}

}  // namespace kw::app

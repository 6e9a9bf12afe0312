// kinectwalker performances [--out DIR]: writes the project's own performances (stand, wave,
// lean sideways, lean forward/back, squat, a mixed minute) as Kinect v2 recordings in the
// KinectReader CSV layout — the character's scripted routines seen by a virtual, slightly tilted
// sensor with a few millimetres of noise (src/performer/performance_script.h).
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "character/character.h"
#include "core/file_io.h"
#include "input/kinect_csv.h"
#include "performer/performance_script.h"

namespace kw::app {

void add_performances_command(CLI::App& app) {
  auto out = std::make_shared<std::string>(std::string(KW_DATA_DIR) + "/performances");
  auto* cmd = app.add_subcommand("performances",
                                 "write the project's own performances as Kinect v2 recordings");
  cmd->add_option("--out", *out, "folder to write (default: data/performances)");
  cmd->callback([out] {
    const Skeleton sk = make_character();
    std::filesystem::create_directories(*out);
    nlohmann::json written = nlohmann::json::array();
    for (const std::string& name : performance_names()) {
      const std::vector<PersonFrame> frames = render_performance(sk, name);
      const std::string path = *out + "/" + name + ".csv";
      write_file_atomic(path, format_kinect_csv(frames));
      written.push_back({{"file", path},
                         {"frames", frames.size()},
                         {"seconds", frames.back().time_s - frames.front().time_s}});
    }
    std::printf("%s\n", written.dump().c_str());
  });
}

}  // namespace kw::app

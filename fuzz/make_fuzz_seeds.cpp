// kw_fuzz_seeds OUT: writes the seeds no sample file provides — parameter tables and optimiser
// checkpoints (made by a few generations of the smoke grid on a synthetic objective, so in
// milliseconds) and WebSocket client messages — as OUT/<target>/<name>.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "fuzz/fuzz_harness.h"
#include "input/recording.h"
#include "net/pose_message.h"
#include "optimize/grid_optimizer.h"

namespace {

namespace fs = std::filesystem;
using kw::Theta;

// E = 500 + the squared distance of θ from 1 (a bowl): deterministic, instant
class BowlEvaluator : public kw::GenerationEvaluator {
 public:
  std::vector<double> evaluate(const kw::ModulationParams&,
                               const std::vector<Theta>& candidates) override {
    std::vector<double> e;
    for (const Theta& t : candidates) {
      double d2 = 0.0;
      for (double v : t.to_array()) d2 += (v - 1.0) * (v - 1.0);
      e.push_back(500.0 + d2);
    }
    return e;
  }
};

void write(const fs::path& dir, const std::string& name, const std::string& text) {
  fs::create_directories(dir);
  std::ofstream(dir / name, std::ios::binary) << text;
}

// every field of the Kinect pose message: tracking states, orientations, both hands
nlohmann::json kinect_pose(double t) {
  kw::PersonFrame f;
  f.time_s = t;
  f.has_orientations = true;
  f.hand_left = kw::HandState::kOpen;
  f.hand_right = kw::HandState::kLasso;
  for (int j = 0; j < kw::kJointCount; ++j) {
    f.positions[j] = kw::Vec3(0.01 * j, 1.0 + 0.02 * j, 2.0 - 0.03 * j);
    f.tracking[j] = static_cast<kw::TrackingState>(j % 3);
  }
  return kw::pose_message_json(f);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: kw_fuzz_seeds OUT\n");
    return 2;
  }
  const fs::path out = argv[1];
  // checkpoints after generations 1, 2, 4 and 9 (mid-stage, mid-point, finished), and the table
  kw::GridOptimizer g(kw::smoke_grid_settings(), kw::fuzz::seed_identity());
  BowlEvaluator evaluator;
  for (int generation = 1; !g.done(); ++generation) {
    g.step(evaluator);
    if (generation == 1 || generation == 2 || generation == 4 || g.done())
      write(out / "checkpoint", "generation_" + std::to_string(generation) + ".json",
            g.checkpoint().dump());
  }
  write(out / "param_table", "smoke.json", kw::to_json(g.table()).dump(1));

  const fs::path m = out / "client_message";
  write(m, "kinect_pose.json", kinect_pose(1.5).dump());
  nlohmann::json minimal = kinect_pose(0.0);
  minimal.erase("orientations");
  minimal.erase("hands");
  minimal.erase("tracking");
  write(m, "kinect_minimal.json", minimal.dump());
  kw::PersonFrame no_body;
  no_body.time_s = 2.0;
  no_body.body_present = false;
  write(m, "no_body.json", kw::write_pose_message(no_body));
  nlohmann::json landmarks = nlohmann::json::array();
  for (int i = 0; i < 33; ++i) landmarks.push_back({0.01 * i, -0.02 * i, 0.005 * i, 0.9});
  write(m, "blazepose.json",
        nlohmann::json{{"type", "pose"},
                       {"version", 1},
                       {"format", "blazepose"},
                       {"time", 3.1},
                       {"landmarks", landmarks}}
            .dump());
  for (
      const char* c :
      {R"({"type":"control","version":1,"command":"pause"})",
       R"({"type":"control","version":1,"command":"controller","controller":"baseline"})",
       R"({"type":"control","version":1,"command":"push","direction_deg":90,"force_n":300,"duration_s":0.2})",
       R"({"type":"control","version":1,"command":"recording","name":"wave.rec"})",
       R"({"type":"control","version":1,"command":"game","name":"none"})"}) {
    static int n = 0;
    write(m, "control_" + std::to_string(++n) + ".json", c);
  }

  // a recording of three frames using every field (and one without a body)
  std::vector<kw::PersonFrame> frames(3);
  for (int f = 0; f < 3; ++f) {
    frames[f].time_s = f / 30.0;
    frames[f].has_orientations = f == 1;
    frames[f].body_present = f != 2;
    frames[f].hand_left = kw::HandState::kOpen;
    for (int j = 0; j < kw::kJointCount; ++j) {
      frames[f].positions[j] = kw::Vec3(0.01 * j, 1.0 + 0.02 * j, 2.0 - 0.03 * j + 0.001 * f);
      frames[f].tracking[j] = static_cast<kw::TrackingState>(j % 3);
    }
  }
  write(out / "recording", "three_frames.rec", kw::format_recording(frames));
  return 0;
}

#include "fuzz/fuzz_harness.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "bvh/bvh.h"
#include "bvh/bvh_import.h"
#include "core/error.h"
#include "core/json_fields.h"
#include "input/blazepose.h"
#include "input/keraal.h"
#include "input/kinect_csv.h"
#include "input/ntu_skeleton.h"
#include "input/recording.h"
#include "net/client_message.h"
#include "optimize/grid_optimizer.h"
#include "params/content_hash.h"
#include "params/param_table.h"
#include "params/theta_file.h"

namespace kw::fuzz {
namespace {

bool finite(const Vec3& v) {
  return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

// what every accepted body frame promises: finite time, positions and unit orientations
void check_frame(const PersonFrame& f, const std::string& reader) {
  if (!std::isfinite(f.time_s)) broken_promise(reader + ": accepted a non-finite time");
  for (int j = 0; j < kJointCount; ++j) {
    if (!finite(f.positions[j])) broken_promise(reader + ": accepted a non-finite position");
    const Quat& q = f.orientations[j];
    if (!std::isfinite(q.norm()) || std::abs(q.norm() - 1.0) > 1e-3)
      broken_promise(reader + ": accepted a non-unit orientation");
  }
}

// what every performance reader promises: never an empty performance, only valid frames
void check_performance(const Performance& p, const std::string& reader) {
  if (p.frames.empty()) broken_promise(reader + ": returned an empty performance");
  for (const PersonFrame& f : p.frames) check_frame(f, reader);
}

// runs `read`, letting only its documented error (InputError) pass
template <typename Read>
void refused_or_accepted(Read read) {
  try {
    read();
  } catch (const InputError&) {
  }
}

// the table and checkpoint readers hash their content: besides the raw bytes, the harness tries
// the document once more with its checksum made right, so mutations reach the field checks
void with_and_without_checksum(std::string_view bytes, void (*check)(const nlohmann::json&)) {
  nlohmann::json document;
  try {
    document = json_fields::parse(std::string(bytes), "fuzz");
  } catch (const InputError&) {
    return;
  }
  refused_or_accepted([&] { check(document); });
  if (!document.is_object()) return;
  refused_or_accepted([&] {
    add_checksum(document);
    check(document);
  });
}

}  // namespace

TableIdentity seed_identity() {
  return {"base_walk.bvh", "00000000deadbeef", 15, 41, 73.0};
}

[[noreturn]] void broken_promise(const std::string& what) {
  std::fprintf(stderr, "fuzz: broken promise: %s\n", what.c_str());
  std::abort();
}

void fuzz_bvh(std::string_view bytes) {
  refused_or_accepted([&] {
    // both the guessed length unit and a fixed one, and both up axes
    const BvhClip clip = parse_bvh(std::string(bytes), "fuzz.bvh", {0.0, 'y'});
    if (clip.joints.empty() || clip.frames.empty()) broken_promise("bvh: returned an empty clip");
    for (const auto& frame : clip.frames)
      if (static_cast<int>(frame.size()) != clip.channel_count())
        broken_promise("bvh: a frame with the wrong number of values");
    parse_bvh(std::string(bytes), "fuzz.bvh", {0.01, 'z'});
    // the skeleton map and the unit and up-axis guesses on whatever parses
    const BvhImport in = import_bvh(std::string(bytes), "fuzz.bvh");
    if (in.map.pelvis < 0 || in.map.head < 0 || in.map.mapped().size() != 14)
      broken_promise("bvh: a skeleton map without all 14 bodies");
  });
}

void fuzz_kinect_csv(std::string_view bytes) {
  refused_or_accepted(
      [&] { check_performance(parse_kinect_csv(bytes, "fuzz.csv"), "kinect-csv"); });
}

void fuzz_keraal(std::string_view bytes) {
  refused_or_accepted([&] { check_performance(parse_keraal(bytes, "fuzz.txt"), "keraal"); });
}

void fuzz_ntu(std::string_view bytes) {
  refused_or_accepted(
      [&] { check_performance(parse_ntu_skeleton(bytes, "fuzz.skeleton"), "ntu"); });
}

void fuzz_blazepose(std::string_view bytes) {
  refused_or_accepted(
      [&] { check_performance(parse_blazepose_jsonl(bytes, "fuzz.jsonl"), "blazepose"); });
}

void fuzz_recording(std::string_view bytes) {
  refused_or_accepted([&] {
    const Performance p = parse_recording(bytes, "fuzz.rec");
    check_performance(p, "recording");
    // whatever is read writes back and reads back bit for bit (recording.h)
    std::string text;
    try {
      text = format_recording(p.frames);
    } catch (const std::invalid_argument& e) {
      broken_promise(std::string("recording: accepted a frame it cannot write: ") + e.what());
    }
    const Performance again = parse_recording(text, "fuzz-again.rec");
    if (again.frames != p.frames) broken_promise("recording: does not read back the same");
  });
}

void fuzz_param_table(std::string_view bytes) {
  with_and_without_checksum(bytes, [](const nlohmann::json& document) {
    const ParamTable t = param_table_from_json(document, "fuzz.json");
    // a table read writes back to a document that reads back
    param_table_from_json(to_json(t), "fuzz-again.json");
  });
}

void fuzz_checkpoint(std::string_view bytes) {
  with_and_without_checksum(bytes, [](const nlohmann::json& document) {
    const GridOptimizer g = GridOptimizer::from_checkpoint(document, "fuzz.checkpoint",
                                                           smoke_grid_settings(), seed_identity());
    // a restored state checkpoints again to a document that restores
    GridOptimizer::from_checkpoint(g.checkpoint(), "fuzz-again.checkpoint", smoke_grid_settings(),
                                   seed_identity());
  });
}

void fuzz_theta_file(std::string_view bytes) {
  refused_or_accepted([&] {
    const ThetaFile f =
        theta_file_from_json(json_fields::parse(std::string(bytes), "fuzz.json"), "fuzz.json");
    // a θ file read writes back as version 2 and reads back the same
    const nlohmann::json written = to_json(f);
    if (to_json(theta_file_from_json(written, "fuzz-again.json")) != written)
      broken_promise("theta_file: does not read back the same");
  });
}

void fuzz_client_message(std::string_view bytes) {
  refused_or_accepted([&] {
    const ClientMessage m = parse_client_message(bytes);
    if (m.kind == ClientMessage::Kind::kPose) check_frame(m.pose, "client message");
  });
}

const std::vector<Target>& targets() {
  static const std::vector<Target> all = {
      {"bvh", fuzz_bvh},
      {"kinect_csv", fuzz_kinect_csv},
      {"keraal", fuzz_keraal},
      {"ntu", fuzz_ntu},
      {"blazepose", fuzz_blazepose},
      {"recording", fuzz_recording},
      {"param_table", fuzz_param_table},
      {"checkpoint", fuzz_checkpoint},
      {"theta_file", fuzz_theta_file},
      {"client_message", fuzz_client_message},
  };
  return all;
}

}  // namespace kw::fuzz

#include "params/theta_file.h"

#include "core/file_io.h"

namespace kw {

namespace jf = json_fields;

namespace {

// the largest θ file read (tune's are ~2 kB)
constexpr size_t kMaxThetaFileBytes = size_t{1} << 20;

// the fields of a document that are not its record
bool structural(const std::string& key) {
  return key == "format" || key == "version" || key == "theta" || key == "controller";
}

nlohmann::json record_of(const nlohmann::json& document) {
  nlohmann::json record = nlohmann::json::object();
  for (const auto& [key, value] : document.items())
    if (!structural(key)) record[key] = value;
  return record;
}

// version 1 and the files before it: gains may be left out, the block too
ThetaFile legacy_theta_file(const nlohmann::json& document, const std::string& source) {
  const jf::Where top{source, ""};
  ThetaFile f;
  if (jf::find(document, "format")) jf::expect_format(document, source, kThetaFileFormatV1);
  if (const nlohmann::json* theta = jf::find(document, "theta")) {
    // tune's output: {"theta": {...}, "controller": {...}, ...}
    f.theta = theta_from_json(*theta, top / "theta");
    f.record = record_of(document);
  } else {
    // the named gains themselves
    f.theta = theta_from_json(document, top);
  }
  if (const nlohmann::json* c = jf::find(document, "controller"))
    f.controller = controller_block_from_json(*c, top / "controller", OtherFields::kRefused);
  return f;
}

}  // namespace

nlohmann::json to_json(const ThetaFile& f) {
  nlohmann::json j = f.record;
  j["format"] = kThetaFileFormat.name;
  j["version"] = kThetaFileFormat.version;
  j["theta"] = to_json(f.theta);
  j["controller"] = to_json(f.controller);
  return j;
}

ThetaFile theta_file_from_json(const nlohmann::json& document, const std::string& source) {
  const jf::Where top{source, ""};
  if (!document.is_object())
    jf::fail(top, std::string("expected a JSON object (a \"") + kThetaFileFormat.name + "\" file)");
  const nlohmann::json* format = jf::find(document, "format");
  if (!format || *format == kThetaFileFormatV1.name) return legacy_theta_file(document, source);
  jf::expect_format(document, source, kThetaFileFormat);
  ThetaFile f;
  f.theta = theta_from_json(jf::member(document, top, "theta"), top / "theta", true);
  f.controller = controller_block_from_json(jf::member(document, top, "controller"),
                                            top / "controller", OtherFields::kRefused);
  f.record = record_of(document);
  return f;
}

ThetaFile read_theta_file(const std::string& path) {
  return theta_file_from_json(jf::parse(read_text_file(path, kMaxThetaFileBytes), path), path);
}

void write_theta_file(const std::string& path, const ThetaFile& file) {
  create_parent_folder(path);
  write_file_atomic(path, to_json(file).dump(2) + "\n");
}

}  // namespace kw

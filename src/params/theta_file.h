// θ files (docs/walking.md): the ten gains, the controller they were tuned under, and what
// `kw tune` records about how it found them. `kw tune` writes them; walk, play, robustness and
// compare read them (data/theta/*.json are the shipped ones).
//
// File (JSON, written atomically), format version 2:
//   {"format": "kw-theta", "version": 2,
//    "theta": {the ten named gains, every one},
//    "controller": {the controller block: params/controller_block.h},
//    ...the record: "E", "P", "reference", "seed", "tuned_with", ... (informational)}
// Still read: version 1 ("format": "kinectwalker-theta", "version": 1) and files without a
// format (the gains under "theta" or at the top); in both, gains not named keep the baseline's
// value and the controller block may be absent.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "controller/theta.h"
#include "core/json_fields.h"
#include "params/controller_block.h"

namespace kw {

inline constexpr json_fields::FileFormat kThetaFileFormat = {"kw-theta", 2};
// the format of version 1, read but no longer written
inline constexpr json_fields::FileFormat kThetaFileFormatV1 = {"kinectwalker-theta", 1};

struct ThetaFile {
  Theta theta;
  ControllerBlock controller;
  // every other top-level field, as read or to be written (E, P, reference, tuned_with, ...)
  nlohmann::json record = nlohmann::json::object();
};

// The file as a version 2 document.
nlohmann::json to_json(const ThetaFile& file);
// Validates the format, the gains and the controller block; throws InputError naming `source`
// and the field for an unknown format or version, a missing or ill-typed field, an unknown gain
// or controller field.
ThetaFile theta_file_from_json(const nlohmann::json& document, const std::string& source);

ThetaFile read_theta_file(const std::string& path);
// Writes atomically (core/file_io.h), creating the parent folder if needed.
void write_theta_file(const std::string& path, const ThetaFile& file);

}  // namespace kw

// One entry point for every performance file: picks the reader by name, or from the file's
// extension and first line, and returns what it read.
#pragma once

#include <string>
#include <string_view>

#include "bvh/bvh_import.h"
#include "input/performance.h"

namespace kw {

enum class InputFormat { kAuto, kKinectCsv, kKeraal, kNtu, kBvh, kBlazePose, kRecording };

// "auto", "kinect-csv", "keraal", "ntu", "bvh", "blazepose", "rec"
std::string_view input_format_name(InputFormat format);
// the inverse of input_format_name; throws InputError naming `option` for an unknown name
InputFormat parse_input_format(std::string_view name, const std::string& option = "--from");
// the names accepted, for help texts: "auto|kinect-csv|keraal|ntu|bvh|blazepose|rec"
std::string input_format_names();

// The format of a file from its first bytes, then its extension: a "kw-recording" header, a BVH
// "HIERARCHY", a JSON object; else .csv, .txt (KERAAL), .skeleton, .bvh, .jsonl/.ndjson, .rec;
// else the shape of the first line (comma-separated 101 values, 175 numbers, a lone count).
// Throws InputError naming the path if nothing fits.
InputFormat detect_input_format(const std::string& path, std::string_view text);

// Reads a performance in the given format (kAuto: detect_input_format). Throws InputError naming
// the file, line and problem for anything unreadable; never returns an empty performance. `bvh`:
// how a BVH file is read (units, up axis, a name table; bvh_import.h).
Performance read_performance(const std::string& path, InputFormat format = InputFormat::kAuto,
                             const BvhImportOptions& bvh = {});

}  // namespace kw

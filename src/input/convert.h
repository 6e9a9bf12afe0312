// Converting a performance file to another format (./kw convert).
#pragma once

#include <string>
#include <string_view>

#include "input/performance.h"
#include "input/read_performance.h"

namespace kw {

enum class OutputFormat { kAuto, kRecording, kKinectCsv };

// "auto", "rec", "kinect-csv"
std::string_view output_format_name(OutputFormat format);
// throws InputError naming `option` for an unknown name
OutputFormat parse_output_format(std::string_view name, const std::string& option = "--to");
// from the file name: .csv -> kinect-csv, anything else -> rec
OutputFormat output_format_for_path(const std::string& path);

// The text of `frames` in a format (not kAuto). Throws std::invalid_argument for frames the
// format cannot hold.
std::string format_performance(const Performance& performance, OutputFormat format);
// Writes atomically. Throws InputError naming the path if the file cannot be written.
void write_performance(const std::string& path, const Performance& performance,
                       OutputFormat format);

struct ConvertResult {
  Performance input;  // what was read (warnings included)
  OutputFormat output_format = OutputFormat::kRecording;
  std::vector<std::string> dropped;  // what the output format cannot hold, e.g. "orientations"
};
// Reads `in` (format `from`, kAuto to detect), writes `out` (format `to`, kAuto from its name).
ConvertResult convert_performance(const std::string& in, const std::string& out,
                                  InputFormat from = InputFormat::kAuto,
                                  OutputFormat to = OutputFormat::kAuto);

}  // namespace kw

#include "input/convert.h"

#include <filesystem>
#include <stdexcept>

#include "core/error.h"
#include "core/file_io.h"
#include "input/kinect_csv.h"
#include "input/recording.h"
#include "input/text_fields.h"

namespace kw {

std::string_view output_format_name(OutputFormat format) {
  switch (format) {
    case OutputFormat::kAuto:
      return "auto";
    case OutputFormat::kRecording:
      return "rec";
    case OutputFormat::kKinectCsv:
      return "kinect-csv";
  }
  return "unknown";
}

OutputFormat parse_output_format(std::string_view name, const std::string& option) {
  for (OutputFormat f : {OutputFormat::kAuto, OutputFormat::kRecording, OutputFormat::kKinectCsv}) {
    if (output_format_name(f) == name) return f;
  }
  throw InputError(option, 0,
                   "unknown output format " + input_detail::quote_word(name) +
                       " (expected auto|rec|kinect-csv)");
}

OutputFormat output_format_for_path(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  for (char& c : extension) c = (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
  return extension == ".csv" ? OutputFormat::kKinectCsv : OutputFormat::kRecording;
}

std::string format_performance(const Performance& performance, OutputFormat format) {
  switch (format) {
    case OutputFormat::kRecording:
      return format_recording(performance.frames);
    case OutputFormat::kKinectCsv:
      return format_kinect_csv(performance.frames);
    case OutputFormat::kAuto:
      break;
  }
  throw std::invalid_argument("format_performance: name an output format");
}

void write_performance(const std::string& path, const Performance& performance,
                       OutputFormat format) {
  write_file_atomic(path, format_performance(performance, format));
}

ConvertResult convert_performance(const std::string& in, const std::string& out, InputFormat from,
                                  OutputFormat to) {
  ConvertResult result;
  result.input = read_performance(in, from);
  result.output_format = to == OutputFormat::kAuto ? output_format_for_path(out) : to;
  if (result.output_format == OutputFormat::kKinectCsv) {
    // what a KinectReader line has no room for
    bool orientations = false, hands = false, absent = false;
    for (const PersonFrame& f : result.input.frames) {
      orientations = orientations || f.has_orientations;
      hands = hands || f.hand_left != HandState::kUnknown || f.hand_right != HandState::kUnknown;
      absent = absent || !f.body_present;
    }
    if (orientations) result.dropped.push_back("orientations");
    if (hands) result.dropped.push_back("hand states");
    if (absent) result.dropped.push_back("joint positions of frames without a body");
  }
  std::string text;
  try {
    text = format_performance(result.input, result.output_format);
  } catch (const std::invalid_argument& e) {
    throw InputError(in, 0,
                     std::string("cannot be written as ") +
                         std::string(output_format_name(result.output_format)) + ": " + e.what());
  }
  write_file_atomic(out, text);
  return result;
}

}  // namespace kw

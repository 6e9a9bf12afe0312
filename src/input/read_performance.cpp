#include "input/read_performance.h"

#include <algorithm>
#include <array>
#include <filesystem>

#include "bvh/bvh.h"
#include "core/error.h"
#include "core/file_io.h"
#include "input/blazepose.h"
#include "input/bvh_performer.h"
#include "input/keraal.h"
#include "input/kinect_csv.h"
#include "input/ntu_skeleton.h"
#include "input/recording.h"
#include "input/text_fields.h"

namespace kw {

namespace {

using namespace input_detail;

struct FormatName {
  InputFormat format;
  std::string_view name;
};
constexpr std::array<FormatName, 7> kFormatNames = {{
    {InputFormat::kAuto, "auto"},
    {InputFormat::kKinectCsv, "kinect-csv"},
    {InputFormat::kKeraal, "keraal"},
    {InputFormat::kNtu, "ntu"},
    {InputFormat::kBvh, "bvh"},
    {InputFormat::kBlazePose, "blazepose"},
    {InputFormat::kRecording, "rec"},
}};

std::string lower(std::string s) {
  for (char& c : s) c = (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
  return s;
}

// the first line with something on it, without throwing on binary data
std::string_view first_line(std::string_view text) {
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  while (!text.empty()) {
    const size_t end = text.find_first_of("\r\n");
    const std::string_view line = trim(text.substr(0, end));
    if (!line.empty()) return line;
    if (end == std::string_view::npos) break;
    text.remove_prefix(end + 1);
  }
  return {};
}

bool starts_with_word(std::string_view line, std::string_view word) {
  return line.substr(0, word.size()) == word &&
         (line.size() == word.size() || line[word.size()] == ' ' || line[word.size()] == '\t');
}

bool is_unsigned_integer(std::string_view word) {
  return !word.empty() &&
         std::all_of(word.begin(), word.end(), [](char c) { return c >= '0' && c <= '9'; });
}

}  // namespace

std::string_view input_format_name(InputFormat format) {
  for (const FormatName& f : kFormatNames) {
    if (f.format == format) return f.name;
  }
  return "unknown";
}

std::string input_format_names() {
  std::string names;
  for (const FormatName& f : kFormatNames) {
    if (!names.empty()) names += '|';
    names += f.name;
  }
  return names;
}

InputFormat parse_input_format(std::string_view name, const std::string& option) {
  for (const FormatName& f : kFormatNames) {
    if (f.name == name) return f.format;
  }
  throw InputError(option, 0,
                   "unknown input format " + input_detail::quote_word(name) + " (expected " +
                       input_format_names() + ")");
}

InputFormat detect_input_format(const std::string& path, std::string_view text) {
  // a header that names the format decides
  const std::string_view line = first_line(text);
  if (starts_with_word(line, kRecordingFormatName)) return InputFormat::kRecording;
  if (starts_with_word(line, "HIERARCHY")) return InputFormat::kBvh;
  if (!line.empty() && line.front() == '{') return InputFormat::kBlazePose;
  // then the extension
  const std::string extension = lower(std::filesystem::path(path).extension().string());
  if (extension == ".csv") return InputFormat::kKinectCsv;
  if (extension == ".txt") return InputFormat::kKeraal;
  if (extension == ".skeleton") return InputFormat::kNtu;
  if (extension == ".bvh") return InputFormat::kBvh;
  if (extension == ".jsonl" || extension == ".ndjson") return InputFormat::kBlazePose;
  if (extension == ".rec" || extension == ".kwrec") return InputFormat::kRecording;
  if (line.empty()) throw InputError(path, 0, "empty file");
  // then the shape of the first line
  if (split_fields(line, ',').size() >= 101) return InputFormat::kKinectCsv;
  const std::vector<std::string_view> words = split_words(line);
  if (words.size() == 175) return InputFormat::kKeraal;
  if (words.size() == 1 && is_unsigned_integer(words[0])) return InputFormat::kNtu;
  throw InputError(path, 0,
                   "unknown input format (extension " +
                       input_detail::quote_word(extension.empty() ? "none" : extension) +
                       "; name one of kinect-csv, keraal, ntu, bvh, blazepose, rec with --from)");
}

Performance read_performance(const std::string& path, InputFormat format,
                             const BvhImportOptions& bvh) {
  const std::string text = read_text_file(path, kMaxFileBytes);
  if (format == InputFormat::kAuto) format = detect_input_format(path, text);
  switch (format) {
    case InputFormat::kKinectCsv:
      return parse_kinect_csv(text, path);
    case InputFormat::kKeraal:
      return parse_keraal(text, path);
    case InputFormat::kNtu:
      return parse_ntu_skeleton(text, path);
    case InputFormat::kBvh: {
      const BvhImport in = import_bvh(text, path, bvh);
      return bvh_performance(in.clip, in.map, path);
    }
    case InputFormat::kBlazePose:
      return parse_blazepose_jsonl(text, path);
    case InputFormat::kRecording:
      return parse_recording(text, path);
    case InputFormat::kAuto:
      break;
  }
  throw InputError(path, 0, "no reader for the input format");
}

}  // namespace kw

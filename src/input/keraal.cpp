// KERAAL text: each line is checked field by field; the first problem throws one InputError.
#include "input/keraal.h"

#include <cmath>

#include "core/error.h"
#include "core/file_io.h"
#include "input/performance_builder.h"
#include "input/text_fields.h"

namespace kw {

namespace {

using namespace input_detail;

constexpr int kFieldsPerJoint = 7;  // x, y, z, qw, qx, qy, qz
constexpr int kValueCount = kJointCount * kFieldsPerJoint;
const char* const kFieldNames[kFieldsPerJoint] = {"x", "y", "z", "qw", "qx", "qy", "qz"};

}  // namespace

Performance parse_keraal(std::string_view text, const std::string& source) {
  PerformanceBuilder performance("keraal", source);
  LineReader lines(text, source);
  std::string_view line;
  while (lines.next(line)) {
    if (trim(line).empty()) continue;
    const FieldParser parse(source, lines.line());
    const std::vector<std::string_view> words = split_words(line);
    if (static_cast<int>(words.size()) != kValueCount) {
      parse.fail("has " + std::to_string(words.size()) + " values, expected " +
                 std::to_string(kValueCount) + " (25 x (x, y, z, qw, qx, qy, qz))");
    }
    performance.check_room(parse);
    PersonFrame frame;
    frame.time_s = static_cast<double>(performance.size()) / kKeraalRateHz;
    frame.has_orientations = true;
    for (int j = 0; j < kJointCount; ++j) {
      const std::string joint(joint_name(j));
      double v[kFieldsPerJoint];
      for (int k = 0; k < kFieldsPerJoint; ++k) {
        const std::string what = joint + " " + kFieldNames[k];
        v[k] = k < 3 ? parse.coordinate(words[j * kFieldsPerJoint + k], what)
                     : parse.number(words[j * kFieldsPerJoint + k], what);
      }
      frame.positions[j] = Vec3(v[0], v[1], v[2]);
      frame.tracking[j] =
          frame.positions[j].isZero(0.0) ? TrackingState::kNotTracked : TrackingState::kTracked;
      frame.orientations[j] = parse.orientation(Quat(v[3], v[4], v[5], v[6]), joint);
    }
    performance.add(frame);
  }
  return std::move(performance).finish(text);
}

Performance read_keraal(const std::string& path) {
  return parse_keraal(read_text_file(path, input_detail::kMaxFileBytes), path);
}

}  // namespace kw

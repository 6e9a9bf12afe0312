// KinectReader CSV: each line is checked field by field; the first problem throws one InputError.
#include "input/kinect_csv.h"

#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "core/error.h"
#include "core/file_io.h"
#include "input/performance_builder.h"
#include "input/text_fields.h"

namespace kw {

namespace {

using namespace input_detail;

constexpr int kFieldsPerJoint = 4;  // x, y, z, tracking state
constexpr int kValueCount = 1 + kJointCount * kFieldsPerJoint;
constexpr std::int64_t kMaxTicks = std::int64_t{1} << 62;
const char* const kAxisNames[3] = {"x", "y", "z"};

// a line with no body: every joint untracked at the origin
bool is_empty_body(const PersonFrame& frame) {
  for (int j = 0; j < kJointCount; ++j) {
    if (frame.tracking[j] != TrackingState::kNotTracked || !frame.positions[j].isZero(0.0)) {
      return false;
    }
  }
  return true;
}

}  // namespace

Performance parse_kinect_csv(std::string_view text, const std::string& source) {
  PerformanceBuilder performance("kinect-csv", source);
  LineReader lines(text, source);
  std::string_view line;
  std::int64_t first_ticks = 0;
  while (lines.next(line)) {
    if (trim(line).empty()) continue;
    const FieldParser parse(source, lines.line());
    std::vector<std::string_view> fields = split_fields(line, ',');
    // the recorder ends every line with a comma
    if (fields.size() > 1 && fields.back().empty()) fields.pop_back();
    if (static_cast<int>(fields.size()) != kValueCount) {
      parse.fail("has " + std::to_string(fields.size()) + " values, expected " +
                 std::to_string(kValueCount) + " (timestamp and 25 x (x, y, z, state))");
    }
    performance.check_room(parse);
    const std::int64_t ticks = parse.integer(fields[0], 0, kMaxTicks, "timestamp in 100 ns ticks");
    PersonFrame frame;
    if (performance.empty()) first_ticks = ticks;
    frame.time_s = static_cast<double>(ticks - first_ticks) / kKinectTicksPerSecond;
    for (int j = 0; j < kJointCount; ++j) {
      const std::string joint(joint_name(j));
      const int first = 1 + j * kFieldsPerJoint;
      for (int axis = 0; axis < 3; ++axis) {
        frame.positions[j][axis] =
            parse.coordinate(fields[first + axis], joint + " " + kAxisNames[axis]);
      }
      frame.tracking[j] =
          static_cast<TrackingState>(parse.integer(fields[first + 3], 0, 2, joint + " state"));
    }
    frame.body_present = !is_empty_body(frame);
    performance.add(frame);
  }
  return std::move(performance).finish(text, "timestamp");
}

Performance read_kinect_csv(const std::string& path) {
  return parse_kinect_csv(read_text_file(path, input_detail::kMaxFileBytes), path);
}

std::string format_kinect_csv(const std::vector<PersonFrame>& frames) {
  std::string out;
  out.reserve(frames.size() * 1200);
  for (size_t f = 0; f < frames.size(); ++f) {
    const PersonFrame& frame = frames[f];
    if (!std::isfinite(frame.time_s) || frame.time_s < 0 ||
        frame.time_s * kKinectTicksPerSecond > static_cast<double>(kMaxTicks)) {
      throw std::invalid_argument("kinect-csv: frame " + std::to_string(f) + " has time " +
                                  format_double(frame.time_s) + " s (must be >= 0 and finite)");
    }
    out += std::to_string(std::llround(frame.time_s * kKinectTicksPerSecond));
    out += ',';
    for (int j = 0; j < kJointCount; ++j) {
      // a frame without a body is written as untracked joints at the origin
      const Vec3 p = frame.body_present ? frame.positions[j] : Vec3::Zero();
      const int state = frame.body_present ? static_cast<int>(frame.tracking[j]) : 0;
      if (!p.allFinite() || p.cwiseAbs().maxCoeff() > kMaxAbsCoordinate) {
        throw std::invalid_argument("kinect-csv: frame " + std::to_string(f) + " joint " +
                                    std::string(joint_name(j)) + " is not finite or absurd");
      }
      for (int axis = 0; axis < 3; ++axis) {
        out += format_double(p[axis]);
        out += ',';
      }
      out += std::to_string(state);
      out += ',';
    }
    out += '\n';
  }
  return out;
}

}  // namespace kw

// The recording format: a header line naming format and version, then one checked line per frame.
#include "input/recording.h"

#include <cmath>
#include <stdexcept>

#include "core/error.h"
#include "core/file_io.h"
#include "input/performance_builder.h"
#include "input/text_fields.h"

namespace kw {

namespace {

using namespace input_detail;

constexpr int kFrameFields = 5;  // t, body_present, hand_left, hand_right, has_orientations
constexpr int kPositionFields = kJointCount * 4;
constexpr int kOrientationFields = kJointCount * 4;
const char* const kAxisNames[3] = {"x", "y", "z"};
const char* const kQuaternionNames[4] = {"qw", "qx", "qy", "qz"};

bool is_unit(const Quat& q) {
  return q.coeffs().allFinite() && std::abs(q.norm() - 1.0) <= kUnitQuaternionTolerance;
}

// one value and the space before it
void append_field(std::string& out, const std::string& value) {
  out += ' ';
  out += value;
}

[[noreturn]] void refuse(size_t frame, const std::string& problem) {
  throw std::invalid_argument("kw-recording: frame " + std::to_string(frame) + " " + problem);
}

}  // namespace

std::string format_recording(const std::vector<PersonFrame>& frames) {
  std::string out = std::string(kRecordingFormatName) + " " + std::to_string(kRecordingVersion) +
                    "\n# t body_present hand_left hand_right has_orientations, 25 x (x y z state),"
                    " with orientations 25 x (qw qx qy qz); Kinect v2 camera space, m, s\n#";
  for (int j = 0; j < kJointCount; ++j) append_field(out, std::string(joint_name(j)));
  out += '\n';
  for (size_t f = 0; f < frames.size(); ++f) {
    const PersonFrame& frame = frames[f];
    if (!std::isfinite(frame.time_s) || std::abs(frame.time_s) > kMaxAbsTime) {
      refuse(f, "has time " + format_double(frame.time_s));
    }
    out += format_double(frame.time_s);
    out += frame.body_present ? " 1 " : " 0 ";
    out += std::to_string(static_cast<int>(frame.hand_left)) + " ";
    out += std::to_string(static_cast<int>(frame.hand_right));
    out += frame.has_orientations ? " 1" : " 0";
    for (int j = 0; j < kJointCount; ++j) {
      const Vec3& p = frame.positions[j];
      if (!p.allFinite() || p.cwiseAbs().maxCoeff() > kMaxAbsCoordinate) {
        refuse(f, std::string(joint_name(j)) + " position is not finite or absurd");
      }
      for (int axis = 0; axis < 3; ++axis) append_field(out, format_double(p[axis]));
      append_field(out, std::to_string(static_cast<int>(frame.tracking[j])));
    }
    if (frame.has_orientations) {
      for (int j = 0; j < kJointCount; ++j) {
        const Quat& q = frame.orientations[j];
        if (!is_unit(q)) refuse(f, std::string(joint_name(j)) + " orientation is not unit");
        for (double c : {q.w(), q.x(), q.y(), q.z()}) append_field(out, format_double(c));
      }
    }
    out += '\n';
  }
  return out;
}

void write_recording(const std::string& path, const std::vector<PersonFrame>& frames) {
  write_file_atomic(path, format_recording(frames));
}

Performance parse_recording(std::string_view text, const std::string& source) {
  PerformanceBuilder performance("rec", source);
  LineReader lines(text, source);
  std::string_view line;
  if (!lines.next_nonblank(line)) throw InputError(source, 0, "empty file");
  {
    // the header: format name and version
    const FieldParser parse(source, lines.line());
    const std::vector<std::string_view> header = split_words(line);
    const std::string expected =
        std::string(kRecordingFormatName) + " " + std::to_string(kRecordingVersion);
    if (header.empty() || header[0] != kRecordingFormatName) {
      parse.fail("not a kinectwalker recording (expected '" + expected +
                 "' on the first line, got " + quote_word(trim(line)) + ")");
    }
    if (header.size() != 2) parse.fail("expected '" + expected + "' on the first line");
    const std::int64_t version = parse.integer(header[1], 0, 1'000'000'000, "version");
    if (version != kRecordingVersion) {
      parse.fail("unsupported kw-recording version " + std::to_string(version) +
                 " (this program reads version " + std::to_string(kRecordingVersion) + ")");
    }
  }
  while (lines.next(line)) {
    const std::string_view content = trim(line);
    if (content.empty() || content.front() == '#') continue;
    const FieldParser parse(source, lines.line());
    performance.check_room(parse);
    const std::vector<std::string_view> v = split_words(content);
    if (static_cast<int>(v.size()) < kFrameFields) {
      parse.fail("has " + std::to_string(v.size()) + " values, expected at least " +
                 std::to_string(kFrameFields + kPositionFields));
    }
    PersonFrame frame;
    frame.time_s = parse.number(v[0], "t");
    if (std::abs(frame.time_s) > kMaxAbsTime) parse.fail("absurd time " + quote_word(v[0]));
    frame.body_present = parse.integer(v[1], 0, 1, "body_present") == 1;
    frame.hand_left = static_cast<HandState>(parse.integer(v[2], 0, 4, "hand_left"));
    frame.hand_right = static_cast<HandState>(parse.integer(v[3], 0, 4, "hand_right"));
    frame.has_orientations = parse.integer(v[4], 0, 1, "has_orientations") == 1;
    const size_t expected =
        kFrameFields + kPositionFields + (frame.has_orientations ? kOrientationFields : 0);
    if (v.size() != expected) {
      parse.fail("has " + std::to_string(v.size()) + " values, expected " +
                 std::to_string(expected) +
                 (frame.has_orientations ? " (with orientations)" : " (without orientations)"));
    }
    for (int j = 0; j < kJointCount; ++j) {
      const std::string joint(joint_name(j));
      const size_t first = kFrameFields + 4 * j;
      for (int axis = 0; axis < 3; ++axis) {
        frame.positions[j][axis] =
            parse.coordinate(v[first + axis], joint + " " + kAxisNames[axis]);
      }
      frame.tracking[j] =
          static_cast<TrackingState>(parse.integer(v[first + 3], 0, 2, joint + " state"));
    }
    if (frame.has_orientations) {
      for (int j = 0; j < kJointCount; ++j) {
        const std::string joint(joint_name(j));
        const size_t first = kFrameFields + kPositionFields + 4 * j;
        double q[4];
        for (int k = 0; k < 4; ++k)
          q[k] = parse.number(v[first + k], joint + " " + kQuaternionNames[k]);
        // kept exactly as written (no renormalising), so a round trip is exact
        frame.orientations[j] = Quat(q[0], q[1], q[2], q[3]);
        if (!is_unit(frame.orientations[j])) {
          parse.fail(joint + " orientation is not a unit quaternion (norm " +
                     format_double(frame.orientations[j].norm()) + ")");
        }
      }
    }
    performance.add(frame);
  }
  // the header was there, so the text is not empty: "no frames"
  return std::move(performance).finish(text);
}

Performance read_recording(const std::string& path) {
  return parse_recording(read_text_file(path, input_detail::kMaxFileBytes), path);
}

}  // namespace kw

// The project's own recording format (docs/recording_format.md): versioned text, one body frame
// per line, every PersonFrame field, numbers in the shortest form that reads back exactly, so
// parse_recording(format_recording(frames)) == frames bit for bit.
//
//   kw-recording 1
//   # comment lines start with '#'
//   t body_present hand_left hand_right has_orientations  25 x (x y z state)  [25 x (qw qx qy qz)]
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "input/performance.h"

namespace kw {

inline constexpr std::string_view kRecordingFormatName = "kw-recording";
inline constexpr int kRecordingVersion = 1;

// The text of a recording. Throws std::invalid_argument for a frame the format refuses on reading
// (a non-finite or absurd number, a non-unit orientation), so whatever is written reads back.
std::string format_recording(const std::vector<PersonFrame>& frames);
// Writes atomically (core/file_io.h). Throws InputError if the file cannot be written.
void write_recording(const std::string& path, const std::vector<PersonFrame>& frames);

// Parses a recording; refuses another format or version. Times are kept as written (frames
// that do not advance in time are reported in the warnings, not dropped). Throws InputError
// naming source, line and field.
Performance parse_recording(std::string_view text, const std::string& source);
Performance read_recording(const std::string& path);

}  // namespace kw

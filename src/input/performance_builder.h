// The end every line-per-frame reader of the input layer shares (Kinect CSV, BlazePose JSONL,
// KERAAL, recordings): frames kept in file order up to kMaxFrames, a frame whose time is not
// after the previous one counted and warned about, and a file without frames refused. Internal to
// src/input.
#pragma once

#include <string>
#include <string_view>

#include "input/performance.h"
#include "input/text_fields.h"

namespace kw::input_detail {

class PerformanceBuilder {
 public:
  // `format` is the reader's name (Performance::format); `source` must outlive the builder
  PerformanceBuilder(std::string format, const std::string& source);

  // refuses one frame more than kMaxFrames, at the line `parse` reads
  void check_room(const FieldParser& parse) const;
  void add(const PersonFrame& frame);
  bool empty() const { return performance_.frames.empty(); }
  int size() const { return static_cast<int>(performance_.frames.size()); }

  // The performance read from `text`: InputError "empty file" (no text) or "no frames"; with a
  // warning of the frames whose `time_name` ("time", "timestamp") was not after the previous one.
  Performance finish(std::string_view text, const std::string& time_name = "time") &&;

 private:
  Performance performance_;
  const std::string& source_;
  int not_increasing_ = 0;
};

}  // namespace kw::input_detail

#include "input/performance_builder.h"

#include "core/error.h"

namespace kw::input_detail {

PerformanceBuilder::PerformanceBuilder(std::string format, const std::string& source)
    : source_(source) {
  performance_.format = std::move(format);
  performance_.source = source;
}

void PerformanceBuilder::check_room(const FieldParser& parse) const {
  if (size() == kMaxFrames) parse.fail("more than " + std::to_string(kMaxFrames) + " frames");
}

void PerformanceBuilder::add(const PersonFrame& frame) {
  if (!empty() && frame.time_s <= performance_.frames.back().time_s) ++not_increasing_;
  performance_.frames.push_back(frame);
}

Performance PerformanceBuilder::finish(std::string_view text, const std::string& time_name) && {
  if (empty()) throw InputError(source_, 0, text.empty() ? "empty file" : "no frames");
  if (not_increasing_ > 0) {
    performance_.warnings.push_back(std::to_string(not_increasing_) + " frames with a " +
                                    time_name + " not after the previous one");
  }
  return std::move(performance_);
}

}  // namespace kw::input_detail

#include "live/live_source.h"

namespace kw {

LiveSource::LiveSource(WebServer& server, const FrameSanitizerOptions& options)
    : server_(server), sanitizer_(options) {}

const PersonFrame* LiveSource::next() {
  ReceivedPose received;
  if (!server_.take_pose(&received)) return nullptr;
  ++poses_taken_;
  cleaned_.clear();
  sanitizer_.push(received.frame, cleaned_);
  // the newest frame the sanitizer did not fill in (a gap before it comes out as missing ones)
  for (auto it = cleaned_.rbegin(); it != cleaned_.rend(); ++it)
    if (!it->missing) {
      current_ = it->frame;
      return &current_;
    }
  return nullptr;
}

}  // namespace kw

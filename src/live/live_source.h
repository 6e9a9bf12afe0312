// Live poses from the web server as a 30 Hz input stream for the live loop (docs/design.md §10):
// per tick the newest pose that arrived since the last one (the rest of a burst is superseded in
// the server's mailbox), cleaned by the frame sanitizer; none when nothing usable arrived, so the
// loop reuses the previous pose. Never blocks: a stalled client only means none for a while.
#pragma once

#include <vector>

#include "input/frame_sanitizer.h"
#include "live/pose_source.h"
#include "net/web_server.h"

namespace kw {

class LiveSource : public PoseSource {
 public:
  // `server` must outlive the source
  explicit LiveSource(WebServer& server, const FrameSanitizerOptions& options = {});

  // the frame for this tick, or nullptr when none arrived (or the sanitizer found it missing);
  // valid until the next call
  const PersonFrame* next() override;
  std::string name() const override { return "ws"; }

  const FrameSanitizerStats& sanitizer_stats() const { return sanitizer_.stats(); }
  long poses_taken() const { return poses_taken_; }  // frames taken from the mailbox

 private:
  WebServer& server_;
  FrameSanitizer sanitizer_;
  std::vector<SanitizedFrame> cleaned_;
  PersonFrame current_;
  long poses_taken_ = 0;
};

}  // namespace kw

// The soak's input as a pose source (./kw soak, issue 8, docs/reliability.md): the soak mix's
// frames (soak_mix.h), a segment at a time either fed in-process (NaN and absurd joints reach the
// sanitizer as a file's would) or sent over the WebSocket by a connected client (soak_client.h),
// with the mix's faults done on the way: gaps, stalls and bursts, garbage and oversized messages,
// floods, resets (through the client), and blow-ups and pushes (to the session).
#pragma once

#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "input/frame_sanitizer.h"
#include "live/live_source.h"
#include "live/play_session.h"
#include "live/pose_source.h"
#include "live/soak_client.h"
#include "live/soak_mix.h"
#include "net/web_server.h"

namespace kw {

class SoakSource : public PoseSource {
 public:
  // `server` must outlive the source; the client connects to it at once
  SoakSource(std::vector<SoakPerformance> performances, const SoakMixOptions& options,
             WebServer& server);

  // The tick's faults, before its frame: call once a tick, before next() (PlayLoop::before_tick).
  void disturb(PlaySession& session);
  const PersonFrame* next() override;
  std::string name() const override { return "soak"; }

  // stops the client (the server's last check needs a fresh one); its reconnects so far
  long stop_client();

  const SoakMix& mix() const { return mix_; }
  const std::map<std::string, long>& events() const { return events_; }  // by soak_event_name
  long blow_ups() const { return blow_ups_; }
  long pushes() const { return pushes_; }
  // the sanitizers' counts: the WebSocket's and the in-process input's
  const FrameSanitizerStats& live_stats() const { return live_.sanitizer_stats(); }
  const FrameSanitizerStats& direct_stats() const { return direct_cleaner_.stats(); }

 private:
  void send_pose(const PersonFrame& frame);

  SoakMix mix_;
  std::mt19937 random_;  // the garbage and the kinds of faults
  LiveSource live_;
  std::unique_ptr<SoakClient> client_;
  FrameSanitizer direct_cleaner_;
  std::vector<SanitizedFrame> cleaned_;
  SoakMix::Tick tick_;
  long k_ = 0;                 // the tick
  long held_back_until_ = -1;  // a stall: no frames until this tick, then a burst
  std::vector<std::string> burst_;
  long skip_until_ = -1;  // a gap
  std::map<std::string, long> events_;
  long blow_ups_ = 0, pushes_ = 0;
};

}  // namespace kw

#include "live/soak_source.h"

#include <cmath>
#include <utility>

#include "net/pose_message.h"

namespace kw {
namespace {

// the pose message of a frame (docs/protocol.md): its joints and tracking states
std::string pose_message(const PersonFrame& f) {
  return write_pose_message(f, {.orientations = false, .hands = false});
}

// a garbage message of one of several kinds, from the mix's random numbers
std::string garbage(std::mt19937& random) {
  switch (std::uniform_int_distribution<int>(0, 5)(random)) {
    case 0:
      return "{\"type\":\"pose\",\"version\":1,\"time\":NaN}";
    case 1:
      return "{\"type\":\"pose\",\"version\":1,\"time\":1,\"joints\":[[1,2]]}";
    case 2:
      return "[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[]]]]]]]]]]]]]]]]]]]]";
    case 3:
      return "{\"type\":\"control\",\"version\":1,\"command\":\"recording\",\"name\":\"../../etc/"
             "passwd\"}";
    case 4:
      return "{\"type\":\"pose\",\"version\":2}";
    default: {
      std::string s(std::uniform_int_distribution<int>(1, 300)(random), '\0');
      for (char& c : s) c = static_cast<char>(std::uniform_int_distribution<int>(0, 255)(random));
      return s;
    }
  }
}

}  // namespace

SoakSource::SoakSource(std::vector<SoakPerformance> performances, const SoakMixOptions& options,
                       WebServer& server)
    : mix_(std::move(performances), options),
      random_(options.seed + 1),
      live_(server),
      client_(std::make_unique<SoakClient>(server.port())) {}

void SoakSource::disturb(PlaySession& session) {
  tick_ = mix_.next();
  if (tick_.event != SoakEvent::kNone) ++events_[soak_event_name(tick_.event)];
  switch (tick_.event) {
    case SoakEvent::kGap:
      skip_until_ = k_ + tick_.gap_frames;
      break;
    case SoakEvent::kStall:
      held_back_until_ = k_ + std::lround(tick_.stall_s * kPoseRateHz);
      break;
    case SoakEvent::kGarbage: {
      const int kind = std::uniform_int_distribution<int>(0, 3)(random_);
      client_->send(kind == 0   ? SoakClient::Kind::kBinary
                    : kind == 1 ? SoakClient::Kind::kOversized
                                : SoakClient::Kind::kText,
                    garbage(random_));
      break;
    }
    case SoakEvent::kFlood:
      client_->send(std::uniform_int_distribution<int>(0, 1)(random_)
                        ? SoakClient::Kind::kFloodThenVanish
                        : SoakClient::Kind::kHalfFrameThenVanish,
                    pose_message(tick_.frame));
      break;
    case SoakEvent::kControlReset:
      client_->send(SoakClient::Kind::kText, R"({"type":"control","version":1,"command":"reset"})");
      break;
    case SoakEvent::kBlowUp:
      // the simulation driven to NaN: the fall check must catch it and the session reset
      session.walker().simulation().inject_nan_velocities();
      ++blow_ups_;
      break;
    case SoakEvent::kPush:
      session.walker().push_once(Vec3(0, 3000, 0), 0.2);
      ++pushes_;
      break;
    default:
      break;
  }
}

const PersonFrame* SoakSource::next() {
  const PersonFrame* input = nullptr;
  const bool gap = k_ < skip_until_;
  if (tick_.direct) {
    // in-process input: NaN and absurd joints reach the sanitizer as a file's would
    cleaned_.clear();
    if (!gap) direct_cleaner_.push(tick_.frame, cleaned_);
    for (auto it = cleaned_.rbegin(); it != cleaned_.rend(); ++it)
      if (!it->missing) {
        input = &it->frame;
        break;
      }
    live_.next();  // drain the mailbox
  } else {
    if (!gap) send_pose(tick_.frame);
    input = live_.next();
  }
  ++k_;
  return input;
}

// over the WebSocket, or held back during a stall and then sent all at once
void SoakSource::send_pose(const PersonFrame& frame) {
  if (k_ < held_back_until_) {
    burst_.push_back(pose_message(frame));
    return;
  }
  for (std::string& m : burst_) client_->send(SoakClient::Kind::kText, std::move(m));
  burst_.clear();
  client_->send(SoakClient::Kind::kText, pose_message(frame));
}

long SoakSource::stop_client() {
  const long reconnects = client_ ? client_->reconnects() : 0;
  client_.reset();
  return reconnects;
}

}  // namespace kw

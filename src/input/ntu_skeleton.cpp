// NTU RGB+D .skeleton: read record by record with the frame, body and joint being read named in
// every error; the first problem throws one InputError.
#include "input/ntu_skeleton.h"

#include <cmath>
#include <cstdint>
#include <limits>

#include "core/error.h"
#include "core/file_io.h"
#include "input/text_fields.h"

namespace kw {

namespace {

using namespace input_detail;

constexpr int kBodyInfoValues = 10;
constexpr int kJointValues = 12;
constexpr int kMaxClippedEdges = 15;  // FrameEdges bits: right, left, top, bottom

struct Body {
  std::uint64_t id = 0;
  PersonFrame frame;
};

class NtuParser {
 public:
  NtuParser(std::string_view text, const std::string& source)
      : text_(text), source_(source), lines_(text, source) {}

  Performance run() {
    performance_.format = "ntu";
    performance_.source = source_;
    std::string_view line;
    if (!lines_.next_nonblank(line)) {
      throw InputError(source_, 0, text_.empty() ? "empty file" : "no frames");
    }
    const std::vector<std::string_view> count_words = split_words(line);
    const FieldParser parse(source_, lines_.line());
    if (count_words.size() != 1) {
      parse.fail("expected the frame count alone on the first line, got " +
                 std::to_string(count_words.size()) + " values");
    }
    frame_count_ = static_cast<int>(parse.integer(count_words[0], 0, kMaxFrames, "frame count"));
    if (frame_count_ == 0) parse.fail("frame count 0: no frames");
    // no reserve from the declared count: a short file must not allocate for a huge claim
    for (frame_ = 1; frame_ <= frame_count_; ++frame_) read_frame();
    // anything after the last frame is reported, not read
    int extra = 0;
    while (lines_.next_nonblank(line)) ++extra;
    if (extra > 0) {
      performance_.warnings.push_back(std::to_string(extra) + " lines after the last of " +
                                      std::to_string(frame_count_) + " frames ignored");
    }
    if (switches_ > 0) {
      performance_.warnings.push_back("the followed body left the view; switched to another " +
                                      std::to_string(switches_) + " times");
    }
    return std::move(performance_);
  }

 private:
  // the next non-blank line as words, or an error saying what was expected
  std::vector<std::string_view> need(const std::string& expected) {
    std::string_view line;
    if (!lines_.next_nonblank(line)) {
      throw InputError(source_, lines_.line(),
                       "file ends inside frame " + std::to_string(frame_) + " of " +
                           std::to_string(frame_count_) + " (expected " + expected + ")");
    }
    return split_words(line);
  }

  void expect_count(const std::vector<std::string_view>& words, size_t count,
                    const std::string& what) const {
    if (words.size() != count) {
      FieldParser(source_, lines_.line())
          .fail(what + " has " + std::to_string(words.size()) + " values, expected " +
                std::to_string(count));
    }
  }

  void read_frame() {
    const std::string where = "frame " + std::to_string(frame_);
    const std::vector<std::string_view> count = need("the body count of " + where);
    expect_count(count, 1, "the body count line of " + where);
    const int body_count =
        static_cast<int>(FieldParser(source_, lines_.line())
                             .integer(count[0], 0, kKinectMaxBodies, "body count of " + where));
    std::vector<Body> bodies(body_count);
    for (int b = 0; b < body_count; ++b)
      read_body(where + " body " + std::to_string(b + 1), bodies[b]);
    follow(bodies);
  }

  void read_body(const std::string& where, Body& body) {
    std::vector<std::string_view> info = need("the info line of " + where);
    expect_count(info, kBodyInfoValues, "the info line of " + where);
    {
      const FieldParser parse(source_, lines_.line());
      body.id = parse.unsigned_integer(info[0], "bodyID of " + where);
      parse.integer(info[1], 0, kMaxClippedEdges, "clippedEdges of " + where);
      parse.integer(info[2], 0, 1, "handLeftConfidence of " + where);
      const auto left = parse.integer(info[3], 0, 4, "handLeftState of " + where);
      parse.integer(info[4], 0, 1, "handRightConfidence of " + where);
      const auto right = parse.integer(info[5], 0, 4, "handRightState of " + where);
      parse.integer(info[6], 0, 1, "isRestricted of " + where);
      parse.number(info[7], "leanX of " + where);
      parse.number(info[8], "leanY of " + where);
      parse.integer(info[9], 0, 2, "trackingState of " + where);
      body.frame.hand_left = static_cast<HandState>(left);
      body.frame.hand_right = static_cast<HandState>(right);
    }
    const std::vector<std::string_view> joints = need("the joint count of " + where);
    expect_count(joints, 1, "the joint count line of " + where);
    {
      const FieldParser parse(source_, lines_.line());
      const auto joint_count = parse.integer(joints[0], 0, kMaxFrames, "joint count of " + where);
      if (joint_count != kJointCount) {
        parse.fail("joint count " + std::to_string(joint_count) + " of " + where + " (expected " +
                   std::to_string(kJointCount) + ", the Kinect v2 body)");
      }
    }
    PersonFrame& frame = body.frame;
    frame.time_s = (frame_ - 1) / kNtuRateHz;
    frame.has_orientations = true;
    for (int j = 0; j < kJointCount; ++j) {
      const std::string joint = where + " " + std::string(joint_name(j));
      const std::vector<std::string_view> v = need(joint);
      expect_count(v, kJointValues, joint);
      const FieldParser parse(source_, lines_.line());
      frame.positions[j] =
          Vec3(parse.coordinate(v[0], joint + " x"), parse.coordinate(v[1], joint + " y"),
               parse.coordinate(v[2], joint + " z"));
      parse.any_number(v[3], joint + " depthX");
      parse.any_number(v[4], joint + " depthY");
      parse.any_number(v[5], joint + " colorX");
      parse.any_number(v[6], joint + " colorY");
      const Quat q(parse.number(v[7], joint + " orientW"), parse.number(v[8], joint + " orientX"),
                   parse.number(v[9], joint + " orientY"), parse.number(v[10], joint + " orientZ"));
      frame.tracking[j] = static_cast<TrackingState>(parse.integer(v[11], 0, 2, joint + " state"));
      frame.orientations[j] = parse.orientation(q, joint);
    }
  }

  // keeps following the same body ID; when it is gone, takes the body nearest where it was
  void follow(const std::vector<Body>& bodies) {
    const Body* chosen = nullptr;
    for (const Body& body : bodies) {
      if (following_ && body.id == followed_id_) chosen = &body;
    }
    if (!chosen && !bodies.empty()) {
      double nearest = std::numeric_limits<double>::infinity();
      for (const Body& body : bodies) {
        const double distance =
            following_ ? (body.frame.at(Joint::kSpineBase) - last_spine_base_).norm() : 0.0;
        if (distance < nearest) {
          nearest = distance;
          chosen = &body;
        }
      }
      if (following_) ++switches_;
      following_ = true;
      followed_id_ = chosen->id;
    }
    PersonFrame frame;
    if (chosen) {
      frame = chosen->frame;
      last_spine_base_ = frame.at(Joint::kSpineBase);
    } else {
      frame.time_s = (frame_ - 1) / kNtuRateHz;
      frame.body_present = false;
    }
    performance_.frames.push_back(frame);
  }

  std::string_view text_;
  const std::string& source_;
  LineReader lines_;
  Performance performance_;
  int frame_count_ = 0;
  int frame_ = 0;  // the frame being read, from 1
  bool following_ = false;
  std::uint64_t followed_id_ = 0;
  Vec3 last_spine_base_ = Vec3::Zero();
  int switches_ = 0;
};

}  // namespace

Performance parse_ntu_skeleton(std::string_view text, const std::string& source) {
  return NtuParser(text, source).run();
}

Performance read_ntu_skeleton(const std::string& path) {
  return parse_ntu_skeleton(read_text_file(path, input_detail::kMaxFileBytes), path);
}

}  // namespace kw

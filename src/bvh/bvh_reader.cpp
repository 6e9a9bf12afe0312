// Reading BVH text. The hierarchy is read word by word with line numbers kept; the motion is
// scanned line by line straight off the buffer with std::from_chars (a CMU file's ~300k numbers
// in milliseconds). The first problem found throws one InputError; nothing partial is returned.
#include <charconv>
#include <cmath>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "bvh/bvh.h"
#include "bvh/bvh_detail.h"
#include "core/error.h"
#include "core/file_io.h"
#include "core/line_reader.h"
#include "core/number_list.h"
#include "core/text_split.h"

namespace kw {

namespace {

using namespace bvh_detail;

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    const auto lower = [](char c) { return (c >= 'A' && c <= 'Z') ? char(c - 'A' + 'a') : c; };
    if (lower(a[i]) != lower(b[i])) return false;
  }
  return true;
}

// without BVH white space (also \v and \f) at either end
std::string_view trim_space(std::string_view s) {
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

struct Word {
  std::string_view text;
  int line = 0;
};

// the hierarchy's words, line by line; braces are words of their own even when glued on
class HierarchyLexer {
 public:
  HierarchyLexer(LineReader& scanner, const std::string& source)
      : scanner_(scanner), source_(source) {}

  bool peek(Word& word) {
    while (next_ == words_.size()) {
      if (!load_line()) return false;
    }
    word = {words_[next_], scanner_.line()};
    return true;
  }

  bool take(Word& word) {
    if (!peek(word)) return false;
    ++next_;
    return true;
  }

  // the words left on the current line, consumed
  std::vector<std::string_view> rest_of_line() {
    std::vector<std::string_view> rest(words_.begin() + next_, words_.end());
    next_ = words_.size();
    return rest;
  }

  int line() const { return scanner_.line(); }

 private:
  bool load_line() {
    std::string_view line;
    if (!scanner_.next(line)) return false;
    next_ = 0;
    if (!split_words(line, words_, "{}", kMaxWordsPerHierarchyLine))
      throw InputError(source_, scanner_.line(),
                       "more than " + std::to_string(kMaxWordsPerHierarchyLine) +
                           " words on one hierarchy line");
    return true;
  }

  LineReader& scanner_;
  const std::string& source_;
  std::vector<std::string_view> words_;
  size_t next_ = 0;
};

class BvhParser {
 public:
  BvhParser(const std::string& text, const std::string& source, double length_scale, char up_axis)
      : source_(source),
        length_scale_(length_scale),
        up_axis_(up_axis),
        scanner_(text, source_, ControlBytes::kAllowed),
        lexer_(scanner_, source_) {}

  BvhClip run() {
    parse_hierarchy();
    parse_motion();
    return std::move(clip_);
  }

 private:
  [[noreturn]] void fail(int line, const std::string& problem) const {
    throw InputError(source_, line, problem);
  }

  // HIERARCHY, one ROOT block, then MOTION on a line of its own
  void parse_hierarchy() {
    Word word;
    if (!lexer_.take(word)) fail(0, "empty file (expected HIERARCHY)");
    if (!iequals(word.text, "HIERARCHY")) {
      fail(word.line, "expected HIERARCHY at the start, got " + quote_word(word.text));
    }
    expect_end_of_line("HIERARCHY");
    if (!lexer_.take(word)) fail(lexer_.line(), "file ends after HIERARCHY (expected ROOT)");
    if (!iequals(word.text, "ROOT")) fail(word.line, "expected ROOT, got " + quote_word(word.text));
    parse_joint(-1, 1, word.line);

    if (!lexer_.take(word)) fail(lexer_.line(), "file ends after the hierarchy (missing MOTION)");
    if (iequals(word.text, "ROOT")) {
      fail(word.line, "a second ROOT (one skeleton per file is supported)");
    }
    if (word.text == "}") fail(word.line, "unbalanced braces: '}' with no open joint");
    if (!iequals(word.text, "MOTION")) {
      fail(word.line, "expected MOTION after the hierarchy, got " + quote_word(word.text));
    }
    expect_end_of_line("MOTION");
  }

  void expect_end_of_line(std::string_view after) {
    const int line = lexer_.line();
    const std::vector<std::string_view> rest = lexer_.rest_of_line();
    if (!rest.empty()) {
      fail(line, "unexpected " + quote_word(rest.front()) + " after " + std::string(after));
    }
  }

  void expect_open_brace(const std::string& what, int open_line) {
    Word word;
    if (!lexer_.take(word)) fail(lexer_.line(), "file ends before '{' of " + what);
    if (word.text != "{") {
      fail(word.line, "expected '{' after " + what + " (line " + std::to_string(open_line) +
                          "), got " + quote_word(word.text));
    }
  }

  // the words after ROOT/JOINT/End name it; a trailing '{' opens the block on the same line
  std::string read_name(std::string_view keyword, int line, bool& brace_on_line) {
    std::vector<std::string_view> words = lexer_.rest_of_line();
    brace_on_line = !words.empty() && words.back() == "{";
    if (brace_on_line) words.pop_back();
    std::string name;
    for (std::string_view word : words) {
      if (word == "{" || word == "}") fail(line, "unexpected " + quote_word(word) + " in a name");
      if (!name.empty()) name += ' ';
      name += word;
    }
    if (name.empty()) fail(line, std::string(keyword) + " without a name");
    return name;
  }

  // OFFSET x y z (the rest of the line), in file units and file axes
  Vec3 read_offset(int line, const std::string& what) {
    const std::vector<std::string_view> words = lexer_.rest_of_line();
    if (words.size() != 3) {
      fail(line, "OFFSET of " + what + " needs 3 numbers, got " + std::to_string(words.size()));
    }
    Vec3 offset;
    for (int a = 0; a < 3; ++a) {
      offset[a] = read_number(words[a], line, "OFFSET of " + what);
      if (std::abs(offset[a]) > kMaxAbsOffset) {
        fail(line, "absurd OFFSET " + quote_word(words[a]) + " in " + what + " (|x| > 1e6)");
      }
    }
    return offset;
  }

  double read_number(std::string_view word, int line, const std::string& what) {
    double value = 0;
    switch (parse_number(word, value)) {
      case NumberStatus::kOk:
        return value;
      case NumberStatus::kNotANumber:
        fail(line, quote_word(word) + " is not a number (" + what + ")");
      case NumberStatus::kOutOfRange:
        fail(line, quote_word(word) + " is out of range (" + what + ")");
      case NumberStatus::kNotFinite:
        fail(line, quote_word(word) + " is not finite (" + what + ")");
    }
    fail(line, "unreadable number");
  }

  // CHANNELS n name... (the rest of the line), relabelled to world axes
  std::vector<BvhChannel> read_channels(int line, const std::string& what) {
    const std::vector<std::string_view> words = lexer_.rest_of_line();
    if (words.empty()) fail(line, "CHANNELS of " + what + " without a count");
    int count = 0;
    const auto [ptr, ec] =
        std::from_chars(words[0].data(), words[0].data() + words[0].size(), count);
    if (ec != std::errc() || ptr != words[0].data() + words[0].size()) {
      fail(line,
           "CHANNELS count " + quote_word(words[0]) + " of " + what + " is not a whole number");
    }
    if (count < 0 || count > 6) {
      fail(line, "CHANNELS count " + std::to_string(count) + " of " + what + " is not 0..6");
    }
    const int named = static_cast<int>(words.size()) - 1;
    if (named != count) {
      fail(line, "CHANNELS of " + what + " says " + std::to_string(count) + " but names " +
                     std::to_string(named));
    }
    std::vector<BvhChannel> channels;
    bool seen[6] = {};
    for (int i = 1; i <= count; ++i) {
      int found = -1;
      for (int c = 0; c < 6; ++c) {
        if (iequals(words[i], channel_name(static_cast<BvhChannel>(c)))) found = c;
      }
      if (found < 0) {
        fail(line, "unknown channel " + quote_word(words[i]) + " in " + what +
                       " (expected Xposition..Zposition, Xrotation..Zrotation)");
      }
      if (seen[found]) fail(line, "channel " + quote_word(words[i]) + " listed twice in " + what);
      seen[found] = true;
      channels.push_back(file_to_world(static_cast<BvhChannel>(found), up_axis_));
    }
    return channels;
  }

  // a ROOT or JOINT block, its keyword already read; children recurse (depth is capped)
  void parse_joint(int parent, int depth, int keyword_line) {
    bool brace_on_line = false;
    const std::string name = read_name(parent < 0 ? "ROOT" : "JOINT", keyword_line, brace_on_line);
    const std::string what = "joint " + quote_word(name);
    if (static_cast<int>(clip_.joints.size()) >= kMaxJoints) {
      fail(keyword_line, "more than " + std::to_string(kMaxJoints) + " joints");
    }
    if (depth > kMaxDepth) {
      fail(keyword_line, "joints nested deeper than " + std::to_string(kMaxDepth));
    }
    const auto [first, inserted] = name_lines_.emplace(name, keyword_line);
    if (!inserted) {
      fail(keyword_line, "duplicate joint name " + quote_word(name) + " (first at line " +
                             std::to_string(first->second) + ")");
    }
    const int index = static_cast<int>(clip_.joints.size());
    BvhJoint joint;
    joint.name = name;
    joint.parent = parent;
    clip_.joints.push_back(std::move(joint));
    if (!brace_on_line) expect_open_brace(what, keyword_line);

    bool has_offset = false, has_channels = false, has_children = false;
    for (;;) {
      Word word;
      if (!lexer_.take(word)) {
        fail(lexer_.line(), "file ends inside " + what + " (opened at line " +
                                std::to_string(keyword_line) + "): missing '}'");
      }
      if (word.text == "}") break;
      if (iequals(word.text, "OFFSET")) {
        if (has_offset) fail(word.line, "second OFFSET in " + what);
        has_offset = true;
        clip_.joints[index].offset =
            file_to_world(read_offset(word.line, what), up_axis_) * length_scale_;
      } else if (iequals(word.text, "CHANNELS")) {
        if (has_channels) fail(word.line, "second CHANNELS in " + what);
        if (has_children) fail(word.line, "CHANNELS of " + what + " after its child joints");
        has_channels = true;
        clip_.joints[index].channels = read_channels(word.line, what);
      } else if (iequals(word.text, "JOINT")) {
        has_children = true;
        parse_joint(index, depth + 1, word.line);
      } else if (iequals(word.text, "End")) {
        parse_end_site(index, word.line);
      } else if (iequals(word.text, "MOTION") || iequals(word.text, "ROOT")) {
        fail(word.line, quote_word(word.text) + " inside " + what + " (opened at line " +
                            std::to_string(keyword_line) + "): unbalanced braces, missing '}'");
      } else {
        fail(word.line, "unexpected " + quote_word(word.text) + " in " + what);
      }
    }
    if (!has_offset) fail(keyword_line, what + " has no OFFSET");
  }

  // End Site { OFFSET x y z }, "End" already read
  void parse_end_site(int joint, int keyword_line) {
    // no joint is added inside an End Site, so the reference stays valid
    BvhJoint& owner = clip_.joints[joint];
    const std::string what = "the End Site of joint " + quote_word(owner.name);
    bool brace_on_line = false;
    const std::string site = read_name("End", keyword_line, brace_on_line);
    if (!iequals(site, "Site")) fail(keyword_line, "expected 'End Site', got 'End " + site + "'");
    if (owner.has_end_site)
      fail(keyword_line, "second End Site in joint " + quote_word(owner.name));
    if (!brace_on_line) expect_open_brace(what, keyword_line);
    bool has_offset = false;
    for (;;) {
      Word word;
      if (!lexer_.take(word)) {
        fail(lexer_.line(), "file ends inside " + what + " (opened at line " +
                                std::to_string(keyword_line) + "): missing '}'");
      }
      if (word.text == "}") break;
      if (!iequals(word.text, "OFFSET")) {
        fail(word.line, "unexpected " + quote_word(word.text) + " in " + what + " (only OFFSET)");
      }
      if (has_offset) fail(word.line, "second OFFSET in " + what);
      has_offset = true;
      owner.end_site = file_to_world(read_offset(word.line, what), up_axis_) * length_scale_;
    }
    if (!has_offset) fail(keyword_line, what + " has no OFFSET");
    owner.has_end_site = true;
  }

  // the text after "Frames:" or "Frame Time:" (label words matched case-insensitively, any
  // spacing, the colon required); false if the line is not that label
  static bool after_label(std::string_view line, std::initializer_list<std::string_view> label,
                          std::string_view& rest) {
    line = trim_space(line);
    for (std::string_view part : label) {
      while (!line.empty() && is_space(line.front())) line.remove_prefix(1);
      if (line.size() < part.size() || !iequals(line.substr(0, part.size()), part)) return false;
      line.remove_prefix(part.size());
    }
    line = trim_space(line);
    if (line.empty() || line.front() != ':') return false;
    rest = trim_space(line.substr(1));
    return true;
  }

  void parse_motion() {
    const int channel_count = clip_.channel_count();
    std::string_view line;
    std::string_view rest;
    // Frames: N
    if (!scanner_.next_nonblank(line)) fail(scanner_.line(), "file ends after MOTION (no Frames:)");
    const int frames_line = scanner_.line();
    if (!after_label(line, {"Frames"}, rest)) {
      fail(frames_line, "expected 'Frames: <count>', got " + quote_word(trim_space(line)));
    }
    long long frame_count = 0;
    {
      const char* begin = rest.data();
      const char* end = begin + rest.size();
      if (begin != end && *begin == '+') ++begin;
      const auto [ptr, ec] = std::from_chars(begin, end, frame_count);
      if (ec == std::errc::result_out_of_range) {
        fail(frames_line, "frame count " + quote_word(rest) + " does not fit");
      }
      if (ec != std::errc() || ptr != end || begin == end) {
        fail(frames_line, "frame count " + quote_word(rest) + " is not a whole number");
      }
    }
    if (frame_count < 0) fail(frames_line, "negative frame count " + std::to_string(frame_count));
    if (frame_count == 0) fail(frames_line, "Frames: 0 (a clip needs at least one frame)");
    if (frame_count > kMaxFrames) {
      fail(frames_line, "absurd frame count " + std::to_string(frame_count) + " (at most " +
                            std::to_string(kMaxFrames) + ")");
    }
    if (channel_count == 0) fail(frames_line, "the hierarchy has no channels to animate");
    if (frame_count * channel_count > kMaxValues) {
      fail(frames_line, std::to_string(frame_count) + " frames of " +
                            std::to_string(channel_count) + " channels is absurd (at most " +
                            std::to_string(kMaxValues) + " values)");
    }

    // Frame Time: t
    if (!scanner_.next_nonblank(line)) fail(scanner_.line(), "file ends before 'Frame Time:'");
    const int time_line = scanner_.line();
    if (!after_label(line, {"Frame", "Time"}, rest)) {
      fail(time_line, "expected 'Frame Time: <seconds>', got " + quote_word(trim_space(line)));
    }
    const double frame_time = read_number(rest, time_line, "Frame Time");
    if (frame_time <= 0) fail(time_line, "Frame Time " + quote_word(rest) + " is not positive");
    if (frame_time < kMinFrameTime || frame_time > kMaxFrameTime) {
      fail(time_line, "absurd Frame Time " + quote_word(rest) + " (expected 1e-6..10 s)");
    }
    clip_.frame_time = frame_time;

    // per-channel factor from file units: lengths to metres, degrees to radians
    std::vector<double> factor;
    factor.reserve(channel_count);
    for (const BvhJoint& joint : clip_.joints) {
      for (BvhChannel channel : joint.channels) {
        factor.push_back(is_position(channel) ? length_scale_ : kPi / 180.0);
      }
    }

    // one frame per line
    clip_.frames.reserve(static_cast<size_t>(frame_count));
    for (long long f = 0; f < frame_count; ++f) {
      if (!scanner_.next_nonblank(line)) {
        fail(scanner_.line(), "file ends after " + std::to_string(f) + " of " +
                                  std::to_string(frame_count) + " frames (Frames: at line " +
                                  std::to_string(frames_line) + ")");
      }
      clip_.frames.push_back(parse_frame(line, f, frame_count, factor));
    }
    // exporters are often one off in "Frames:" (assimp's Boxing_Toes.bvh declares 3069 and holds
    // 3070): complete, valid frame lines after the declared count are kept, not dropped
    long long extra = 0;
    while (scanner_.next_nonblank(line)) {
      if (frame_count + extra >= kMaxFrames) fail(scanner_.line(), "too many frame lines");
      clip_.frames.push_back(
          parse_frame(line, frame_count + extra, frame_count + extra + 1, factor));
      ++extra;
    }
    if (extra > 0) {
      clip_.warnings.push_back("Frames: (line " + std::to_string(frames_line) + ") declares " +
                               std::to_string(frame_count) + " frames, the file holds " +
                               std::to_string(frame_count + extra) + "; all were read");
    }
  }

  std::vector<double> parse_frame(std::string_view line, long long frame, long long frame_count,
                                  const std::vector<double>& factor) {
    const int expected = static_cast<int>(factor.size());
    std::vector<double> values;
    values.reserve(expected);
    const char* p = line.data();
    const char* end = p + line.size();
    int count = 0;
    for (;;) {
      while (p != end && is_space(*p)) ++p;
      if (p == end) break;
      const char* word_end = p;
      while (word_end != end && !is_space(*word_end)) ++word_end;
      // values past the expected count are only counted, for the message
      if (count < expected) {
        const std::string_view word(p, word_end - p);
        double value = 0;
        const NumberStatus status = parse_number(word, value);
        if (status != NumberStatus::kOk || std::abs(value) > kMaxAbsValue) {
          const std::string where =
              "value " + std::to_string(count + 1) + " of frame " + std::to_string(frame + 1);
          if (status == NumberStatus::kOk)
            fail(scanner_.line(), "absurd " + where + " " + quote_word(word));
          read_number(word, scanner_.line(), where);  // throws with the reason
        }
        values.push_back(value * factor[count]);
      }
      ++count;
      p = word_end;
    }
    if (count != expected) {
      fail(scanner_.line(), "frame " + std::to_string(frame + 1) + " of " +
                                std::to_string(frame_count) + " has " + std::to_string(count) +
                                " values, expected " + std::to_string(expected));
    }
    return values;
  }

  const std::string& source_;
  double length_scale_;
  char up_axis_;
  LineReader scanner_;
  HierarchyLexer lexer_;
  BvhClip clip_;
  std::unordered_map<std::string, int> name_lines_;  // joint name -> line it was declared on
};

// multiplies every length (offsets, end sites, position channels) by scale
void scale_lengths(BvhClip& clip, double scale) {
  std::vector<bool> is_length;
  for (BvhJoint& joint : clip.joints) {
    joint.offset *= scale;
    joint.end_site *= scale;
    for (BvhChannel channel : joint.channels) is_length.push_back(is_position(channel));
  }
  for (std::vector<double>& frame : clip.frames) {
    for (size_t c = 0; c < frame.size(); ++c) {
      if (is_length[c]) frame[c] *= scale;
    }
  }
}

}  // namespace

BvhClip parse_bvh(const std::string& text, const std::string& source, const BvhUnits& units) {
  const char up_axis = normalized_up_axis(units.up_axis);
  if (up_axis == 0) {
    throw InputError(source, 0,
                     "unsupported up axis " + quote_word(std::string_view(&units.up_axis, 1)) +
                         " (expected 'y' or 'z')");
  }
  if (!std::isfinite(units.length_scale)) {
    throw InputError(source, 0, "length scale is not finite");
  }
  // a scale <= 0 asks for a guess: read in file units, then scale (x * 1 is exact, so this
  // gives the same numbers as reading with the guessed scale)
  const bool guess = units.length_scale <= 0;
  BvhClip clip = BvhParser(text, source, guess ? 1.0 : units.length_scale, up_axis).run();
  if (guess) scale_lengths(clip, guess_bvh_length_scale(clip));
  return clip;
}

BvhClip read_bvh(const std::string& path, BvhUnits units) {
  return parse_bvh(read_text_file(path), path, units);
}

}  // namespace kw

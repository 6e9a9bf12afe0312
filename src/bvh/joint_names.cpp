#include "bvh/joint_names.h"

#include <algorithm>
#include <array>
#include <cctype>

namespace kw {
namespace {

bool is_upper(char c) {
  return std::isupper(static_cast<unsigned char>(c)) != 0;
}
bool is_lower(char c) {
  return std::islower(static_cast<unsigned char>(c)) != 0;
}
bool is_digit(char c) {
  return std::isdigit(static_cast<unsigned char>(c)) != 0;
}
bool is_alnum(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0;
}

// words at separators, lower-to-upper changes ("upLeg"), "LHip" (a capital before a capitalised
// word) and letter/digit changes, in lower case
std::vector<std::string> split_words(std::string_view name) {
  std::vector<std::string> words;
  std::string word;
  const auto flush = [&] {
    if (!word.empty()) words.push_back(word);
    word.clear();
  };
  for (size_t i = 0; i < name.size(); ++i) {
    const char c = name[i];
    if (!is_alnum(c)) {
      flush();
      continue;
    }
    if (!word.empty()) {
      const char prev = name[i - 1];
      const bool case_change = is_upper(c) && is_lower(prev);
      const bool capital_word =
          is_upper(c) && is_upper(prev) && i + 1 < name.size() && is_lower(name[i + 1]);
      const bool digit_change = is_digit(c) != is_digit(prev);
      if (case_change || capital_word || digit_change) flush();
    }
    word += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  flush();
  return words;
}

bool is_number(const std::string& word) {
  return std::all_of(word.begin(), word.end(), is_digit);
}

template <size_t N>
bool one_of(const std::string& word, const std::array<std::string_view, N>& set) {
  return std::find(set.begin(), set.end(), word) != set.end();
}

// words tools put in front of every joint (Mixamo, MotionBuilder, 3ds Max, Blender rigs)
constexpr std::array<std::string_view, 12> kPrefixWords = {"mixamorig", "character", "bip", "biped",
                                                           "armature",  "def",       "org", "mch",
                                                           "rig",       "skel",      "sk",  "root"};
// words that say nothing about the body part
constexpr std::array<std::string_view, 4> kNoiseWords = {"joint", "jnt", "bone", "bn"};
constexpr std::array<std::string_view, 3> kLeftWords = {"left", "l", "lft"};
constexpr std::array<std::string_view, 4> kRightWords = {"right", "r", "rt", "rgt"};
constexpr std::array<std::string_view, 10> kFingerWords = {
    "thumb",  "index",  "middle", "ring",    "pinky",
    "pinkie", "little", "finger", "fingers", "metacarpal"};
constexpr std::array<std::string_view, 2> kTwistWords = {"twist", "roll"};
constexpr std::array<std::string_view, 7> kEndWords = {"end",  "top",      "tip", "nub",
                                                       "site", "effector", "tail"};

struct Synonym {
  std::string_view joined;
  JointKind kind;
};
// the remaining words joined without spaces
constexpr std::array<Synonym, 54> kSynonyms = {{
    {"hips", JointKind::kHips},
    {"pelvis", JointKind::kHips},
    {"spinebase", JointKind::kHips},
    {"hip", JointKind::kHips},  // with a side: a thigh
    {"spine", JointKind::kSpine},
    {"back", JointKind::kSpine},
    {"lowerback", JointKind::kSpine},
    {"upperback", JointKind::kSpine},
    {"chest", JointKind::kSpine},
    {"upperchest", JointKind::kSpine},
    {"abdomen", JointKind::kSpine},
    {"ab", JointKind::kSpine},
    {"torso", JointKind::kSpine},
    {"waist", JointKind::kSpine},
    {"spinemid", JointKind::kSpine},
    {"spineshoulder", JointKind::kSpine},
    {"thorax", JointKind::kSpine},
    {"neck", JointKind::kNeck},
    {"upperneck", JointKind::kNeck},
    {"lowerneck", JointKind::kNeck},
    {"head", JointKind::kHead},
    {"skull", JointKind::kHead},
    {"clavicle", JointKind::kClavicle},
    {"collar", JointKind::kClavicle},
    {"collarbone", JointKind::kClavicle},
    {"clav", JointKind::kClavicle},
    {"shoulder", JointKind::kShoulder},
    {"arm", JointKind::kUpperArm},
    {"upperarm", JointKind::kUpperArm},
    {"uparm", JointKind::kUpperArm},
    {"humerus", JointKind::kUpperArm},
    {"forearm", JointKind::kForearm},
    {"lowerarm", JointKind::kForearm},
    {"elbow", JointKind::kForearm},
    {"hand", JointKind::kHand},
    {"wrist", JointKind::kHand},
    {"upleg", JointKind::kThigh},
    {"upperleg", JointKind::kThigh},
    {"thigh", JointKind::kThigh},
    {"femur", JointKind::kThigh},
    {"leg", JointKind::kShin},
    {"lowerleg", JointKind::kShin},
    {"knee", JointKind::kShin},
    {"shin", JointKind::kShin},
    {"calf", JointKind::kShin},
    {"tibia", JointKind::kShin},
    {"foot", JointKind::kFoot},
    {"ankle", JointKind::kFoot},
    {"toe", JointKind::kToe},
    {"toes", JointKind::kToe},
    {"toebase", JointKind::kToe},
    {"ball", JointKind::kToe},
    {"forefoot", JointKind::kToe},
    {"heel", JointKind::kEnd},
}};

JointKind kind_of(const std::vector<std::string>& words, JointSide side) {
  if (words.empty()) return JointKind::kUnknown;
  for (const std::string& w : words) {
    if (one_of(w, kFingerWords)) return JointKind::kFinger;
    if (one_of(w, kTwistWords)) return JointKind::kTwist;
  }
  if (one_of(words.back(), kEndWords)) return JointKind::kEnd;
  std::string joined;
  for (const std::string& w : words) joined += w;
  for (const Synonym& s : kSynonyms) {
    if (s.joined != joined) continue;
    // "LeftHip" is a thigh; a lone "Hip" the pelvis
    if (s.kind == JointKind::kHips && side != JointSide::kNone) return JointKind::kThigh;
    return s.kind;
  }
  return JointKind::kUnknown;
}

}  // namespace

JointName read_joint_name(std::string_view name) {
  // namespaces: "mixamorig:LeftArm", "Armature|Hips"
  const size_t colon = name.find_last_of(":|");
  if (colon != std::string_view::npos) name.remove_prefix(colon + 1);
  std::vector<std::string> words = split_words(name);

  // tool prefixes and their numbers ("Character1_", "Bip01 "), then words that say nothing
  size_t first = 0;
  while (first + 1 < words.size() && one_of(words[first], kPrefixWords)) {
    ++first;
    while (first + 1 < words.size() && is_number(words[first])) ++first;
  }
  words.erase(words.begin(), words.begin() + static_cast<long>(first));
  std::erase_if(words, [](const std::string& w) { return one_of(w, kNoiseWords); });

  JointName out;
  // the side: a first or last word
  if (words.size() > 1) {
    for (const bool at_front : {true, false}) {
      const std::string& w = at_front ? words.front() : words.back();
      const JointSide side = one_of(w, kLeftWords)    ? JointSide::kLeft
                             : one_of(w, kRightWords) ? JointSide::kRight
                                                      : JointSide::kNone;
      if (side == JointSide::kNone) continue;
      out.side = side;
      words.erase(at_front ? words.begin() : words.end() - 1);
      break;
    }
  }
  // numbers count joints of a chain (Spine1, spine_02): the part is the same
  std::erase_if(words, is_number);
  out.kind = kind_of(words, out.side);
  out.words = std::move(words);
  return out;
}

const char* joint_kind_name(JointKind kind) {
  switch (kind) {
    case JointKind::kHips:
      return "hips";
    case JointKind::kSpine:
      return "spine";
    case JointKind::kNeck:
      return "neck";
    case JointKind::kHead:
      return "head";
    case JointKind::kClavicle:
      return "clavicle";
    case JointKind::kShoulder:
      return "shoulder";
    case JointKind::kUpperArm:
      return "upper arm";
    case JointKind::kForearm:
      return "forearm";
    case JointKind::kHand:
      return "hand";
    case JointKind::kThigh:
      return "thigh";
    case JointKind::kShin:
      return "shin";
    case JointKind::kFoot:
      return "foot";
    case JointKind::kToe:
      return "toe";
    case JointKind::kFinger:
      return "finger";
    case JointKind::kTwist:
      return "twist";
    case JointKind::kEnd:
      return "end";
    case JointKind::kUnknown:
      break;
  }
  return "unknown";
}

const char* joint_side_name(JointSide side) {
  return side == JointSide::kLeft ? "left" : side == JointSide::kRight ? "right" : "";
}

}  // namespace kw

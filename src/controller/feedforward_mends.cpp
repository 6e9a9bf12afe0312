#include "controller/feedforward_mends.h"

#include <array>

namespace kw {
namespace {

constexpr std::array<bool FeedforwardMends::*, 5> kMembers = {
    &FeedforwardMends::first_frame_rates, &FeedforwardMends::stance_foot_weight,
    &FeedforwardMends::extension_rates, &FeedforwardMends::extension_velocity,
    &FeedforwardMends::start_on_floor};

}  // namespace

const std::vector<std::string>& feedforward_mend_names() {
  static const std::vector<std::string> names = {"first_frame_rates", "stance_foot_weight",
                                                 "extension_rates", "extension_velocity",
                                                 "start_on_floor"};
  return names;
}

std::vector<std::string> names_of(const FeedforwardMends& m) {
  std::vector<std::string> on;
  for (size_t i = 0; i < kMembers.size(); ++i)
    if (m.*kMembers[i]) on.push_back(feedforward_mend_names()[i]);
  return on;
}

bool set_mend(std::string_view name, FeedforwardMends& m) {
  for (size_t i = 0; i < kMembers.size(); ++i)
    if (name == feedforward_mend_names()[i]) {
      m.*kMembers[i] = true;
      return true;
    }
  return false;
}

}  // namespace kw

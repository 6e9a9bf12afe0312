#include "motion/foot_contact.h"

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

namespace kw {
namespace {

std::vector<bool> down(const std::string& s) {
  std::vector<bool> d;
  for (char c : s) d.push_back(c == '1');
  return d;
}

TEST(FootContact, SwingsBetweenContactsLeaveOutTheOnesTheClipCuts) {
  // up at the start (cut), at 5-6 and 9 between contacts, and at the end (cut)
  const auto swings = swings_between_contacts(down("001110011011100"));
  const std::vector<std::pair<int, int>> want = {{5, 7}, {9, 10}};
  EXPECT_EQ(swings, want);
  EXPECT_TRUE(swings_between_contacts(down("1111")).empty());
  EXPECT_TRUE(swings_between_contacts(down("0000")).empty());
  EXPECT_TRUE(swings_between_contacts({}).empty());
}

}  // namespace
}  // namespace kw

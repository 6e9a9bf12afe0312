// The shared frame type: joint names in SDK order and exact equality.
#include "input/person_frame.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "test_frames.h"

namespace kw {
namespace {

TEST(PersonFrame, JointNamesFollowTheSdkOrder) {
  EXPECT_EQ(joint_name(Joint::kSpineBase), "SpineBase");
  EXPECT_EQ(joint_name(Joint::kHead), "Head");
  EXPECT_EQ(joint_name(Joint::kFootRight), "FootRight");
  EXPECT_EQ(joint_name(Joint::kSpineShoulder), "SpineShoulder");
  EXPECT_EQ(joint_name(Joint::kThumbRight), "ThumbRight");
  std::set<std::string> names;
  for (int j = 0; j < kJointCount; ++j) names.insert(std::string(joint_name(j)));
  EXPECT_EQ(names.size(), static_cast<size_t>(kJointCount));
  EXPECT_EQ(joint_name(kJointCount), "UnknownJoint");
}

TEST(PersonFrame, EqualityComparesEveryField) {
  const PersonFrame a = test::oriented_frame(0.5, 0.2);
  EXPECT_TRUE(a == a);
  PersonFrame b = a;
  b.positions[7].y() += 1e-15;
  EXPECT_FALSE(a == b);
  b = a;
  b.orientations[3].w() = std::nextafter(b.orientations[3].w(), 2.0);
  EXPECT_FALSE(a == b);
  b = a;
  b.tracking[24] = TrackingState::kInferred;
  EXPECT_FALSE(a == b);
  b = a;
  b.hand_right = HandState::kLasso;
  EXPECT_FALSE(a == b);
  b = a;
  b.body_present = false;
  EXPECT_FALSE(a == b);
}

}  // namespace
}  // namespace kw

// The velocity error Δv of the balance rules (docs/design.md §5) against the reference frame's
// velocity, or (mean_step_velocity) its sagittal part against the reference step's mean velocity
// (docs/walking.md, "The shipped default").
#include <gtest/gtest.h>

#include "controller/test_walk.h"
#include "controller/walking_controller.h"

namespace kw {
namespace {

using testing::character;
using testing::on_reference;
using testing::walk;

// the reference step's mean horizontal root velocity, m/s (world)
Vec3 step_mean_velocity(const Step& s) {
  Vec3 travel = walk()->frame(s.end).root_position - walk()->frame(s.start).root_position;
  travel.z() = 0.0;
  return travel * 30.0 / (s.end - s.start);
}

// the single-support frame of the second cycle whose forward speed is furthest from its step's mean
int surging_frame() {
  int best = -1;
  double most = 0.0;
  for (int k = walk()->cycle_start() + walk()->cycle_length();
       k < walk()->cycle_start() + 2 * walk()->cycle_length(); ++k) {
    const Step s = walk()->step_at(k);
    if (s.type == StepType::kStop || k < s.start + 3 || k > s.end - 3) continue;
    const double off = std::abs(on_reference(k).root_velocity.x() - step_mean_velocity(s).x());
    if (off > most) most = off, best = k;
  }
  return best;
}

Vec3 velocity_error(const ControllerSettings& settings, const SimulatedFrame& sim, int k) {
  WalkingController c(character(), walk(), settings);
  c.reset(k);
  c.update(sim, baseline_theta());
  return c.status().velocity_error;
}

TEST(VelocityError, MeanStepVelocityComparesWithTheStepsMeanSpeed) {
  const int k = surging_frame();
  const Vec3 mean = step_mean_velocity(walk()->step_at(k));
  SimulatedFrame with_the_frame = on_reference(k);
  ASSERT_GT(std::abs(with_the_frame.root_velocity.x() - mean.x()), 0.2)
      << "the base walk's pelvis surges within a step";
  SimulatedFrame with_the_mean = with_the_frame;
  with_the_mean.root_velocity = mean;

  ControllerSettings on;
  on.mean_step_velocity = true;
  // legacy: a body moving with the reference frame has no error, one at the step's mean has
  EXPECT_NEAR(velocity_error({}, with_the_frame, k).x(), 0.0, 1e-9);
  EXPECT_GT(std::abs(velocity_error({}, with_the_mean, k).x()), 0.15);
  // mean_step_velocity: the other way round
  EXPECT_NEAR(velocity_error(on, with_the_mean, k).x(), 0.0, 1e-9);
  EXPECT_GT(std::abs(velocity_error(on, with_the_frame, k).x()), 0.15);
  // the coronal part stays the frame's
  EXPECT_NEAR(velocity_error(on, with_the_frame, k).y(), velocity_error({}, with_the_frame, k).y(),
              1e-9);
}

}  // namespace
}  // namespace kw

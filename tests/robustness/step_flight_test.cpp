// Tests for a case's flight share (robustness/step_flight.h): standing on both feet is no flight,
// a body in the air is all flight, and the share is over the steps recorded (Simulation::reset
// runs the contact solve).
#include "robustness/step_flight.h"

#include <gtest/gtest.h>

#include "sim/sim_world.h"

namespace kw {
namespace {

TEST(StepFlight, StandingIsNoFlightAndInTheAirIsAll) {
  const test::SimWorld w;
  Simulation sim = w.simulation();
  StepFlight flight;
  EXPECT_EQ(flight.share(), 0.0);
  Pose down = w.standing();
  down.root_position.z() -= 0.001;  // the soles 1 mm into the floor: touching
  sim.reset(down);
  flight.record(sim);
  flight.record(sim);
  flight.record(sim);
  EXPECT_EQ(flight.share(), 0.0);
  Pose up = w.standing();
  up.root_position.z() += 0.5;
  sim.reset(up);
  flight.record(sim);
  EXPECT_DOUBLE_EQ(flight.share(), 0.25);
}

}  // namespace
}  // namespace kw

#include "net/state_message.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

namespace kw {
namespace {

StateMessage example_state() {
  StateMessage state;
  state.time_s = 12.345678;
  state.body_positions = {Vec3(0.1, 0.2, 0.923456789), Vec3(1.0, -2.0, 3.0)};
  state.body_orientations = {Quat::Identity(), Quat(0.0, 1.0, 0.0, 0.0)};
  state.input_present = true;
  for (int j = 0; j < kJointCount; ++j) {
    state.input_joints[j] = Vec3(j, 0, 1);
    state.input_tracking[j] = TrackingState::kTracked;
  }
  state.p = Vec3(0.01, -0.05, 0.02);
  state.theta = {0.123456789, -3.0};
  state.pelvis_height_m = 0.87;
  state.fps = 59.94;
  state.realtime_factor = 1.00049;
  state.falls = 2;
  state.paused = true;
  state.controller = ControllerChoice::kBaseline;
  state.input.source = "ws";
  state.input.frames = 100;
  state.input.reused = 3;
  state.input.tracking = true;
  return state;
}

TEST(StateMessage, WritesEveryFieldRounded) {
  const auto message = nlohmann::json::parse(write_state_message(example_state()));
  EXPECT_EQ(message["type"], "state");
  EXPECT_EQ(message["version"], 1);
  EXPECT_NEAR(message["time"].get<double>(), 12.3457, 1e-9);
  EXPECT_NEAR(message["bodies"]["pos"][0][2].get<double>(), 0.9235, 1e-9);
  EXPECT_EQ(message["bodies"]["quat"][1], nlohmann::json({0.0, 1.0, 0.0, 0.0}));
  EXPECT_EQ(message["input"]["joints"].size(), 25u);
  EXPECT_EQ(message["input"]["tracking"][24], 2);
  EXPECT_NEAR(message["P"][1].get<double>(), -0.05, 1e-12);
  EXPECT_NEAR(message["theta"][0].get<double>(), 0.12346, 1e-12);
  EXPECT_EQ(message["falls"], 2);
  EXPECT_EQ(message["paused"], true);
  EXPECT_EQ(message["controller"], "baseline");
  EXPECT_EQ(message["input_health"]["reused"], 3);
  EXPECT_EQ(message["input_health"]["source"], "ws");
}

TEST(StateMessage, StaysSmall) {
  StateMessage state = example_state();
  // a full character: 20 bodies with awkward numbers
  state.body_positions.assign(20, Vec3(0.123456789, -1.98765432, 0.5555555));
  state.body_orientations.assign(20, Quat(0.7071067811, 0.7071067811, 0, 0));
  state.theta.assign(30, 0.333333333);
  EXPECT_LT(write_state_message(state).size(), 4000u);
}

TEST(StateMessage, GameObjectsOnlyWhileAGameIsPlayed) {
  StateMessage state = example_state();
  EXPECT_FALSE(nlohmann::json::parse(write_state_message(state)).contains("objects"));
  EXPECT_FALSE(nlohmann::json::parse(write_state_message(state)).contains("game"));
  state.game = "boxes";
  state.game_score = {{"spawned", 4}, {"shots", 7}};
  state.objects = {{"box", Vec3(1.234567, 0, 0.5), Quat::Identity(), Vec3::Constant(0.2)},
                   {"bullet", Vec3(0, 0, 1), Quat(0, 0, 0, 1), Vec3::Constant(0.04)}};
  const auto message = nlohmann::json::parse(write_state_message(state));
  EXPECT_EQ(message["game"]["name"], "boxes");
  EXPECT_EQ(message["game"]["score"]["shots"], 7);
  ASSERT_EQ(message["objects"].size(), 2u);
  EXPECT_EQ(message["objects"][0]["kind"], "box");
  EXPECT_NEAR(message["objects"][0]["pos"][0].get<double>(), 1.2346, 1e-9);
  EXPECT_EQ(message["objects"][1]["quat"], nlohmann::json({0.0, 0.0, 0.0, 1.0}));
  EXPECT_NEAR(message["objects"][1]["size"][0].get<double>(), 0.04, 1e-12);
  // a full pool in play stays a few kilobytes
  state.objects.assign(20, state.objects[0]);
  EXPECT_LT(write_state_message(state).size(), 6000u);
}

TEST(StateMessage, NonFiniteNumbersBecomeNullNotGarbage) {
  StateMessage state = example_state();
  state.realtime_factor = std::numeric_limits<double>::infinity();
  state.body_positions[0].x() = std::nan("");
  state.input.source = "bad\xff utf8";
  const auto message = nlohmann::json::parse(write_state_message(state));
  EXPECT_TRUE(message["realtime_factor"].is_null());
  EXPECT_TRUE(message["bodies"]["pos"][0][0].is_null());
}

}  // namespace
}  // namespace kw

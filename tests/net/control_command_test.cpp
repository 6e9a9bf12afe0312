#include "net/control_command.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "net/client_message.h"

namespace kw {
namespace {

ControlCommand command_of(const std::string& fields) {
  const ClientMessage message =
      parse_client_message(R"({"type":"control","version":1,)" + fields + "}");
  EXPECT_EQ(message.kind, ClientMessage::Kind::kControl);
  return message.control;
}

std::string error_of(const std::string& fields) {
  try {
    command_of(fields);
    return "";
  } catch (const InputError& e) {
    return e.problem();
  }
}

TEST(ControlCommand, SimpleCommands) {
  EXPECT_EQ(command_of(R"("command":"pause")").kind, ControlKind::kPause);
  EXPECT_EQ(command_of(R"("command":"resume")").kind, ControlKind::kResume);
  EXPECT_EQ(command_of(R"("command":"reset")").kind, ControlKind::kReset);
}

TEST(ControlCommand, ControllerChoice) {
  const ControlCommand c = command_of(R"("command":"controller","controller":"baseline")");
  EXPECT_EQ(c.kind, ControlKind::kController);
  EXPECT_EQ(c.controller, ControllerChoice::kBaseline);
  EXPECT_EQ(command_of(R"("command":"controller","controller":"parameterized")").controller,
            ControllerChoice::kParameterized);
}

TEST(ControlCommand, PushWithDefaultDuration) {
  const ControlCommand c = command_of(R"("command":"push","direction_deg":90,"force_n":150)");
  EXPECT_EQ(c.kind, ControlKind::kPush);
  EXPECT_DOUBLE_EQ(c.push_direction_deg, 90.0);
  EXPECT_DOUBLE_EQ(c.push_force_n, 150.0);
  EXPECT_DOUBLE_EQ(c.push_duration_s, kDefaultPushDuration_s);
  EXPECT_DOUBLE_EQ(command_of(R"("command":"push","direction_deg":0,"force_n":1,"duration_s":0.5)")
                       .push_duration_s,
                   0.5);
}

TEST(ControlCommand, GameAndRecordingNames) {
  EXPECT_EQ(command_of(R"("command":"game","name":"dodgeball")").name, "dodgeball");
  const ControlCommand r = command_of(R"("command":"recording","name":"mixed_routine.rec")");
  EXPECT_EQ(r.kind, ControlKind::kRecording);
  EXPECT_EQ(r.name, "mixed_routine.rec");
}

TEST(ControlCommand, PathsAndBadFieldsAreRefused) {
  EXPECT_NE(error_of(R"("command":"recording","name":"../../etc/passwd")").find("name:"),
            std::string::npos);
  EXPECT_NE(error_of(R"("command":"recording","name":"/etc/passwd")").find("name:"),
            std::string::npos);
  EXPECT_NE(error_of(R"("command":"recording","name":".hidden")").find("start with '.'"),
            std::string::npos);
  EXPECT_NE(error_of(R"("command":"game","name":"a;rm -rf")").find("name:"), std::string::npos);
  EXPECT_NE(error_of(R"("command":"game")").find("missing field 'name'"), std::string::npos);
  EXPECT_NE(error_of(R"("command":"jump")").find("command: expected"), std::string::npos);
  EXPECT_NE(error_of(R"("command":"controller","controller":"fast")").find("controller:"),
            std::string::npos);
  EXPECT_NE(error_of(R"("command":"push","direction_deg":0,"force_n":1e6)").find("force_n"),
            std::string::npos);
  EXPECT_NE(error_of(R"("command":"push","force_n":10)").find("direction_deg"), std::string::npos);
  EXPECT_NE(error_of(R"("command":"pause","extra":1)").find("unknown field 'extra'"),
            std::string::npos);
}

TEST(ControlCommand, FireNamesAHand) {
  const ControlCommand left = command_of(R"("command":"fire","hand":"left")");
  EXPECT_EQ(left.kind, ControlKind::kFire);
  EXPECT_TRUE(left.fire_left);
  EXPECT_FALSE(command_of(R"("command":"fire","hand":"right")").fire_left);
  EXPECT_NE(error_of(R"("command":"fire","hand":"both")").find("hand:"), std::string::npos);
  EXPECT_NE(error_of(R"("command":"fire")").find("missing field 'hand'"), std::string::npos);
}

TEST(ControlCommand, NamesRoundTrip) {
  for (ControlKind kind : {ControlKind::kPause, ControlKind::kResume, ControlKind::kReset}) {
    EXPECT_EQ(command_of(std::string(R"("command":")") + control_kind_name(kind) + "\"").kind,
              kind);
  }
}

}  // namespace
}  // namespace kw
